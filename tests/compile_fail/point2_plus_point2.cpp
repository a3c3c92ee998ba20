// expect: rtf: point + point is undefined
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Point2<World> p(1, 2), q(3, 4);
  auto r = p + q;
  (void)r;
}
