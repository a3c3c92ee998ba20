// expect: rtf: dimension mismatch
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Point2<World> p(1, 2);
  const rtf::Point<World> q(1, 2, 3);
  auto d = p - q;
  (void)d;
}
