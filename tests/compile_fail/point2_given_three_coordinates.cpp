// expect: rtf: a point or vector in the plane has two coordinates (x, y), in space three (x, y, z)
// A point of the plane built from three numbers (a space point was meant, or a typo).
#include <rtf/rtf.hpp>
struct World {};
int main() {
  const rtf::Point2<World> p(1.0, 2.0, 3.0);
  (void)p;
}
