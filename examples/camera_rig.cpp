// camera_rig: a vehicle in the world with two forward-looking cameras (a stereo pair).
// Projects a point cloud into both, backprojects one pixel at its depth, triangulates the
// same point from the two pixels, recovers a camera from its projection matrix, and shows
// what a point behind the cameras gives.
#include <rtf/camera/batched.hpp>  // Camera::project of a batch of points
#include <rtf/rtf.hpp>

#include <cmath>
#include <cstdio>

RTF_FRAME(World);
RTF_FRAME(Vehicle);     // x forward, y left, z up (ROS base_link)
RTF_FRAME(LeftCamera);  // optical frames: x right, y down, z forward
RTF_FRAME(RightCamera);

namespace {

// The midpoint of the shortest segment between two rays: the least-squares intersection
// of the lines o1 + s d1 and o2 + t d2 (unit directions).
rtf::Point<World> triangulate(const rtf::Ray<World>& a, const rtf::Ray<World>& b) {
  const rtf::Vector<World> w0 = a.origin - b.origin;
  const double cos_angle = a.direction.dot(b.direction);
  const double d = a.direction.dot(w0), e = b.direction.dot(w0);
  const double denominator = 1 - cos_angle * cos_angle;  // 0 for parallel rays
  const double s = (cos_angle * e - d) / denominator, t = (e - cos_angle * d) / denominator;
  const rtf::Point<World> on_a = a.at(s), on_b = b.at(t);
  return on_a + (on_b - on_a) * 0.5;
}

}  // namespace

int main() {
  bool ok = true;
  const auto check = [&ok](bool condition, const char* what) {
    std::printf("%-62s %s\n", what, condition ? "ok" : "FAILED");
    ok = ok && condition;
  };

  // The vehicle at (10, 5, 0) heading 30 degrees left of the world x axis.
  const rtf::Transform<World, Vehicle> T_world_vehicle(rtf::rot_z<World>(0.5235987755982988).relabel<World, Vehicle>(),
                                                       rtf::Vector<World>(10, 5, 0));
  // Both cameras 1.4 m up, 0.25 m either side of the centre line, looking along the
  // vehicle's x axis: the optical z axis is the vehicle's x, optical x its -y, optical y its -z.
  const Eigen::Matrix3d optical_in_vehicle = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  const rtf::Transform<Vehicle, LeftCamera> T_vehicle_left(
      rtf::Rotation<Vehicle, LeftCamera>::from_matrix(optical_in_vehicle), rtf::Vector<Vehicle>(1.2, 0.25, 1.4));
  const rtf::Transform<Vehicle, RightCamera> T_vehicle_right(
      rtf::Rotation<Vehicle, RightCamera>::from_matrix(optical_in_vehicle), rtf::Vector<Vehicle>(1.2, -0.25, 1.4));

  const rtf::Intrinsics<double> k(700, 700, 320, 240);
  const auto left = rtf::Camera<LeftCamera, World>::from_pose(k, T_world_vehicle * T_vehicle_left);
  const auto right = rtf::Camera<RightCamera, World>::from_pose(k, T_world_vehicle * T_vehicle_right);
  // (rtf::Camera<LeftCamera, World>::from_pose(k, T_world_vehicle * T_vehicle_right) does
  // not compile: the pose is a Transform<World, RightCamera>.)

  // A cloud: a wall of points 6 to 20 m ahead of the vehicle, given in the vehicle frame
  // and moved to the world once.
  rtf::Points<Vehicle> cloud_in_vehicle(300);
  for (std::size_t i = 0; i < 300; ++i) {
    const double forward = 6 + double(i % 15), lateral = -3 + 0.3 * double(i / 15), height = 0.5 + 0.1 * double(i % 7);
    cloud_in_vehicle.set(i, rtf::Point<Vehicle>(forward, lateral, height));
  }
  const rtf::Points<World> cloud = T_world_vehicle * cloud_in_vehicle;

  const rtf::Pixels<double> in_left = left.project(cloud);
  const rtf::Pixels<double> in_right = right.project(cloud);
  std::size_t seen_by_both = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto inside = [](const rtf::Pixel<double>& p) {
      return p.is_valid() && p.u() >= 0 && p.u() < 640 && p.v() >= 0 && p.v() < 480;
    };
    if (inside(in_left[i]) && inside(in_right[i])) ++seen_by_both;
  }
  std::printf("%zu of %zu points are inside both 640x480 images\n", seen_by_both, cloud.size());
  check(seen_by_both > 200, "most of the wall is seen by both cameras");
  // The pair is rectified (same orientation, offset along optical x): equal rows, and the
  // disparity is f b / depth.
  const std::size_t i = 37;
  const double depth = (left.extrinsics() * cloud[i]).z();
  std::printf("point %zu: left (%.3f, %.3f), right (%.3f, %.3f), depth %.3f m\n", i, in_left[i].u(), in_left[i].v(),
              in_right[i].u(), in_right[i].v(), depth);
  check(std::abs(in_left[i].v() - in_right[i].v()) < 1e-9, "a rectified pair sees a point in the same image row");
  check(std::abs((in_left[i].u() - in_right[i].u()) - 700 * 0.5 / depth) < 1e-9, "disparity = f * baseline / depth");

  // Backprojection: the left pixel at the point's depth (its camera z) is the point.
  const rtf::Point<World> back = left.backproject(in_left[i], depth);
  check(back.is_approx(cloud[i], 1e-9), "backproject(pixel, depth) gives the world point back");

  // Triangulation from the two pixels alone: intersect the two viewing rays.
  const rtf::Point<World> triangulated = triangulate(left.ray(in_left[i]), right.ray(in_right[i]));
  std::printf("triangulated (%.6f, %.6f, %.6f), true (%.6f, %.6f, %.6f)\n", triangulated.x(), triangulated.y(),
              triangulated.z(), cloud[i].x(), cloud[i].y(), cloud[i].z());
  check(triangulated.is_approx(cloud[i], 1e-9), "the two rays meet at the world point");

  // A projection matrix, known only up to scale (here -2.5, as a DLT may return it),
  // decomposed into K, R and t: K with a positive diagonal, R a rotation.
  const Eigen::Matrix<double, 3, 4> p = -2.5 * left.projection_matrix();
  const auto recovered = rtf::Camera<LeftCamera, World>::from_projection_matrix(p);
  check(recovered.intrinsics().matrix().isApprox(k.matrix(), 1e-12), "from_projection_matrix recovers K");
  check(recovered.extrinsics().is_approx(left.extrinsics(), 1e-12), "... and the pose [R | t]");
  check(recovered.center().is_approx((T_world_vehicle * T_vehicle_left).origin(), 1e-12), "... and the centre");

  // A point behind the vehicle has no image: NaN, not a mirrored pixel.
  const rtf::Point<World> behind = T_world_vehicle * rtf::Point<Vehicle>(-5, 0, 1);
  const rtf::Pixel<double> none = left.project(behind);
  std::printf("point behind the cameras projects to (%f, %f)\n", none.u(), none.v());
  check(!none.is_valid() && std::isnan(none.u()) && std::isnan(none.v()), "a point behind the camera gives NaN");
  check(!left.try_project(behind).has_value(), "try_project says there is no pixel");

  std::printf("%s\n", ok ? "camera rig ok" : "camera rig FAILED");
  return ok ? 0 : 1;
}
