// expect: rtf: Jacobian mismatch
// expect: the chain rule J_c_b * J_b_a needs the left factor's In
// expect: jacobians_must_chain<rtf::Twist<Body
// J_compose_x (right) is a Jacobian<Twist<Link>, Twist<Body>>; J_inverse_x(x) a
// Jacobian<Twist<World>, Twist<Body>>: their product chains nothing.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Link {};
int main() {
  const rtf::Transform<World, Body> x;
  const rtf::Transform<Body, Link> y;
  auto wrong = rtf::J_compose_x(x, y) * rtf::J_inverse_x(x);
  (void)wrong;
}
