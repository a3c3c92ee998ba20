// autodiff: a reprojection residual written once with rtf types, evaluated in double and
// with ceres::Jet, whose derivatives are checked against Camera::project_with_jacobians:
// the 2x3 Jacobian in the world point and the 2x6 Jacobian in a left perturbation of the
// camera pose, exp(delta) * T_cam_world with delta = (rho, omega).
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

  // The same function in Jets: the pose perturbed on the left by a zero twist whose six
  // components are the first six derivative slots, the point's coordinates the last three.
  Eigen::Matrix<Jet, 6, 1> delta;
  for (int i = 0; i < 6; ++i) delta(i) = Jet(0.0, i);
  const rtf::Intrinsics<Jet> k_jet(Jet(k.fx()), Jet(k.fy()), Jet(k.cx()), Jet(k.cy()), Jet(k.skew()));
  const rtf::Camera<Cam, World, Jet> camera_jet(k_jet,
                                                rtf::Transform<Cam, Cam, Jet>::exp(delta) * T_cam_world.cast<Jet>());
  const rtf::Point<World, Jet> point_jet(Jet(point.x(), 6), Jet(point.y(), 7), Jet(point.z(), 8));
  const Eigen::Matrix<Jet, 2, 1> r = reprojection_residual(camera_jet, point_jet, observed);

  Eigen::Matrix<double, 2, 6> autodiff_pose;
  Eigen::Matrix<double, 2, 3> autodiff_point;
  for (int row = 0; row < 2; ++row) {
    autodiff_pose.row(row) = r(row).v.head<6>().transpose();
    autodiff_point.row(row) = r(row).v.tail<3>().transpose();
  }

  const rtf::ProjectionJacobians<double> analytic = camera.project_with_jacobians(point);
  const double value_error = std::abs(r(0).a - residual.x()) + std::abs(r(1).a - residual.y());
  const double pose_error = (autodiff_pose - analytic.J_pixel_pose).cwiseAbs().maxCoeff();
  const double point_error = (autodiff_point - analytic.J_pixel_point).cwiseAbs().maxCoeff();
  const double scale = analytic.J_pixel_pose.cwiseAbs().maxCoeff();

  std::printf("d residual / d (rho, omega), autodiff:\n");
  for (int row = 0; row < 2; ++row) {
    std::printf("  ");
    for (int c = 0; c < 6; ++c) std::printf(" %10.4f", autodiff_pose(row, c));
    std::printf("\n");
  }
  std::printf("largest difference to project_with_jacobians: pose %.2e, point %.2e (entries up to %.1f)\n", pose_error,
              point_error, scale);

  const bool ok = value_error < 1e-12 && pose_error < 1e-9 * scale && point_error < 1e-9 * scale;
  std::printf("%s\n", ok ? "autodiff and analytic Jacobians agree" : "Jacobians FAILED to agree");
  return ok ? 0 : 1;
}
