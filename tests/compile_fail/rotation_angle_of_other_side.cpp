// expect: rtf: frame mismatch
// expect: x * exp(tau) perturbs x : X<A, B> on the right, by a tangent of B
// expect: tangent_must_perturb_its_side<true, World, Body, World>
// In the plane as in space: rplus(R, a) is R * exp(a), a rotation angle of R's From frame,
// even though SO(2)'s two perturbations are the same number.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Rotation2<World, Body> heading;
  const rtf::RotationAngle<World> a_world(0.1);
  auto perturbed = rtf::rplus(heading, a_world);
  (void)perturbed;
}
