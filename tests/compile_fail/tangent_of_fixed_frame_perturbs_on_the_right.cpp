// expect: rtf: frame mismatch
// expect: such as exp of a tangent of F
// expect: write motion * pose, not pose * motion
// expect: frames_must_chain<World, Body, World, World>
// A twist of World perturbs a pose Transform<World, Body> on the left, never on the right.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  const rtf::Twist<World> xi_world(Eigen::Matrix<double, 6, 1>::Zero());
  auto perturbed = pose * rtf::exp(xi_world);
  (void)perturbed;
}
