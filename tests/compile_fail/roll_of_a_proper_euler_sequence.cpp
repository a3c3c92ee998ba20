// expect: rtf: roll(), pitch() and yaw() name the angles of rtf::rpy
// z-y-z angles are not roll, pitch and yaw: their names would be a wrong reading.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const auto angles = rtf::Rotation<World, Body>::identity().to_euler<rtf::euler_zyz>();
  return static_cast<int>(angles.roll());
}
