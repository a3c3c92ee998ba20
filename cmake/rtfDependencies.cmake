# rtf_require_package: find_package that, on failure, stops configure with one message
# naming the package, why it is needed and how to install it on common platforms.
#
#   rtf_require_package(<Name> DEBIAN <pkg> BREW <formula> VCPKG <port> WHY <text>
#                       [ARGS <find_package args>...])
function(rtf_require_package name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "DEBIAN;BREW;VCPKG;WHY" "ARGS")
  find_package(${name} ${arg_ARGS} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "rtf: missing dependency ${name} (${arg_WHY}).\n"
      "  Debian/Ubuntu: sudo apt-get install ${arg_DEBIAN}\n"
      "  Homebrew:      brew install ${arg_BREW}\n"
      "  vcpkg:         vcpkg install ${arg_VCPKG}\n"
      "or set CMAKE_PREFIX_PATH (or ${name}_DIR) to where it is installed.")
  endif()
  # find_package inside a function scopes its results; hand back what callers use.
  set(${name}_FOUND ${${name}_FOUND} PARENT_SCOPE)
  set(${name}_VERSION ${${name}_VERSION} PARENT_SCOPE)
  set(${name}_DIR ${${name}_DIR} PARENT_SCOPE)
endfunction()
