// expect: compiles
// Harness self-test (WILL_FAIL): a control that does not compile must fail its test.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  auto moved = pose * rtf::rot_z<World>(0.5);
  (void)moved;
}
