// Fuzzes undistortion: for any lens coefficients (the wide-angle models' within their ranges),
// target and options it terminates; it never reports success for a NaN or Inf target; when it
// reports success the point is finite and its distortion is the target within the reported
// residual, itself within the tolerance.
#include <rtf/camera/distortion.hpp>
#include <rtf/camera/wide_angle.hpp>

#include <cmath>

#include "fuzz_input.hpp"

namespace {

template <class Model>
void check(const Model& model, const Eigen::Vector2d& target, const rtf::UndistortOptions<double>& options) {
  const rtf::Undistorted<double> result = model.undistort(target, options);
  rtf_fuzz::require(result.iterations >= 0 && result.iterations <= options.max_iterations,
                    "the iteration count is within max_iterations");
  if (!target.allFinite()) rtf_fuzz::require(!result.converged, "a NaN or Inf target never converges");
  if (result.converged) {
    rtf_fuzz::require(result.point.allFinite(), "a converged point is finite");
    rtf_fuzz::require(result.residual <= options.tolerance, "a converged residual meets the tolerance");
    const double error = (model.distort(result.point) - target).norm();
    rtf_fuzz::require(error <= result.residual * (1 + 1e-12) + 1e-300, "the residual is what it says");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  const std::uint8_t mode = in.byte();
  // Coefficients of real lenses are O(1); the target any bits or within the image.
  const Eigen::Vector2d target =
      (mode & 1) ? Eigen::Vector2d(in.real(), in.real()) : Eigen::Vector2d(in.bounded(3), in.bounded(3));
  rtf::UndistortOptions<double> options;
  options.tolerance = std::ldexp(1.0, -int(in.byte() % 60));
  options.max_iterations = int(in.byte() % 40);
  if (mode & 2) {
    const rtf::RadialTangential<double> model{in.bounded(2), in.bounded(2), in.bounded(0.1), in.bounded(0.1),
                                              in.bounded(2)};
    check(model, target, options);
  } else if (mode & 16) {
    const rtf::RationalThinPrism<double> model{in.bounded(2),   in.bounded(2),   in.bounded(0.1), in.bounded(0.1),
                                               in.bounded(2),   in.bounded(2),   in.bounded(2),   in.bounded(2),
                                               in.bounded(0.1), in.bounded(0.1), in.bounded(0.1), in.bounded(0.1)};
    check(model, target, options);
  } else if (mode & 32) {
    // A wide-angle model (mode's two high bits), its parameters within its range or refused.
    const double p0 = in.bounded(4), p1 = in.bounded(4);
    switch (mode >> 6) {
      case 0:
        if (const auto model = rtf::Unified<double>::try_from_coefficients(p0)) check(*model, target, options);
        break;
      case 1:
        if (const auto model = rtf::ExtendedUnified<double>::try_from_coefficients(p0, p1)) {
          check(*model, target, options);
        }
        break;
      case 2:
        if (const auto model = rtf::DoubleSphere<double>::try_from_coefficients(p0, p1)) {
          check(*model, target, options);
        }
        break;
      default:
        if (const auto model = rtf::FieldOfView<double>::try_from_coefficients(p0)) check(*model, target, options);
        break;
    }
  } else {
    const rtf::Fisheye<double> model{in.bounded(1), in.bounded(1), in.bounded(1), in.bounded(1)};
    check(model, target, options);
  }
  // A negative or NaN tolerance is refused, never reported as met.
  if (mode & 4) {
    options.tolerance = (mode & 8) ? -options.tolerance : std::nan("");
    bool refused = false;
    try {
      (void)rtf::Fisheye<double>{}.undistort(target, options);
    } catch (const rtf::InvalidArgument&) {
      refused = true;
    }
    rtf_fuzz::require(refused, "a meaningless tolerance is refused");
  }
  return 0;
}
