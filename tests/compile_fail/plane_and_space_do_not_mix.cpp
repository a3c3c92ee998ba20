// expect: rtf: dimension mismatch
// A plane rotation cannot act on a 3-D point.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Rotation2<World, Body> r;
  auto p = r * rtf::Point<Body>(1, 2, 3);
  (void)p;
}
