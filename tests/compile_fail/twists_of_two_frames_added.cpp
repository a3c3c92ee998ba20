// expect: rtf: frame mismatch
// expect: tangents of different frames never mix
// expect: carry one into the other's frame first with the adjoint
// expect: tangents_must_share_frame<Body, World>
// Twists of different frames are coordinates in different bases: they never add.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Twist<Body> a;
  const rtf::Twist<World> b;
  auto sum = a + b;
  (void)sum;
}
