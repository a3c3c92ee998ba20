// expect: rtf: frame mismatch
// expect: frames_must_match<World, Camera>
#include <rtf/rtf.hpp>
struct World {};
struct Camera {};
int main() {
  const rtf::Line2<World> l(1, 0, 0);
  const rtf::Line2<Camera> m(0, 1, 0);
  auto x = rtf::meet(l, m);
  (void)x;
}
