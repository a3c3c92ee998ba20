// expect: compiles
// With <rtf/camera/batched.hpp> every batched project() and project_with_jacobians() of Camera
// compiles (the control of batched_projection_needs_its_header.cpp and
// batched_jacobians_need_their_header.cpp).
#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  const rtf::Camera<Cam, World> camera(rtf::Intrinsics<double>(500, 500, 320, 240), rtf::Transform<Cam, World>());
  const double xyz[3] = {0, 0, 1};
  double uv[2];
  const double x = 0, y = 0, z = 1;
  double u, v;
  const rtf::Pixels<double> pixels = camera.project(rtf::Points<World>(1));
  const rtf::Camera<Cam, World, float> small(rtf::Intrinsics<float>(500, 500, 320, 240),
                                             rtf::Transform<Cam, World, float>());
  const float xyz_f[3] = {0, 0, 1};
  float uv_f[2];
  double J_pixel_point[6], J_pixel_pose[12];
  return static_cast<int>(camera.project(xyz, 1, uv) + camera.project(&x, &y, &z, 1, &u, &v) + pixels.size() +
                          small.project(xyz_f, 1, uv_f) +
                          camera.project_with_jacobians(xyz, 1, uv, J_pixel_point, J_pixel_pose) +
                          camera.project_with_jacobians(&x, &y, &z, 1, &u, &v, J_pixel_point, J_pixel_pose));
}
