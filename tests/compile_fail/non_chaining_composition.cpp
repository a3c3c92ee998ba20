// expect: rtf: frame mismatch
// expect: frames_must_chain<World, Body, Camera, Link>
// Transform<World, Body> * Transform<Camera, Link>: Body is not Camera.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
struct Link {};
int main() {
  rtf::Transform<World, Body> a;
  rtf::Transform<Camera, Link> b;
  auto c = a * b;
  (void)c;
}
