// expect: rtf: frame mismatch
// expect: X<To, From> applies only to points and vectors in its From frame
// expect: map_must_accept<Body, Camera>
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Transform<World, Body> T_world_body;
  const rtf::Point<Camera> p_camera(1, 2, 3);
  auto p = T_world_body * p_camera;
  (void)p;
}
