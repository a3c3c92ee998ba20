// pose_refinement: a camera pose refined from 2D-3D correspondences (the last step of PnP) by
// Gauss-Newton, with the batched project_with_jacobians: one call per iteration gives every
// point's pixel and its 2x6 Jacobian by the left perturbation of the extrinsics, in per-point
// row-major blocks (Ceres' layout), through OpenCV's radial-tangential lens. Each step is a
// Twist<Cam>, the tangent the Jacobian's columns are on, applied as exp(delta) * extrinsics.
#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

RTF_FRAME(World);
RTF_FRAME(Cam);

using Lens = rtf::RadialTangential<double>;
using LensCamera = rtf::Camera<Cam, World, Lens>;

int main() {
  const rtf::Intrinsics<double> k(820, 810, 330, 250);
  const Lens lens(-0.28, 0.07, 1e-3, -5e-4, 0.01);  // OpenCV's k1 k2 p1 p2 k3
  const rtf::Transform<Cam, World> truth(rtf::Rotation<Cam, World>::from_euler<rtf::rpy>(0.2, -0.1, 0.4),
                                         rtf::Vector<Cam>(0.3, -0.2, 5.0));
  const LensCamera true_camera(k, truth, lens);

  // 200 world points in front of the camera, and the pixels it sees them at.
  const std::size_t n = 200;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1.5, 1.5);
  std::vector<double> xyz(3 * n), observed(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const rtf::Point<World> p(uniform(rng), uniform(rng), uniform(rng));
    xyz[3 * i] = p.x();
    xyz[3 * i + 1] = p.y();
    xyz[3 * i + 2] = p.z();
  }
  const std::size_t seen = true_camera.project(xyz.data(), n, observed.data());

  // Start 0.1 rad and 0.3 m away, and iterate: residuals and Jacobians of all points in one call.
  rtf::Transform<Cam, World> extrinsics =
      rtf::exp(rtf::Twist<Cam>(rtf::Vector<Cam>(0.3, -0.2, 0.1), rtf::Vector<Cam>(0.05, -0.08, 0.03))) * truth;
  std::vector<double> uv(2 * n), J_pixel_pose(12 * n);
  double rms = 0;
  int iterations = 0;
  for (; iterations < 20; ++iterations) {
    const LensCamera camera(k, extrinsics, lens);
    const std::size_t valid = camera.project_with_jacobians(xyz.data(), n, uv.data(), nullptr, J_pixel_pose.data());
    Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    double squared = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isnan(uv[2 * i]) || std::isnan(observed[2 * i])) continue;  // no pixel: not a residual
      const Eigen::Map<const Eigen::Matrix<double, 2, 6, Eigen::RowMajor>> j(J_pixel_pose.data() + 12 * i);
      const Eigen::Vector2d r(uv[2 * i] - observed[2 * i], uv[2 * i + 1] - observed[2 * i + 1]);
      h += j.transpose() * j;
      g += j.transpose() * r;
      squared += r.squaredNorm();
    }
    rms = std::sqrt(squared / static_cast<double>(valid));
    if (rms < 1e-9) break;
    const rtf::Twist<Cam> delta(Eigen::Matrix<double, 6, 1>(-h.ldlt().solve(g)));
    extrinsics = rtf::exp(delta) * extrinsics;  // the left perturbation: a Twist<Cam>
  }

  const double rotation_error = rtf::log(extrinsics * truth.inverse()).omega().eigen().norm();
  const double translation_error = (extrinsics.translation() - truth.translation()).eigen().norm();
  std::printf("%zu of %zu points seen; %d Gauss-Newton iterations, rms reprojection error %.2e px\n", seen, n,
              iterations, rms);
  std::printf("pose error: rotation %.2e rad, translation %.2e m\n", rotation_error, translation_error);
  const bool ok = rms < 1e-9 && rotation_error < 1e-10 && translation_error < 1e-9 && iterations < 20;
  std::printf("%s\n", ok ? "pose refinement converged" : "MISMATCH: pose refinement did not converge");
  return ok ? 0 : 1;
}
