// expect: rtf: a point or vector in the plane has two coordinates (x, y), in space three (x, y, z)
// A vector of space built from two numbers.
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Vector<World> v(1.0, 2.0);
  (void)v;
}
