// expect: rtf: dimension mismatch
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Projective2<World, World> a;
  const rtf::Projective3<World, World> b;
  auto c = a * b;
  (void)c;
}
