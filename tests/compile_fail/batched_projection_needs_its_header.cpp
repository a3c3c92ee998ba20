// expect: rtf: Camera's batched project() and project_with_jacobians() run the projection kernel
// expect: #include <rtf/camera/batched.hpp> before the call
// The batched kernel is not in <rtf/rtf.hpp>: calling it without its header says which to include.
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  const rtf::Camera<Cam, World> camera(rtf::Intrinsics<double>(500, 500, 320, 240), rtf::Transform<Cam, World>());
  const double xyz[3] = {0, 0, 1};
  double uv[2];
  return static_cast<int>(camera.project(xyz, 1, uv));
}
