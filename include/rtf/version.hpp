// rtf/version.hpp: the library version, checked by the build against project(VERSION).
#pragma once

#define RTF_VERSION_MAJOR 0
#define RTF_VERSION_MINOR 1
#define RTF_VERSION_PATCH 0

namespace rtf {

/// The version as one integer, major * 10000 + minor * 100 + patch, for `#if` and
/// `static_assert` checks in consuming code.
inline constexpr int version = RTF_VERSION_MAJOR * 10000 + RTF_VERSION_MINOR * 100 + RTF_VERSION_PATCH;

}  // namespace rtf
