// expect: rtf: frame mismatch
// expect: map_must_accept<Body, Camera>
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Projective2<World, Body> h;
  const rtf::Homogeneous2<Camera> x;
  auto y = h * x;
  (void)y;
}
