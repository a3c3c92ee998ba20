// expect: rtf: frame mismatch
// expect: a compose() step carries a frame other than compose's
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  auto r = rtf::compose<World, Body>(rtf::current(rtf::rot_x<Camera>(0.1)));
  (void)r;
}
