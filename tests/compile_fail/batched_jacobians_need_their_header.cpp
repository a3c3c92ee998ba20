// expect: rtf: Camera's batched project() and project_with_jacobians() run the projection kernel
// expect: #include <rtf/camera/batched.hpp> before the call
// The batched Jacobians run the same kernel: without its header the call says which to include.
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  const rtf::Camera<Cam, World> camera(rtf::Intrinsics<double>(500, 500, 320, 240), rtf::Transform<Cam, World>());
  const double xyz[3] = {0, 0, 1};
  double uv[2], J_pixel_point[6], J_pixel_pose[12];
  return static_cast<int>(camera.project_with_jacobians(xyz, 1, uv, J_pixel_point, J_pixel_pose));
}
