// expect: rtf: frame mismatch
// Harness self-test (WILL_FAIL): this compiles, so the harness must report a failure.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  auto moved = rtf::rot_z<World>(0.5) * pose;
  (void)moved;
}
