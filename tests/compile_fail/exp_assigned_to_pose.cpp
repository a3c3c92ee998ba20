// expect: rtf: frame mismatch
// expect: a motion X<F, F> (such as exp of a tangent of F) is not a pose X<A, B>
// expect: frames_must_be_equal<World, Body, Body, Body>
// exp of a twist of Body is a motion of Body, Transform<Body, Body>, not a pose.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Twist<Body> xi;
  const rtf::Transform<World, Body> pose = rtf::exp(xi);
  (void)pose;
}
