// expect: rtf: frame mismatch
// expect: .relabel<NewTo, NewFrom>()
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Transform<World, Body> T_world_body;
  rtf::Transform<World, Camera> T_world_camera = T_world_body;
  (void)T_world_camera;
}
