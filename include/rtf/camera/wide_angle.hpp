// rtf/camera/wide_angle.hpp: the wide-angle lens models that scale the normalized point by a
// factor of its distance from the axis: those of a projection through the unit sphere, as Kalibr
// and Basalt calibrate them (Mei's unified model, the enhanced unified model EUCM, the double
// sphere), and Devernay and Faugeras' field-of-view model (COLMAP's FOV), with their
// closed-form unprojections.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <ostream>
#include <string>

#include "rtf/camera/detail/lane.hpp"
#include "rtf/camera/distortion.hpp"
#include "rtf/detail/literal.hpp"
#include "rtf/error.hpp"

namespace rtf {

namespace detail {
/// What the wide-angle models share: each scales the normalized point n = (x/z, y/z) by a factor
/// of |n|^2 alone (detail::scaled_lens_factor, the batched projection's formula), and inverts it
/// in closed form through `Model::unproject`, the ray of a distorted point.
///
/// These models image points behind the camera plane too (fields of view past 180 degrees);
/// a Camera images only points in front of it (z > 0), as for every lens.
template <class Model, class Scalar>
struct ScaledLens {
  /// The distorted point s(|p|^2) p.
  Eigen::Matrix<Scalar, 2, 1> distort(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    using Lane = ScalarLane<Scalar>;
    const auto c = model().formula_coefficients();
    const Scalar s = scaled_lens_factor<typename Model::formula, Lane, Scalar>(
        c.data(), Lane::madd(p.y(), p.y(), Lane::mul(p.x(), p.x())));
    return {Lane::mul(s, p.x()), Lane::mul(s, p.y())};
  }
  /// d distort / d p = s I + 2 (ds / dr^2) p p^T, by detail::scaled_lens_jacobian.
  Eigen::Matrix<Scalar, 2, 2> jacobian(const Eigen::Matrix<Scalar, 2, 1>& p) const {
    using Lane = ScalarLane<Scalar>;
    const auto c = model().formula_coefficients();
    using Formula = typename Model::formula;
    const Scalar r2 = Lane::madd(p.y(), p.y(), Lane::mul(p.x(), p.x()));
    const Scalar s = scaled_lens_factor<Formula, Lane, Scalar>(c.data(), r2);
    Eigen::Matrix<Scalar, 2, 2, Eigen::RowMajor> j;
    scaled_lens_jacobian<Lane>(s, scaled_lens_factor_derivative<Formula, Lane, Scalar>(c.data(), r2, s), p.x(), p.y(),
                               j.data());
    return j;
  }
  /// The numbers detail::scaled_lens_factor reads (the single point and the batched tiles):
  /// the model's coefficients, unless the model names others (FieldOfView).
  auto formula_coefficients() const { return model().coefficients(); }
  /// The normalized point whose distortion is `target`, from the closed-form ray (no iteration):
  /// not converged where the target has no ray (outside the model's image), where the ray
  /// points behind the camera plane (z <= 0: no normalized point), or where the residual
  /// |distort(point) - target| exceeds the tolerance; see Undistorted.
  Undistorted<Scalar> undistort(const Eigen::Matrix<Scalar, 2, 1>& target,
                                const UndistortOptions<Scalar>& options = {}) const {
    check_undistort_options(options, Model::undistort_name);
    if (!target.allFinite()) return undistort_non_finite(target);
    const std::optional<Eigen::Matrix<Scalar, 3, 1>> ray = model().unproject(target);
    if (!ray || !(ray->z() > Scalar(0))) return {target, false, 0, std::numeric_limits<Scalar>::infinity()};
    const Eigen::Matrix<Scalar, 2, 1> n = ray->template head<2>() / ray->z();
    const Scalar residual = (distort(n) - target).norm();
    const Eigen::Matrix<Scalar, 2, 2> j = jacobian(n);
    const bool unfolded = j.determinant() > Scalar(0) && j.trace() > Scalar(0);
    return {n, residual <= options.tolerance && unfolded && n.allFinite(), 0, residual};
  }

 private:
  const Model& model() const noexcept { return static_cast<const Model&>(*this); }
};

/// rtf::InvalidArgument naming `model` and what its parameters break, unless `defect` is empty.
inline void check_lens_parameters(const char* model, const std::string& defect) {
  if (!defect.empty()) fail(std::string(model) + ": " + defect);
}
}  // namespace detail

/// Mei and Rives' unified camera model (Single View Point Omnidirectional Camera Calibration
/// from Planar Grids, ICRA 2007; Kalibr's "omni" without its distortion): a point X is projected
/// onto the unit sphere, then from (0, 0, -xi) onto the image plane,
///     m = (x, y) / (z + xi |X|),   pixel = K m;
/// xi = 0 is the pinhole, xi = 1 the parabolic mirror. Invariant: xi finite and >= 0.
template <class Scalar = double>
struct Unified : detail::ScaledLens<Unified<Scalar>, Scalar> {
  using scalar_type = Scalar;
  using formula = detail::unified_formula;
  static constexpr std::size_t parameter_count = 1;
  static constexpr const char* undistort_name = "rtf::Unified::undistort";
  Scalar xi = 0;

  /// xi = 0: the pinhole.
  Unified() = default;
  /// Throws rtf::InvalidArgument unless xi is finite and >= 0.
  explicit Unified(Scalar xi_) : xi(xi_) { detail::check_lens_parameters("rtf::Unified", defect(xi_)); }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<Unified> try_from_coefficients(Scalar xi_) {
    if (!defect(xi_).empty()) return std::nullopt;
    return Unified(xi_);
  }

  std::array<Scalar, 1> coefficients() const { return {xi}; }
  template <class NewScalar>
  Unified<NewScalar> cast() const {
    return Unified<NewScalar>(NewScalar(xi));
  }

  /// The ray (in the camera frame, not of unit length) of the points whose distorted normalized
  /// point is m, by Mei's closed form: with r^2 = |m|^2, f = (xi + sqrt(1 + (1 - xi^2) r^2)) /
  /// (1 + r^2), the point on the unit sphere (f m, f - xi); nullopt where 1 + (1 - xi^2) r^2 < 0
  /// (m outside the image of the sphere, for xi > 1).
  std::optional<Eigen::Matrix<Scalar, 3, 1>> unproject(const Eigen::Matrix<Scalar, 2, 1>& m) const {
    using std::sqrt;
    const Scalar r2 = m.squaredNorm();
    const Scalar discriminant = Scalar(1) + (Scalar(1) - xi * xi) * r2;
    if (!(discriminant >= Scalar(0))) return std::nullopt;
    const Scalar f = (xi + sqrt(discriminant)) / (Scalar(1) + r2);
    return Eigen::Matrix<Scalar, 3, 1>(f * m.x(), f * m.y(), f - xi);
  }

 private:
  static std::string defect(Scalar xi_) {
    using std::isfinite;
    if (!isfinite(xi_) || !(xi_ >= Scalar(0))) return "xi must be finite and >= 0";
    return {};
  }
};

/// Khomutenko, Garcia and Martinet's enhanced unified camera model (An Enhanced Unified Camera
/// Model, IEEE RA-L 2016; Basalt's "eucm"):
///     m = (x, y) / (alpha d + (1 - alpha) z),   d = sqrt(beta (x^2 + y^2) + z^2),   pixel = K m;
/// alpha = 0 is the pinhole. Invariant: alpha in [0, 1], beta > 0, both finite.
template <class Scalar = double>
struct ExtendedUnified : detail::ScaledLens<ExtendedUnified<Scalar>, Scalar> {
  using scalar_type = Scalar;
  using formula = detail::extended_unified_formula;
  static constexpr std::size_t parameter_count = 2;
  static constexpr const char* undistort_name = "rtf::ExtendedUnified::undistort";
  Scalar alpha = 0, beta = 1;

  /// alpha = 0, beta = 1: the pinhole.
  ExtendedUnified() = default;
  /// Throws rtf::InvalidArgument unless alpha is in [0, 1] and beta > 0, both finite.
  ExtendedUnified(Scalar alpha_, Scalar beta_) : alpha(alpha_), beta(beta_) {
    detail::check_lens_parameters("rtf::ExtendedUnified", defect(alpha_, beta_));
  }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<ExtendedUnified> try_from_coefficients(Scalar alpha_, Scalar beta_) {
    if (!defect(alpha_, beta_).empty()) return std::nullopt;
    return ExtendedUnified(alpha_, beta_);
  }

  std::array<Scalar, 2> coefficients() const { return {alpha, beta}; }
  template <class NewScalar>
  ExtendedUnified<NewScalar> cast() const {
    return ExtendedUnified<NewScalar>(NewScalar(alpha), NewScalar(beta));
  }

  /// The ray of the points whose distorted normalized point is m, by the closed form of
  /// Khomutenko et al. (eq. 15): with r^2 = |m|^2, (m, (1 - beta alpha^2 r^2) / (alpha sqrt(1 -
  /// (2 alpha - 1) beta r^2) + 1 - alpha)); nullopt where the root's argument is negative.
  std::optional<Eigen::Matrix<Scalar, 3, 1>> unproject(const Eigen::Matrix<Scalar, 2, 1>& m) const {
    using std::sqrt;
    const Scalar r2 = m.squaredNorm();
    const Scalar discriminant = Scalar(1) - (Scalar(2) * alpha - Scalar(1)) * beta * r2;
    if (!(discriminant >= Scalar(0))) return std::nullopt;
    const Scalar mz = (Scalar(1) - beta * alpha * alpha * r2) / (alpha * sqrt(discriminant) + (Scalar(1) - alpha));
    return Eigen::Matrix<Scalar, 3, 1>(m.x(), m.y(), mz);
  }

 private:
  static std::string defect(Scalar alpha_, Scalar beta_) {
    using std::isfinite;
    if (!isfinite(alpha_) || !(alpha_ >= Scalar(0) && alpha_ <= Scalar(1))) return "alpha must be in [0, 1]";
    if (!isfinite(beta_) || !(beta_ > Scalar(0))) return "beta must be finite and > 0";
    return {};
  }
};

/// Usenko, Demmel and Cremers' double sphere camera model (3DV 2018; Basalt's "ds"): the point is
/// projected onto two unit spheres xi apart, then with the extended unified projection,
///     m = (x, y) / (alpha d2 + (1 - alpha) (xi d1 + z)),
///     d1 = |X|, d2 = |(x, y, xi d1 + z)|,   pixel = K m;
/// xi = alpha = 0 is the pinhole. Invariant: xi in (-1, 1), alpha in [0, 1], both finite.
template <class Scalar = double>
struct DoubleSphere : detail::ScaledLens<DoubleSphere<Scalar>, Scalar> {
  using scalar_type = Scalar;
  using formula = detail::double_sphere_formula;
  static constexpr std::size_t parameter_count = 2;
  static constexpr const char* undistort_name = "rtf::DoubleSphere::undistort";
  Scalar xi = 0, alpha = 0;

  /// xi = alpha = 0: the pinhole.
  DoubleSphere() = default;
  /// Throws rtf::InvalidArgument unless xi is in (-1, 1) and alpha in [0, 1].
  DoubleSphere(Scalar xi_, Scalar alpha_) : xi(xi_), alpha(alpha_) {
    detail::check_lens_parameters("rtf::DoubleSphere", defect(xi_, alpha_));
  }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<DoubleSphere> try_from_coefficients(Scalar xi_, Scalar alpha_) {
    if (!defect(xi_, alpha_).empty()) return std::nullopt;
    return DoubleSphere(xi_, alpha_);
  }

  std::array<Scalar, 2> coefficients() const { return {xi, alpha}; }
  template <class NewScalar>
  DoubleSphere<NewScalar> cast() const {
    return DoubleSphere<NewScalar>(NewScalar(xi), NewScalar(alpha));
  }

  /// The ray of the points whose distorted normalized point is m, by the closed form of Usenko
  /// et al. (eqs. 47-49): with r^2 = |m|^2, mz = (1 - alpha^2 r^2) / (alpha sqrt(1 - (2 alpha -
  /// 1) r^2) + 1 - alpha) and f = (mz xi + sqrt(mz^2 + (1 - xi^2) r^2)) / (mz^2 + r^2), the ray
  /// f (m, mz) - (0, 0, xi); nullopt where a root's argument is negative.
  std::optional<Eigen::Matrix<Scalar, 3, 1>> unproject(const Eigen::Matrix<Scalar, 2, 1>& m) const {
    using std::sqrt;
    const Scalar r2 = m.squaredNorm();
    const Scalar discriminant = Scalar(1) - (Scalar(2) * alpha - Scalar(1)) * r2;
    if (!(discriminant >= Scalar(0))) return std::nullopt;
    const Scalar mz = (Scalar(1) - alpha * alpha * r2) / (alpha * sqrt(discriminant) + Scalar(1) - alpha);
    const Scalar second = mz * mz + (Scalar(1) - xi * xi) * r2;
    if (!(second >= Scalar(0))) return std::nullopt;
    const Scalar f = (mz * xi + sqrt(second)) / (mz * mz + r2);
    return Eigen::Matrix<Scalar, 3, 1>(f * m.x(), f * m.y(), f * mz - xi);
  }

 private:
  static std::string defect(Scalar xi_, Scalar alpha_) {
    using std::isfinite;
    if (!isfinite(xi_) || !(xi_ > Scalar(-1) && xi_ < Scalar(1))) return "xi must be in (-1, 1)";
    if (!isfinite(alpha_) || !(alpha_ >= Scalar(0) && alpha_ <= Scalar(1))) return "alpha must be in [0, 1]";
    return {};
  }
};

/// Devernay and Faugeras' field-of-view model (Straight lines have to be straight, Machine
/// Vision and Applications 2001, eqs. 13-14; COLMAP's FOV, Tango's and Project Tango's lenses):
/// the distance r_u = |n| of the normalized point from the axis becomes
///     r_d = atan(2 r_u tan(omega / 2)) / omega,   m = (r_d / r_u) n,   pixel = K m,
/// the ideal fisheye of field of view omega; omega = 0 is the pinhole (the limit omega -> 0).
/// Invariant: omega finite, in [0, pi). The model keeps 2 tan(omega / 2) and its ratio to omega
/// beside omega, computed once, so omega is read through omega() and set by constructing.
template <class Scalar = double>
class FieldOfView : public detail::ScaledLens<FieldOfView<Scalar>, Scalar> {
 public:
  using scalar_type = Scalar;
  using formula = detail::field_of_view_formula;
  static constexpr std::size_t parameter_count = 1;
  static constexpr const char* undistort_name = "rtf::FieldOfView::undistort";

  /// omega = 0: the pinhole.
  FieldOfView() = default;
  /// Throws rtf::InvalidArgument unless omega is finite and in [0, pi).
  explicit FieldOfView(Scalar omega_) : omega_value(omega_) {
    using std::tan;
    detail::check_lens_parameters("rtf::FieldOfView", defect(omega_));
    if (omega_ > Scalar(0)) {
      two_tan_half_omega = Scalar(2) * tan(omega_ / Scalar(2));
      tan_ratio = two_tan_half_omega / omega_;
    }
  }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<FieldOfView> try_from_coefficients(Scalar omega_) {
    if (!defect(omega_).empty()) return std::nullopt;
    return FieldOfView(omega_);
  }

  /// The field of view omega, in radians.
  Scalar omega() const noexcept { return omega_value; }
  std::array<Scalar, 1> coefficients() const { return {omega_value}; }
  /// The numbers detail::scaled_lens_factor reads: a = 2 tan(omega / 2) and g = a / omega (1 at
  /// omega = 0), so that m = g (atan(a r_u) / (a r_u)) n.
  std::array<Scalar, 2> formula_coefficients() const { return {two_tan_half_omega, tan_ratio}; }
  template <class NewScalar>
  FieldOfView<NewScalar> cast() const {
    return FieldOfView<NewScalar>(NewScalar(omega_value));
  }

  /// The ray of the points whose distorted normalized point is m, by eq. 14 of Devernay and
  /// Faugeras: with r_d = |m| and theta = omega r_d, r_u = tan(theta) / (2 tan(omega / 2)), the
  /// ray (m r_u / r_d, 1) = (m (tan(theta) / theta) / g, 1); nullopt where theta >= pi / 2 (m
  /// outside the image of the half space z > 0).
  std::optional<Eigen::Matrix<Scalar, 3, 1>> unproject(const Eigen::Matrix<Scalar, 2, 1>& m) const {
    using std::sqrt;
    using std::tan;
    const Scalar theta = omega_value * sqrt(m.squaredNorm());
    if (!(theta < detail::literal<Scalar>(1.57079632679489661923132169163975144L))) return std::nullopt;
    // tan(theta) / theta is 1 to the last bit below 1e-8.
    const Scalar stretch = theta < detail::literal<Scalar>(1e-8L) ? Scalar(1) : tan(theta) / theta;
    const Scalar f = stretch / tan_ratio;
    return Eigen::Matrix<Scalar, 3, 1>(f * m.x(), f * m.y(), Scalar(1));
  }

 private:
  static std::string defect(Scalar omega_) {
    using std::isfinite;
    if (!isfinite(omega_) ||
        !(omega_ >= Scalar(0) && omega_ < detail::literal<Scalar>(3.14159265358979323846264338327950288L)))
      return "omega must be finite and in [0, pi)";
    return {};
  }
  Scalar omega_value = 0;
  Scalar two_tan_half_omega = 0;  // a = 2 tan(omega / 2)
  Scalar tan_ratio = 1;           // g = a / omega, 1 at omega = 0
};

/// Exact equality of the models' parameters.
template <class S>
bool operator==(const Unified<S>& a, const Unified<S>& b) {
  return a.xi == b.xi;
}
template <class S>
bool operator==(const ExtendedUnified<S>& a, const ExtendedUnified<S>& b) {
  return a.alpha == b.alpha && a.beta == b.beta;
}
template <class S>
bool operator==(const DoubleSphere<S>& a, const DoubleSphere<S>& b) {
  return a.xi == b.xi && a.alpha == b.alpha;
}
template <class S>
bool operator==(const FieldOfView<S>& a, const FieldOfView<S>& b) {
  return a.omega() == b.omega();
}
template <class S>
bool operator!=(const Unified<S>& a, const Unified<S>& b) {
  return !(a == b);
}
template <class S>
bool operator!=(const ExtendedUnified<S>& a, const ExtendedUnified<S>& b) {
  return !(a == b);
}
template <class S>
bool operator!=(const DoubleSphere<S>& a, const DoubleSphere<S>& b) {
  return !(a == b);
}
template <class S>
bool operator!=(const FieldOfView<S>& a, const FieldOfView<S>& b) {
  return !(a == b);
}

/// Prints the model and its parameters, e.g. "DoubleSphere(xi -0.2, alpha 0.6)".
template <class S>
std::ostream& operator<<(std::ostream& os, const Unified<S>& d) {
  return os << "Unified(xi " << d.xi << ")";
}
template <class S>
std::ostream& operator<<(std::ostream& os, const ExtendedUnified<S>& d) {
  return os << "ExtendedUnified(alpha " << d.alpha << ", beta " << d.beta << ")";
}
template <class S>
std::ostream& operator<<(std::ostream& os, const DoubleSphere<S>& d) {
  return os << "DoubleSphere(xi " << d.xi << ", alpha " << d.alpha << ")";
}
template <class S>
std::ostream& operator<<(std::ostream& os, const FieldOfView<S>& d) {
  return os << "FieldOfView(omega " << d.omega() << ")";
}

}  // namespace rtf
