// expect: rtf: frame mismatch
// expect: a fixed-frame motion is pre-multiplied
// expect: frames_must_chain<World, Body, World, World>
// A motion about the fixed (world) axes cannot go on the right of a pose.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  const auto about_world_z = rtf::rot_z<World>(0.5);
  auto moved = pose * about_world_z;
  (void)moved;
}
