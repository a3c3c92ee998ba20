// expect: rtf: frame mismatch
// expect: expressed_in applies to a motion X<F, F>
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Rotation<World, Body> not_a_motion;
  const rtf::Rotation<World, Body> r01;
  auto b = not_a_motion.expressed_in(r01);
  (void)b;
}
