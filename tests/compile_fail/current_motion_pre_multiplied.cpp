// expect: rtf: frame mismatch
// expect: a current-frame motion is post-multiplied
// expect: frames_must_chain<Body, Body, World, Body>
// A motion about the body's own (current) axes cannot go on the left of its pose.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  const rtf::Transform<World, Body> pose;
  const auto about_body_x = rtf::trans_x<Body>(1.0);
  auto moved = about_body_x * pose;
  (void)moved;
}
