// expect: rtf: frame mismatch
// expect: did you mean a.inverse() * b?
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Rotation<World, Camera> a;
  const rtf::Rotation<World, Body> b;
  auto c = a * b;
  (void)c;
}
