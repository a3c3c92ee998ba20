// expect: rtf: frame mismatch
// expect: a and b map the same two frames
// expect: a.inverse() * b (an X<B, B>, in B) or a * b.inverse() (an X<A, A>, in A)
// Two poses of the same tool: the motion between them, in the tool's frame, is
// a.inverse() * b; a * b.inverse() is the same motion seen from World.
#include <rtf/rtf.hpp>
struct World {};
struct Tool {};
int main() {
  const rtf::Transform<World, Tool> a;
  const rtf::Transform<World, Tool> b;
  const rtf::Transform<Tool, Tool> d = a * b;
  (void)d;
}
