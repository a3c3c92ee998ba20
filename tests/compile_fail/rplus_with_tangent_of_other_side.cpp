// expect: rtf: frame mismatch
// expect: x * exp(tau) perturbs x : X<A, B> on the right, by a tangent of B
// expect: a tangent of A perturbs on the left: exp(tau) * x
// expect: tangent_must_perturb_its_side<true, World, Body, World>
// rplus(x, tau) is x * exp(tau): tau must be a tangent of x's From frame.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  const rtf::Twist<World> xi_world;
  auto perturbed = rtf::rplus(pose, xi_world);
  (void)perturbed;
}
