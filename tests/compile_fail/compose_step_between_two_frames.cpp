// expect: rtf: current() and fixed() take a motion
// A pose between two frames is not a motion about one frame's axes.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  auto step = rtf::current(pose);
  (void)step;
}
