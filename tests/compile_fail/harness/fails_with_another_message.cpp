// expect: rtf: this text appears in no diagnostic
// Harness self-test (WILL_FAIL): this fails to compile, but not with the expected text.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  auto moved = pose * rtf::rot_z<World>(0.5);
  (void)moved;
}
