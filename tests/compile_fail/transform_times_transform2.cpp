// expect: rtf: dimension mismatch
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> a;
  const rtf::Transform2<Body, Body> b;
  auto c = a * b;
  (void)c;
}
