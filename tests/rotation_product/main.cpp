// tests/rotation_product/main.cpp: checks that this CPU executes the instructions this build
// targets (77, which ctest reports as skipped, when it does not) and that the build compiled
// the form of the product it is named for, then runs Catch (catch_session.cpp).
#include <rtf/detail/rotation_product.hpp>

#include <cstdio>
#include <cstring>

#include "catch_session.hpp"
#include "instruction_sets.hpp"

int main(int argc, char** argv) {
  if (const char* missing = missing_instructions()) {
    std::printf("skipped: this CPU lacks %s, which this build of the rotation product targets\n", missing);
    return 77;
  }
  const char* form = rtf::detail::so3_product_double_form;
  if (std::strcmp(form, RTF_EXPECTED_PRODUCT_FORM) != 0) {
    std::printf("this build compiled the %s form of the product of rotations, not the %s form it is for\n", form,
                RTF_EXPECTED_PRODUCT_FORM);
    return 1;
  }
  std::printf("rotation product: the %s form\n", form);
  return run_catch_session(argc, argv);
}
