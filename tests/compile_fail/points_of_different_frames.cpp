// expect: rtf: frame mismatch
// expect: points and vectors of different frames never mix
// expect: frames_must_match<World, Camera>
#include <rtf/rtf.hpp>
struct World {};
struct Camera {};
int main() {
  const rtf::Point<World> p(1, 2, 3);
  const rtf::Point<Camera> q(4, 5, 6);
  auto d = p - q;
  (void)d;
}
