// expect: rtf: frame mismatch
// expect: a fixed-frame motion is pre-multiplied
// pose *= m is pose = pose * m: a motion about the fixed (World) axes cannot go there.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
int main() {
  rtf::Transform<World, Body> pose;
  pose *= rtf::trans_x<World>(0.1);
}
