// expect: rtf: frame mismatch
// expect: x *= y keeps x's frames, so y must be a motion of x's From frame
// pose * t_body_tool chains, but it is a Transform<World, Tool>: it cannot be stored in pose.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Tool {};
int main() {
  rtf::Transform<World, Body> pose;
  const rtf::Transform<Body, Tool> t_body_tool;
  pose *= t_body_tool;
}
