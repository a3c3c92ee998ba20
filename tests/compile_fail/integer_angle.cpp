// expect: rtf: an angle must be a floating-point
#include <rtf/rtf.hpp>
struct World {};
int main() {
  auto r = rtf::rot_x<World>(1);
  (void)r;
}
