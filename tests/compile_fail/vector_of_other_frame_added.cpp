// expect: rtf: frame mismatch
// expect: frames_must_match<World, Camera>
#include <rtf/rtf.hpp>
struct World {};
struct Camera {};
int main() {
  const rtf::Point<World> p(1, 2, 3);
  const rtf::Vector<Camera> v(0, 0, 1);
  auto q = p + v;
  (void)q;
}
