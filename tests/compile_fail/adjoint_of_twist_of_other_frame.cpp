// expect: rtf: frame mismatch
// expect: X<To, From> * xi carries a tangent of From into To (the adjoint)
// expect: adjoint_must_accept<Body, World>
// T_world_body carries twists of Body into World; a twist of World is already there.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  const rtf::Twist<World> xi;
  auto carried = pose * xi;
  (void)carried;
}
