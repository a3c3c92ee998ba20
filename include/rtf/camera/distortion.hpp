// rtf/camera/distortion.hpp: lens distortion models of the normalized image plane (none,
// OpenCV's radial-tangential, its rational thin-prism extension, OpenCV's equidistant fisheye)
// and their iterative inverses.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

#include "rtf/camera/detail/lane.hpp"
#include "rtf/detail/attributes.hpp"
#include "rtf/detail/literal.hpp"
#include "rtf/error.hpp"

namespace rtf {

/// The result of undistorting one point: the normalized coordinates found, whether the
/// iteration met its tolerance, how many steps it took, and the remaining error
/// |distort(point) - input| (in normalized units). When it did not converge, `point` is
/// the best iterate (the one with the smallest residual), not NaN: callers decide.
/// A solution where the model has folded over does not count as converged: there its
/// Jacobian has a non-positive determinant or trace (a lens maps a neighbourhood of the
/// axis without turning it over; past the fold the map reverses or mirrors it).
template <class Scalar>
struct Undistorted {
  Eigen::Matrix<Scalar, 2, 1> point;
  bool converged;
  int iterations;
  Scalar residual;
};

/// Settings of the undistortion iteration: stop when the residual is below `tolerance`
/// (normalized image units; 1e-14 is about 1e-11 px at f = 1000 px), or after
/// `max_iterations` Newton steps. A tolerance that is negative, NaN or infinite, or a
/// negative count, is rejected by every undistort (rtf::InvalidArgument): no residual could
/// honestly be said to meet it.
template <class Scalar>
struct UndistortOptions {
  Scalar tolerance = detail::literal<Scalar>(1e-14L);
  int max_iterations = 20;
};

namespace detail {
/// rtf::InvalidArgument naming `function` and the option that no iteration can meet.
template <class Scalar>
[[noreturn]] RTF_COLD void fail_undistort_options(const UndistortOptions<Scalar>& options, const char* function) {
  std::ostringstream why;
  why << function << ": ";
  if (options.max_iterations < 0) {
    why << "max_iterations is " << options.max_iterations << "; it must be >= 0";
  } else {
    why << "tolerance is " << options.tolerance << "; it must be finite and >= 0";
  }
  fail(why.str());
}

/// Stops with fail_undistort_options unless the tolerance is finite and >= 0 and the
/// iteration count >= 0.
template <class Scalar>
void check_undistort_options(const UndistortOptions<Scalar>& options, const char* function) {
  using std::isfinite;
  if (!(isfinite(options.tolerance) && options.tolerance >= Scalar(0)) || options.max_iterations < 0) {
    fail_undistort_options(options, function);
  }
}

/// The answer for a target with a NaN or Inf coordinate: the target itself, not converged,
/// residual NaN (there is no point whose distortion it is).
template <class Scalar>
Undistorted<Scalar> undistort_non_finite(const Eigen::Matrix<Scalar, 2, 1>& target) {
  return {target, false, 0, std::numeric_limits<Scalar>::quiet_NaN()};
}

/// The name of the first coefficient that is NaN or Inf, or null if all are finite (a lens
/// model with one would give NaN pixels everywhere, silently).
template <class Scalar, std::size_t N>
const char* non_finite_coefficient(const char* const (&names)[N], const std::array<Scalar, N>& values) {
  using std::isfinite;
  for (std::size_t i = 0; i < N; ++i) {
    if (!isfinite(values[i])) return names[i];
  }
  return nullptr;
}

/// Stops with rtf::InvalidArgument naming `model` and its first coefficient that is not finite.
template <class Scalar, std::size_t N>
void check_coefficients(const char* model, const char* const (&names)[N], const std::array<Scalar, N>& values) {
  if (const char* name = non_finite_coefficient(names, values)) {
    fail(std::string(model) + ": " + name + " is NaN or Inf; every coefficient must be finite");
  }
}
}  // namespace detail

/// No distortion: the ideal pinhole.
template <class Scalar = double>
struct NoDistortion {
  using scalar_type = Scalar;
  template <class NewScalar>
  NoDistortion<NewScalar> cast() const {
    return {};
  }
  Eigen::Matrix<Scalar, 2, 1> distort(const Eigen::Matrix<Scalar, 2, 1>& x) const { return x; }
  /// d distort / d x: the identity.
  Eigen::Matrix<Scalar, 2, 2> jacobian(const Eigen::Matrix<Scalar, 2, 1>&) const {
    return Eigen::Matrix<Scalar, 2, 2>::Identity();
  }
  /// x itself, converged, unless x has a NaN or Inf coordinate (then not converged,
  /// residual NaN).
  Undistorted<Scalar> undistort(const Eigen::Matrix<Scalar, 2, 1>& x,
                                const UndistortOptions<Scalar>& options = {}) const {
    detail::check_undistort_options(options, "rtf::NoDistortion::undistort");
    if (!x.allFinite()) return detail::undistort_non_finite(x);
    return {x, true, 0, Scalar(0)};
  }
};

namespace detail {
/// Newton's method on model.distort(x) = target from x = target, with the model's
/// analytic Jacobian; keeps the iterate with the smallest residual.
template <class Model, class Scalar>
Undistorted<Scalar> newton_undistort(const Model& model, const Eigen::Matrix<Scalar, 2, 1>& target,
                                     const UndistortOptions<Scalar>& options, const char* function) {
  check_undistort_options(options, function);
  if (!target.allFinite()) return undistort_non_finite(target);
  Eigen::Matrix<Scalar, 2, 1> x = target;
  Eigen::Matrix<Scalar, 2, 1> best = x;
  Scalar best_residual = (model.distort(x) - target).norm();
  int step = 0;
  for (; step < options.max_iterations && !(best_residual <= options.tolerance); ++step) {
    const Eigen::Matrix<Scalar, 2, 1> error = model.distort(x) - target;
    const Eigen::Matrix<Scalar, 2, 2> j = model.jacobian(x);
    const Scalar det = j.determinant();
    if (!(det != Scalar(0)) || !error.allFinite()) break;
    x -= j.inverse() * error;
    const Scalar residual = (model.distort(x) - target).norm();
    if (residual < best_residual) {
      best_residual = residual;
      best = x;
    }
  }
  const Eigen::Matrix<Scalar, 2, 2> j_best = model.jacobian(best);
  const bool unfolded = j_best.determinant() > Scalar(0) && j_best.trace() > Scalar(0);
  const bool finite = best.allFinite() && j_best.allFinite();
  return {best, best_residual <= options.tolerance && unfolded && finite, step, best_residual};
}
}  // namespace detail

namespace detail {
/// The wide-angle models' formulas in lens_formulas.hpp, chosen by these tags
/// (rtf/camera/wide_angle.hpp).
struct unified_formula {};
struct extended_unified_formula {};
struct double_sphere_formula {};
struct field_of_view_formula {};

// The lens models' formulas and the projection's Jacobians, for one point (the kernel's tiles include them
// once per vector unit).
#define RTF_DETAIL_LENS_FORMULAS 1
#include "rtf/camera/detail/lens_formulas.hpp"
#undef RTF_DETAIL_LENS_FORMULAS
}  // namespace detail

/// OpenCV's radial-tangential (Brown-Conrady) model with coefficients (k1, k2, p1, p2, k3):
/// with r^2 = x^2 + y^2 and radial = 1 + k1 r^2 + k2 r^4 + k3 r^6,
///     x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2)
///     y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y
/// (cv::projectPoints with distCoeffs = (k1, k2, p1, p2, k3)).
template <class Scalar = double>
struct RadialTangential {
  using scalar_type = Scalar;
  Scalar k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  /// No distortion: every coefficient 0.
  RadialTangential() = default;
  /// The coefficients in OpenCV's distCoeffs order (k1, k2, p1, p2[, k3]); k3 = 0 gives OpenCV's
  /// four-coefficient model. Throws rtf::InvalidArgument naming a coefficient that is NaN or Inf.
  RadialTangential(Scalar k1_, Scalar k2_, Scalar p1_, Scalar p2_, Scalar k3_ = Scalar(0))
      : k1(k1_), k2(k2_), p1(p1_), p2(p2_), k3(k3_) {
    detail::check_coefficients<Scalar>("rtf::RadialTangential", names, {k1, k2, p1, p2, k3});
  }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<RadialTangential> try_from_coefficients(Scalar k1_, Scalar k2_, Scalar p1_, Scalar p2_,
                                                               Scalar k3_ = Scalar(0)) {
    if (detail::non_finite_coefficient<Scalar>(names, {k1_, k2_, p1_, p2_, k3_})) return std::nullopt;
    return RadialTangential(k1_, k2_, p1_, p2_, k3_);
  }

  /// The same coefficients in another scalar type.
  template <class NewScalar>
  RadialTangential<NewScalar> cast() const {
    return {NewScalar(k1), NewScalar(k2), NewScalar(p1), NewScalar(p2), NewScalar(k3)};
  }

  /// The distorted point, in the order of operations detail::radial_tangential_distort
  /// documents (the batched projection's).
  Eigen::Matrix<Scalar, 2, 1> distort(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    Eigen::Matrix<Scalar, 2, 1> out;
    detail::radial_tangential_distort<detail::ScalarLane<Scalar>>(k1, k2, p1, p2, k3, p.x(), p.y(), out.x(), out.y());
    return out;
  }
  /// d distort / d (x, y), by detail::radial_tangential_jacobian (the batched projection's).
  Eigen::Matrix<Scalar, 2, 2> jacobian(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    Eigen::Matrix<Scalar, 2, 2, Eigen::RowMajor> j;
    detail::radial_tangential_jacobian<detail::ScalarLane<Scalar>>(k1, k2, p1, p2, k3, p.x(), p.y(), j.data());
    return j;
  }
  /// The normalized point whose distortion is `target`: Newton's method on
  /// distort(x) - target = 0 from x = target, with the analytic Jacobian; see Undistorted.
  Undistorted<Scalar> undistort(const Eigen::Matrix<Scalar, 2, 1>& target,
                                const UndistortOptions<Scalar>& options = {}) const {
    return detail::newton_undistort(*this, target, options, "rtf::RadialTangential::undistort");
  }

 private:
  static constexpr const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
};

/// OpenCV's full radial-tangential model: the rational radial factor (k4, k5, k6 in its
/// denominator, CALIB_RATIONAL_MODEL) and the thin prism terms (s1..s4, CALIB_THIN_PRISM_MODEL),
/// cv::projectPoints with 8 or 12 distCoeffs (and 14 with zero tilt): with r^2 = x^2 + y^2,
///     radial = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6),
///     x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2) + s1 r^2 + s2 r^4,
///     y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y + s3 r^2 + s4 r^4.
/// COLMAP's FULL_OPENCV is this model with s1..s4 = 0. With k4..k6 and s1..s4 zero it is
/// RadialTangential, to the bit.
template <class Scalar = double>
struct RationalThinPrism {
  using scalar_type = Scalar;
  Scalar k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0, k4 = 0, k5 = 0, k6 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;

  /// No distortion: every coefficient 0.
  RationalThinPrism() = default;
  /// The coefficients in OpenCV's distCoeffs order (k1, k2, p1, p2, k3, k4, k5, k6[, s1, s2, s3,
  /// s4]). Throws rtf::InvalidArgument naming a coefficient that is NaN or Inf.
  RationalThinPrism(Scalar k1_, Scalar k2_, Scalar p1_, Scalar p2_, Scalar k3_, Scalar k4_, Scalar k5_, Scalar k6_,
                    Scalar s1_ = Scalar(0), Scalar s2_ = Scalar(0), Scalar s3_ = Scalar(0), Scalar s4_ = Scalar(0))
      : k1(k1_), k2(k2_), p1(p1_), p2(p2_), k3(k3_), k4(k4_), k5(k5_), k6(k6_), s1(s1_), s2(s2_), s3(s3_), s4(s4_) {
    detail::check_coefficients("rtf::RationalThinPrism", names, coefficients());
  }
  /// The radial-tangential model r as this one (k4..k6 and s1..s4 zero).
  explicit RationalThinPrism(const RadialTangential<Scalar>& r)
      : RationalThinPrism(r.k1, r.k2, r.p1, r.p2, r.k3, Scalar(0), Scalar(0), Scalar(0)) {}
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<RationalThinPrism> try_from_coefficients(Scalar k1_, Scalar k2_, Scalar p1_, Scalar p2_,
                                                                Scalar k3_, Scalar k4_, Scalar k5_, Scalar k6_,
                                                                Scalar s1_ = Scalar(0), Scalar s2_ = Scalar(0),
                                                                Scalar s3_ = Scalar(0), Scalar s4_ = Scalar(0)) {
    if (detail::non_finite_coefficient<Scalar>(names, {k1_, k2_, p1_, p2_, k3_, k4_, k5_, k6_, s1_, s2_, s3_, s4_})) {
      return std::nullopt;
    }
    return RationalThinPrism(k1_, k2_, p1_, p2_, k3_, k4_, k5_, k6_, s1_, s2_, s3_, s4_);
  }

  /// The twelve coefficients in OpenCV's order, what the formulas read.
  std::array<Scalar, 12> coefficients() const { return {k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4}; }

  /// The same coefficients in another scalar type.
  template <class NewScalar>
  RationalThinPrism<NewScalar> cast() const {
    return {NewScalar(k1), NewScalar(k2), NewScalar(p1), NewScalar(p2), NewScalar(k3), NewScalar(k4),
            NewScalar(k5), NewScalar(k6), NewScalar(s1), NewScalar(s2), NewScalar(s3), NewScalar(s4)};
  }

  /// The distorted point, by detail::rational_thin_prism_distort (the batched projection's).
  Eigen::Matrix<Scalar, 2, 1> distort(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    Eigen::Matrix<Scalar, 2, 1> out;
    detail::rational_thin_prism_distort<detail::ScalarLane<Scalar>>(coefficients().data(), p.x(), p.y(), out.x(),
                                                                    out.y());
    return out;
  }
  /// d distort / d (x, y), by detail::rational_thin_prism_jacobian (the batched projection's).
  Eigen::Matrix<Scalar, 2, 2> jacobian(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    Eigen::Matrix<Scalar, 2, 2, Eigen::RowMajor> j;
    detail::rational_thin_prism_jacobian<detail::ScalarLane<Scalar>>(coefficients().data(), p.x(), p.y(), j.data());
    return j;
  }
  /// The normalized point whose distortion is `target`: Newton's method on
  /// distort(x) - target = 0 from x = target, with the analytic Jacobian; see Undistorted.
  Undistorted<Scalar> undistort(const Eigen::Matrix<Scalar, 2, 1>& target,
                                const UndistortOptions<Scalar>& options = {}) const {
    return detail::newton_undistort(*this, target, options, "rtf::RationalThinPrism::undistort");
  }

 private:
  static constexpr const char* names[12] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6", "s1", "s2", "s3", "s4"};
};

/// OpenCV's equidistant fisheye model (cv::fisheye) with coefficients (k1, k2, k3, k4):
/// with r = |(x, y)|, theta = atan(r) and
/// theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
///     (x', y') = (theta_d / r) (x, y)       (and (x, y) itself at r = 0).
template <class Scalar = double>
struct Fisheye {
  using scalar_type = Scalar;
  Scalar k1 = 0, k2 = 0, k3 = 0, k4 = 0;

  /// No distortion beyond the equidistant projection: every coefficient 0.
  Fisheye() = default;
  /// The coefficients in cv::fisheye's D order (k1, k2, k3, k4). Throws rtf::InvalidArgument
  /// naming a coefficient that is NaN or Inf.
  Fisheye(Scalar k1_, Scalar k2_, Scalar k3_, Scalar k4_) : k1(k1_), k2(k2_), k3(k3_), k4(k4_) {
    detail::check_coefficients<Scalar>("rtf::Fisheye", names, {k1, k2, k3, k4});
  }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<Fisheye> try_from_coefficients(Scalar k1_, Scalar k2_, Scalar k3_, Scalar k4_) {
    if (detail::non_finite_coefficient<Scalar>(names, {k1_, k2_, k3_, k4_})) return std::nullopt;
    return Fisheye(k1_, k2_, k3_, k4_);
  }

  /// The same coefficients in another scalar type.
  template <class NewScalar>
  Fisheye<NewScalar> cast() const {
    return {NewScalar(k1), NewScalar(k2), NewScalar(k3), NewScalar(k4)};
  }

  /// theta_d(theta) and its derivative.
  Scalar theta_d(Scalar theta) const {
    const Scalar t2 = theta * theta;
    return theta * (Scalar(1) + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4))));
  }
  Scalar theta_d_derivative(Scalar theta) const {
    const Scalar t2 = theta * theta;
    return Scalar(1) + t2 * (Scalar(3) * k1 + t2 * (Scalar(5) * k2 + t2 * (Scalar(7) * k3 + t2 * Scalar(9) * k4)));
  }
  /// The factor theta_d / r, by its series 1 + (k1 - 1/3) r^2 + ... near r = 0.
  Scalar scale(Scalar r) const {
    using std::atan;
    if (r < detail::literal<Scalar>(1e-8L)) return Scalar(1) + (k1 - Scalar(1) / Scalar(3)) * r * r;
    return theta_d(atan(r)) / r;
  }

  /// The distorted point, in the order of operations detail::fisheye_distort documents (the
  /// batched projection's; its atan is detail::atan_of_nonnegative, within 1 ulp of the
  /// correctly rounded atan).
  Eigen::Matrix<Scalar, 2, 1> distort(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    Eigen::Matrix<Scalar, 2, 1> out;
    detail::fisheye_distort<detail::ScalarLane<Scalar>, Scalar>(k1, k2, k3, k4, p.x(), p.y(), out.x(), out.y());
    return out;
  }

  /// d distort / d (x, y) = s I + (ds/dr) p p^T / r, by detail::fisheye_jacobian (the batched
  /// projection's).
  Eigen::Matrix<Scalar, 2, 2> jacobian(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    Eigen::Matrix<Scalar, 2, 2, Eigen::RowMajor> j;
    using Lane = detail::ScalarLane<Scalar>;
    detail::fisheye_jacobian<Lane, Scalar>(k1, k2, k3, k4, p.x(), p.y(),
                                           detail::fisheye_steps<Lane, Scalar>(k1, k2, k3, k4, p.x(), p.y()), j.data());
    return j;
  }

  /// The normalized point whose distortion is `target`: Newton's method on the scalar
  /// theta_d(theta) = |target| from theta = |target|, then r = tan(theta); see Undistorted.
  /// Angles beyond pi/2 (behind the lens) are not representable: such input does not
  /// converge.
  Undistorted<Scalar> undistort(const Eigen::Matrix<Scalar, 2, 1>& target,
                                const UndistortOptions<Scalar>& options = {}) const {
    using std::abs;
    using std::tan;
    detail::check_undistort_options(options, "rtf::Fisheye::undistort");
    if (!target.allFinite()) return detail::undistort_non_finite(target);
    const Scalar rd = target.norm();
    if (!(rd > Scalar(0))) {
      // The centre maps to itself (when the coefficients are finite: check, not assume).
      const Scalar residual = (distort(target) - target).norm();
      return {target, residual <= options.tolerance, 0, residual};
    }
    Scalar theta = rd;
    int step = 0;
    for (; step < options.max_iterations; ++step) {
      const Scalar error = theta_d(theta) - rd;
      if (abs(error) <= options.tolerance * Scalar(0.25)) break;
      const Scalar derivative = theta_d_derivative(theta);
      if (!(derivative != Scalar(0))) break;
      theta -= error / derivative;
    }
    const Scalar pi_2 = Scalar(1.5707963267948966192313216916397514L);
    if (!(theta > Scalar(0) && theta < pi_2)) {
      return {target, false, step, std::numeric_limits<Scalar>::infinity()};
    }
    const Eigen::Matrix<Scalar, 2, 1> x = target * (tan(theta) / rd);
    const Scalar residual = (distort(x) - target).norm();
    // theta_d must still be increasing there, else the solution is past a fold.
    return {x, residual <= options.tolerance && theta_d_derivative(theta) > Scalar(0), step, residual};
  }

 private:
  static constexpr const char* names[4] = {"k1", "k2", "k3", "k4"};
};

/// Exact equality of the models' coefficients.
template <class S>
bool operator==(const NoDistortion<S>&, const NoDistortion<S>&) {
  return true;
}
template <class S>
bool operator==(const RadialTangential<S>& a, const RadialTangential<S>& b) {
  return a.k1 == b.k1 && a.k2 == b.k2 && a.p1 == b.p1 && a.p2 == b.p2 && a.k3 == b.k3;
}
template <class S>
bool operator==(const Fisheye<S>& a, const Fisheye<S>& b) {
  return a.k1 == b.k1 && a.k2 == b.k2 && a.k3 == b.k3 && a.k4 == b.k4;
}
template <class S>
bool operator==(const RationalThinPrism<S>& a, const RationalThinPrism<S>& b) {
  return a.coefficients() == b.coefficients();
}
template <class S>
bool operator!=(const NoDistortion<S>& a, const NoDistortion<S>& b) {
  return !(a == b);
}
template <class S>
bool operator!=(const RadialTangential<S>& a, const RadialTangential<S>& b) {
  return !(a == b);
}
template <class S>
bool operator!=(const Fisheye<S>& a, const Fisheye<S>& b) {
  return !(a == b);
}
template <class S>
bool operator!=(const RationalThinPrism<S>& a, const RationalThinPrism<S>& b) {
  return !(a == b);
}

/// Prints the model and its coefficients, e.g. "RadialTangential(k1 -0.28, k2 0.07, ...)".
template <class S>
std::ostream& operator<<(std::ostream& os, const NoDistortion<S>&) {
  return os << "NoDistortion";
}
template <class S>
std::ostream& operator<<(std::ostream& os, const RadialTangential<S>& d) {
  return os << "RadialTangential(k1 " << d.k1 << ", k2 " << d.k2 << ", p1 " << d.p1 << ", p2 " << d.p2 << ", k3 "
            << d.k3 << ")";
}
template <class S>
std::ostream& operator<<(std::ostream& os, const RationalThinPrism<S>& d) {
  return os << "RationalThinPrism(k1 " << d.k1 << ", k2 " << d.k2 << ", p1 " << d.p1 << ", p2 " << d.p2 << ", k3 "
            << d.k3 << ", k4 " << d.k4 << ", k5 " << d.k5 << ", k6 " << d.k6 << ", s1 " << d.s1 << ", s2 " << d.s2
            << ", s3 " << d.s3 << ", s4 " << d.s4 << ")";
}
template <class S>
std::ostream& operator<<(std::ostream& os, const Fisheye<S>& d) {
  return os << "Fisheye(k1 " << d.k1 << ", k2 " << d.k2 << ", k3 " << d.k3 << ", k4 " << d.k4 << ")";
}

}  // namespace rtf
