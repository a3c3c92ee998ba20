// expect: rtf: dimension mismatch
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform2<World, Body> t;
  auto p = t * rtf::Point<Body>(1, 2, 3);
  (void)p;
}
