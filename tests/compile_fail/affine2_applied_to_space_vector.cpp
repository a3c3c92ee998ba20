// expect: rtf: dimension mismatch
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Affine2<World, World> a;
  auto v = a * rtf::Vector<World>(1, 2, 3);
  (void)v;
}
