// autodiff: a reprojection residual written once with rtf types, evaluated in double and
// with ceres::Jet, whose derivatives are checked against Camera::project_with_jacobians'
// typed Jacobians: Jacobian<Pixel, Point<World>> in the world point, Jacobian<Pixel,
// Twist<Cam>> in a left perturbation of the camera pose, exp(delta_cam) * T_cam_world, and,
// by the chain rule with the adjoint, Jacobian<Pixel, Twist<World>> in a right one,
// T_cam_world * exp(delta_world).
#include <ceres/jet.h>
#include <rtf/rtf.hpp>

#include <cmath>
#include <cstdio>

RTF_FRAME(World);
RTF_FRAME(Cam);

namespace {

// What a bundle adjuster minimises: the pixel a camera predicts for a point, minus the
// pixel observed. Scalar-generic, so a cost function can hand it Jets.
template <class T>
Eigen::Matrix<T, 2, 1> reprojection_residual(const rtf::Camera<Cam, World, T>& camera,
                                             const rtf::Point<World, T>& point, const rtf::Pixel<double>& observed) {
  const rtf::Pixel<T> predicted = camera.project(point);
  return {predicted.u() - T(observed.u()), predicted.v() - T(observed.v())};
}

}  // namespace

int main() {
  using Jet = ceres::Jet<double, 9>;  // d/d(rho, omega) of the pose, then d/d(x, y, z) of the point

  const rtf::Intrinsics<double> k(620, 610, 318, 245, 0.5);
  const rtf::Transform<Cam, World> T_cam_world(rtf::Rotation<Cam, World>::from_euler<rtf::rpy>(0.3, -0.4, 0.2),
                                               rtf::Vector<Cam>(0.2, -0.1, 3.0));
  const rtf::Camera<Cam, World> camera(k, T_cam_world);
  const rtf::Point<World> point(0.4, -0.3, 1.2);
  const rtf::Pixel<double> observed(300.0, 260.0);

  const Eigen::Vector2d residual = reprojection_residual(camera, point, observed);
  std::printf("residual in double: (%.6f, %.6f) px\n", residual.x(), residual.y());

  // The same function in Jets: the pose perturbed on the left by a zero twist of Cam whose six
  // components are the first six derivative slots, the point's coordinates the last three.
  Eigen::Matrix<Jet, 6, 1> slots;
  for (int i = 0; i < 6; ++i) slots(i) = Jet(0.0, i);
  const rtf::Twist<Cam, Jet> delta_cam(slots);
  const rtf::Intrinsics<Jet> k_jet(Jet(k.fx()), Jet(k.fy()), Jet(k.cx()), Jet(k.cy()), Jet(k.skew()));
  const rtf::Camera<Cam, World, Jet> camera_jet(k_jet, rtf::exp(delta_cam) * T_cam_world.cast<Jet>());
  const rtf::Point<World, Jet> point_jet(Jet(point.x(), 6), Jet(point.y(), 7), Jet(point.z(), 8));
  const Eigen::Matrix<Jet, 2, 1> r = reprojection_residual(camera_jet, point_jet, observed);

  Eigen::Matrix<double, 2, 6> autodiff_pose;
  Eigen::Matrix<double, 2, 3> autodiff_point;
  for (int row = 0; row < 2; ++row) {
    autodiff_pose.row(row) = r(row).v.head<6>().transpose();
    autodiff_point.row(row) = r(row).v.tail<3>().transpose();
  }

  // The same pose perturbed on the right, by a twist of World: T_cam_world * exp(delta_world).
  const rtf::Twist<World, Jet> delta_world(slots);
  const rtf::Camera<Cam, World, Jet> camera_right(k_jet, T_cam_world.cast<Jet>() * rtf::exp(delta_world));
  const Eigen::Matrix<Jet, 2, 1> r_right = reprojection_residual(camera_right, point.cast<Jet>(), observed);
  Eigen::Matrix<double, 2, 6> autodiff_right;
  for (int row = 0; row < 2; ++row) autodiff_right.row(row) = r_right(row).v.head<6>().transpose();

  // The analytic Jacobians say in their types what they differentiate by.
  const rtf::ProjectionJacobians<Cam, World, double> analytic = camera.project_with_jacobians(point);
  const rtf::Jacobian<rtf::Pixel<double>, rtf::Point<World>>& J_pixel_point = analytic.J_pixel_point;
  const rtf::Jacobian<rtf::Pixel<double>, rtf::Twist<Cam>>& J_pixel_left = analytic.J_pixel_pose;
  // Right from left by the chain rule: d pixel / d delta_world = J_left * Ad(T_cam_world). A
  // product whose inner types differ (a Twist<World> Jacobian times one in Twist<Cam>) would not compile.
  const rtf::Jacobian<rtf::Pixel<double>, rtf::Twist<World>> J_pixel_right =
      J_pixel_left * rtf::adjoint_jacobian(T_cam_world);

  const double value_error = std::abs(r(0).a - residual.x()) + std::abs(r(1).a - residual.y());
  const double pose_error = (autodiff_pose - J_pixel_left.matrix()).cwiseAbs().maxCoeff();
  const double right_error = (autodiff_right - J_pixel_right.matrix()).cwiseAbs().maxCoeff();
  const double point_error = (autodiff_point - J_pixel_point.matrix()).cwiseAbs().maxCoeff();
  const double scale = J_pixel_left.matrix().cwiseAbs().maxCoeff();

  std::printf("d residual / d (rho, omega), autodiff:\n");
  for (int row = 0; row < 2; ++row) {
    std::printf("  ");
    for (int c = 0; c < 6; ++c) std::printf(" %10.4f", autodiff_pose(row, c));
    std::printf("\n");
  }
  std::printf(
      "largest difference to project_with_jacobians: pose (left) %.2e, pose (right) %.2e, point %.2e (entries up to "
      "%.1f)\n",
      pose_error, right_error, point_error, scale);

  const bool ok =
      value_error < 1e-12 && pose_error < 1e-9 * scale && right_error < 1e-9 * scale && point_error < 1e-9 * scale;
  std::printf("%s\n", ok ? "autodiff and analytic Jacobians agree" : "Jacobians FAILED to agree");
  return ok ? 0 : 1;
}
