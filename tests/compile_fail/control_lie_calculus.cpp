// expect: compiles
// The right-hand pairings of everything the Lie-calculus snippets get wrong.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Link {};
int main() {
  const rtf::Transform<World, Body> pose;
  const rtf::Twist<World> xi_world;
  const rtf::Twist<Body> xi_body;
  const rtf::Transform<World, Body> left = rtf::exp(xi_world) * pose;
  const rtf::Transform<World, Body> right = pose * rtf::exp(xi_body);
  const rtf::Transform<World, Body> plus = rtf::rplus(pose, xi_body);
  const rtf::Twist<Body> difference = rtf::rminus(right, pose);
  const rtf::Twist<World> carried = pose * xi_body;
  const rtf::Twist<World> sum = xi_world + carried;
  const rtf::Transform<Body, Link> y;
  const rtf::Jacobian<rtf::Twist<World>, rtf::Twist<Body>> chained =
      rtf::J_inverse_x(pose * y) * rtf::J_compose_x(pose, y);
  const rtf::Transform<Body, Body> motion = rtf::exp(xi_body);
  const rtf::Twist<Body> logged = motion.log();
  const rtf::Rotation2<World, Body> heading;
  const rtf::Rotation2<World, Body> turned = rtf::rplus(heading, rtf::RotationAngle<Body>(0.1));
  const rtf::Jacobian<rtf::Point2<World>, rtf::RotationAngle<Body>> j_turn = rtf::J_act_x(heading, rtf::Point2<Body>());
  (void)left, (void)right, (void)plus, (void)difference, (void)sum, (void)chained, (void)logged, (void)turned,
      (void)j_turn;
}
