// expect: rtf: frame mismatch
// expect: did you mean b * a?
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Transform<Body, Camera> a;
  const rtf::Transform<World, Body> b;
  auto c = a * b;
  (void)c;
}
