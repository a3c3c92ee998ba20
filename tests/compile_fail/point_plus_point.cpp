// expect: rtf: point + point is undefined
// Positions do not add; only point + vector and point - point are defined.
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Point<World> p(1, 2, 3), q(4, 5, 6);
  auto r = p + q;
  (void)r;
}
