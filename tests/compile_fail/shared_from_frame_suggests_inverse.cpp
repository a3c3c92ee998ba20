// expect: rtf: frame mismatch
// expect: did you mean a * b.inverse()?
// T_world_camera * T_body_camera: both map from Camera; the fix is T_world_camera * T_body_camera.inverse().
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Transform<World, Camera> a;
  const rtf::Transform<Body, Camera> b;
  auto c = a * b;
  (void)c;
}
