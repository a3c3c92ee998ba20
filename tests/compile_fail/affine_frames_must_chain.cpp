// expect: rtf: frame mismatch
// expect: frames_must_chain<World, Body, Camera, Body>
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Affine3<World, Body> a;
  const rtf::Affine3<Camera, Body> b;
  auto c = a * b;
  (void)c;
}
