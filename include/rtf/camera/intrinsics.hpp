// rtf/camera/intrinsics.hpp: Intrinsics, the pinhole calibration K (fx, fy, cx, cy, skew).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "rtf/camera/detail/project_point.hpp"
#include "rtf/camera/pixel.hpp"
#include "rtf/error.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// The intrinsic (internal) parameters of a pinhole camera, the calibration matrix
///     K = [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]
/// mapping normalized image coordinates (x, y) = (X/Z, Y/Z) to pixels:
/// u = fx x + skew y + cx, v = fy y + cy (Hartley & Zisserman, Multiple View Geometry, 6.1, with
/// fx = fy = f k for square pixels). Invariant: fx, fy > 0, all finite.
template <class Scalar = double>
class Intrinsics {
 public:
  using scalar_type = Scalar;
  using matrix_type = Eigen::Matrix<Scalar, 3, 3>;

  /// Throws rtf::InvalidArgument unless fx, fy > 0 and all five are finite.
  Intrinsics(Scalar fx, Scalar fy, Scalar cx, Scalar cy, Scalar skew = Scalar(0))
      : fx_(fx), fy_(fy), cx_(cx), cy_(cy), skew_(skew) {
    const std::string defect = parameters_defect(fx, fy, cx, cy, skew);
    if (!defect.empty()) detail::fail("rtf::Intrinsics: " + defect);
  }
  /// As the constructor, but std::nullopt where it throws.
  static std::optional<Intrinsics> try_from_parameters(Scalar fx, Scalar fy, Scalar cx, Scalar cy,
                                                       Scalar skew = Scalar(0)) {
    if (!parameters_defect(fx, fy, cx, cy, skew).empty()) return std::nullopt;
    return Intrinsics(fx, fy, cx, cy, skew);
  }

  /// Square pixels from the physical camera: focal length f (e.g. mm), pixel density
  /// k (pixels per mm) and principal point (x0, y0): K = [[f k, 0, x0], [0, f k, y0], [0, 0, 1]].
  static Intrinsics from_focal(Scalar f, Scalar k, Scalar x0, Scalar y0) { return Intrinsics(f * k, f * k, x0, y0); }
  /// As from_focal, but std::nullopt where it throws.
  static std::optional<Intrinsics> try_from_focal(Scalar f, Scalar k, Scalar x0, Scalar y0) {
    return try_from_parameters(f * k, f * k, x0, y0);
  }

  /// From a calibration matrix: upper triangular with K(2, 2) = 1 (within `tolerance`,
  /// relative to the focal lengths) and positive fx, fy. Throws rtf::InvalidArgument.
  template <class Derived>
  static Intrinsics from_matrix(const Eigen::MatrixBase<Derived>& k, Scalar tolerance = default_tolerance<Scalar>()) {
    const std::string defect = matrix_defect(matrix_type(k), tolerance);
    if (!defect.empty()) detail::fail("rtf::Intrinsics::from_matrix: " + defect);
    return Intrinsics(k(0, 0), k(1, 1), k(0, 2), k(1, 2), k(0, 1));
  }
  /// As from_matrix, but std::nullopt where it throws.
  template <class Derived>
  static std::optional<Intrinsics> try_from_matrix(const Eigen::MatrixBase<Derived>& k,
                                                   Scalar tolerance = default_tolerance<Scalar>()) {
    if (!matrix_defect(matrix_type(k), tolerance).empty()) return std::nullopt;
    return Intrinsics(k(0, 0), k(1, 1), k(0, 2), k(1, 2), k(0, 1));
  }

  Scalar fx() const { return fx_; }
  Scalar fy() const { return fy_; }
  Scalar cx() const { return cx_; }
  Scalar cy() const { return cy_; }
  Scalar skew() const { return skew_; }

  /// K.
  matrix_type matrix() const {
    matrix_type k;
    // clang-format off: one matrix row per line
    k << fx_, skew_, cx_, Scalar(0), fy_, cy_, Scalar(0), Scalar(0), Scalar(1);
    // clang-format on
    return k;
  }
  /// K^-1 in closed form: [[1/fx, -s/(fx fy), (s cy - cx fy)/(fx fy)], [0, 1/fy, -cy/fy], [0, 0, 1]].
  matrix_type inverse_matrix() const {
    matrix_type k;
    inverse_entries(fx_, fy_, cx_, cy_, skew_, k);
    return k;
  }

  /// Normalized image coordinates (x, y) to the pixel K (x, y, 1), by Camera::project's
  /// operations: u = fx x + (skew y + cx), v = fy y + cy.
  Pixel<Scalar> to_pixel(Scalar x, Scalar y) const {
    Scalar u, v;
    detail::normalized_to_pixel(fx_, fy_, cx_, cy_, skew_, x, y, u, v);
    return Pixel<Scalar>(u, v);
  }
  /// The pixel back to normalized image coordinates: K^-1 (u, v, 1).
  Eigen::Matrix<Scalar, 2, 1> to_normalized(const Pixel<Scalar>& p) const {
    const Scalar y = (p.v() - cy_) / fy_;
    return {(p.u() - cx_ - skew_ * y) / fx_, y};
  }

  /// The same parameters in another scalar type (e.g. an autodiff type such as ceres::Jet).
  template <class NewScalar>
  Intrinsics<NewScalar> cast() const {
    return Intrinsics<NewScalar>(NewScalar(fx_), NewScalar(fy_), NewScalar(cx_), NewScalar(cy_), NewScalar(skew_));
  }

  bool is_approx(const Intrinsics& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return (matrix() - other.matrix()).cwiseAbs().maxCoeff() <= tolerance * matrix().cwiseAbs().maxCoeff();
  }

 private:
  static std::string parameters_defect(Scalar fx, Scalar fy, Scalar cx, Scalar cy, Scalar skew) {
    using std::isfinite;
    if (!(isfinite(fx) && isfinite(fy) && isfinite(cx) && isfinite(cy) && isfinite(skew))) {
      return "a parameter is NaN or Inf";
    }
    if (!(fx > Scalar(0)) || !(fy > Scalar(0))) {
      std::ostringstream why;
      why << "focal lengths must be positive, got fx = " << fx << ", fy = " << fy;
      return why.str();
    }
    matrix_type inverse;
    inverse_entries(fx, fy, cx, cy, skew, inverse);
    if (!inverse.allFinite()) {
      std::ostringstream why;
      why << "K^-1 is not representable: the focal lengths fx = " << fx << ", fy = " << fy
          << " are too small for the principal point (" << cx << ", " << cy << ") and skew " << skew;
      return why.str();
    }
    return {};
  }
  /// K^-1 = [[1/fx, -s/(fx fy), (s cy - cx fy)/(fx fy)], [0, 1/fy, -cy/fy], [0, 0, 1]], each
  /// entry divided in an order whose intermediates stay within range when the entry does
  /// (fx fy itself underflows for focal lengths of 1e-160).
  static void inverse_entries(Scalar fx, Scalar fy, Scalar cx, Scalar cy, Scalar skew, matrix_type& k) {
    // clang-format off: one matrix row per line
    k << Scalar(1) / fx, -(skew / fy) / fx, ((skew / fy) * cy - cx) / fx, Scalar(0), Scalar(1) / fy, -cy / fy,
        Scalar(0), Scalar(0), Scalar(1);
    // clang-format on
  }
  static std::string matrix_defect(const matrix_type& k, Scalar tolerance) {
    using std::abs;
    if (!k.allFinite()) return "the matrix has a NaN or Inf entry";
    const Scalar scale = k.cwiseAbs().maxCoeff();
    if (!(abs(k(1, 0)) <= tolerance * scale && abs(k(2, 0)) <= tolerance * scale && abs(k(2, 1)) <= tolerance * scale &&
          abs(k(2, 2) - Scalar(1)) <= tolerance)) {
      return "K must be upper triangular with K(2, 2) = 1";
    }
    return parameters_defect(k(0, 0), k(1, 1), k(0, 2), k(1, 2), k(0, 1));
  }

  Scalar fx_, fy_, cx_, cy_, skew_;
};

/// Exact equality of the five parameters.
template <class S>
bool operator==(const Intrinsics<S>& a, const Intrinsics<S>& b) {
  return a.fx() == b.fx() && a.fy() == b.fy() && a.cx() == b.cx() && a.cy() == b.cy() && a.skew() == b.skew();
}
template <class S>
bool operator!=(const Intrinsics<S>& a, const Intrinsics<S>& b) {
  return !(a == b);
}

template <class S>
std::ostream& operator<<(std::ostream& os, const Intrinsics<S>& k) {
  return os << "Intrinsics(fx " << k.fx() << ", fy " << k.fy() << ", cx " << k.cx() << ", cy " << k.cy() << ", skew "
            << k.skew() << ")";
}

}  // namespace rtf
