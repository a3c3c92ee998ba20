// expect: rtf: frame mismatch
// expect: a pose X<A, B> between two frames has no tangent of either
// expect: use rminus(T1, T0) or lminus(T1, T0)
// expect: log_needs_a_motion<World, Body>
// log() of a pose Transform<World, Body> would be a twist of which frame? Neither.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  auto xi = pose.log();
  (void)xi;
}
