// expect: rtf: frame mismatch
// expect: exp of a tangent of frame F is a motion X<F, F>, not a map between two frames
// expect: or use from_exp_coordinates for frame-free coordinates
// expect: exp_must_give_motion_of_its_frame<World, Body, Body>
// Transform<World, Body>::exp has no meaning: exp gives motions of one frame.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Twist<Body> xi;
  auto pose = rtf::Transform<World, Body>::exp(xi);
  (void)pose;
}
