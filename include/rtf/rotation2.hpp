// rtf/rotation2.hpp: Rotation2<To, From>, an element of SO(2) mapping From coordinates in the
// plane to To coordinates; the plane's counterpart of Rotation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <optional>
#include <ostream>
#include <string_view>

#include "rtf/detail/rotation_base.hpp"
#include "rtf/detail/scale.hpp"
#include "rtf/detail/so2.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/tangent2.hpp"

namespace rtf {

/// A rotation of the plane, element of SO(2): p_To = R p_From with
/// R = [[cos a, -sin a], [sin a, cos a]] for the counter-clockwise angle a (Spong,
/// Hutchinson & Vidyasagar, Robot Modeling and Control, 2.2.1). Invariant: matrix() is
/// orthonormal with det +1. Composition follows the frames, as for Rotation; angles add.
template <class To, class From, class Scalar>
class Rotation2 : public detail::RotationBase<To, From, Scalar, 2> {
  using Base = detail::RotationBase<To, From, Scalar, 2>;

 public:
  using typename Base::matrix_type;
  static constexpr std::string_view kind_name = "Rotation2";
  /// The tangent of frame F of this group (a rotation angle of F): for X<To, From>,
  /// tangent_type<From> perturbs it on the right, tangent_type<To> on the left.
  template <class F>
  using tangent_type = RotationAngle<F, Scalar>;

  /// The identity.
  Rotation2() = default;
  /// From a 2x2 matrix, checked like from_matrix (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Rotation2(const Eigen::MatrixBase<Derived>& m) : Rotation2(Base::from_matrix(m)) {}
  /// From Eigen's Rotation2D (its angle; checked like from_angle).
  explicit Rotation2(const Eigen::Rotation2D<Scalar>& r) : Rotation2(from_angle(r.angle())) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  Rotation2(detail::trusted_t, const matrix_type& m) noexcept : Base(detail::trusted, m) {}
  RTF_ALWAYS_INLINE Rotation2(detail::trusted_t, const detail::RotationFactors<Scalar, 2>& f) noexcept
      : Base(detail::trusted, f) {}
  /// Rotations of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Rotation2(const Rotation2<OtherTo, OtherFrom, OtherScalar>& other) : Base(other) {}

  /// The rotation by `angle` (radians, counter-clockwise). Throws rtf::InvalidArgument
  /// for a NaN or Inf angle.
  static Rotation2 from_angle(Scalar angle) {
    return Rotation2(detail::trusted, detail::value_or_fail(angle_matrix(angle)));
  }
  /// As from_angle, but std::nullopt for a NaN or Inf angle.
  static std::optional<Rotation2> try_from_angle(Scalar angle) { return Base::try_from_verdict(angle_matrix(angle)); }
  /// exp of so(2): the rotation by `angle`, unchecked (NaN propagates), for optimizers.
  static Rotation2 exp(Scalar angle) { return Rotation2(detail::trusted, detail::so2_exp(angle)); }
  /// exp of so(2) for a motion of frame F (Rotation2<F, F>): the rotation by a's angle,
  /// unchecked. Rotation2<A, B>::exp with A != B, or of an angle of another frame, does not
  /// compile. Same as rtf::exp(a).
  template <class F>
  static Rotation2 exp(const RotationAngle<F, Scalar>& a) {
    if constexpr (detail::exp_must_give_motion_of_its_frame<To, From, F>::value) {
      return exp(a.angle());
    } else {
      return Rotation2();
    }
  }
  /// log of SO(2) for a motion Rotation2<F, F>: its angle in (-pi, pi] as a RotationAngle<F>.
  /// Same as rtf::log(R). For a rotation between two frames, angle() gives the scalar.
  // (A template, so that an explicit instantiation of a pose's class leaves it out.)
  template <int Deferred = 0>
  RotationAngle<To, Scalar> log() const {
    if constexpr (detail::log_needs_a_motion<To, From>::value) {
      return RotationAngle<To, Scalar>(angle());
    } else {
      return {};
    }
  }
  /// The adjoint matrix of SO(2), the 1x1 identity: R exp(a) R^-1 = exp(a), rotations of the
  /// plane commute (what R * RotationAngle<From> computes: the same angle, of To).
  static Eigen::Matrix<Scalar, 1, 1> adjoint() noexcept { return Eigen::Matrix<Scalar, 1, 1>::Identity(); }

  /// The angle in (-pi, pi]: atan2(R10 - R01, R00 + R11), exact for every matrix in SO(2).
  /// It is also the log of SO(2).
  Scalar angle() const { return detail::so2_log(this->r_); }

  /// The rotation nearest to M in the Frobenius norm: the angle atan2(M10 - M01, M00 + M11)
  /// (the polar factor in closed form). Throws rtf::InvalidArgument if M is not finite
  /// or its rotation part vanishes (M00 + M11 = M10 - M01 = 0), where it is not unique.
  template <class Derived>
  static Rotation2 nearest(const Eigen::MatrixBase<Derived>& m) {
    Base::template check_shape<Derived>();
    return Rotation2(detail::trusted, detail::value_or_fail(nearest_matrix(m)));
  }
  /// As nearest, but std::nullopt where it throws.
  template <class Derived>
  static std::optional<Rotation2> try_nearest(const Eigen::MatrixBase<Derived>& m) {
    Base::template check_shape<Derived>();
    return Base::try_from_verdict(nearest_matrix(m));
  }
  /// Re-orthonormalizes after long chains of products (the nearest rotation).
  Rotation2 normalized() const { return exp(angle()); }

  /// Eigen's Rotation2D with the same angle.
  explicit operator Eigen::Rotation2D<Scalar>() const { return Eigen::Rotation2D<Scalar>(angle()); }

 private:
  static detail::Verdict<matrix_type> angle_matrix(Scalar angle) {
    using std::isfinite;
    if (!isfinite(angle)) return detail::invalid<matrix_type>("rtf::Rotation2::from_angle", "angle is NaN or Inf");
    return detail::valid(detail::so2_exp(angle));
  }
  static detail::Verdict<matrix_type> nearest_matrix(const matrix_type& input) {
    constexpr const char* function = "rtf::Rotation2::nearest";
    if (!input.allFinite()) return detail::invalid<matrix_type>(function, "matrix has a NaN or Inf entry");
    // Scaled to unit size first: for entries near DBL_MAX, M10 - M01 would overflow.
    const matrix_type m = detail::scaled_to_unit(input);
    if (!(m(1, 0) - m(0, 1) != Scalar(0) || m(0, 0) + m(1, 1) != Scalar(0))) {
      return detail::invalid<matrix_type>(function, "matrix has no rotation part; its nearest rotation is not unique");
    }
    return detail::valid(detail::so2_exp(detail::so2_log(m)));
  }
};

/// The adjoint action: R_ab * a_b is the RotationAngle<A> of a_b, the same angle (Ad(R) = 1),
/// so that R_ab exp(a_b) = exp(R_ab * a_b) R_ab. Any other frame stops at adjoint_must_accept.
template <class A, class B, class S, class F>
RotationAngle<A, S> operator*(const Rotation2<A, B, S>&, const RotationAngle<F, S>& a) {
  if constexpr (detail::adjoint_must_accept<B, F>::value) {
    return RotationAngle<A, S>(a.angle());
  } else {
    return {};
  }
}

/// exp of so(2): the motion Rotation2<F, F> of a rotation angle of F (Rotation2::exp).
template <class F, class S>
Rotation2<F, F, S> exp(const RotationAngle<F, S>& a) {
  return Rotation2<F, F, S>::exp(a);
}
/// log of SO(2): the rotation angle of F of a motion Rotation2<F, F> (Rotation2::log).
template <class F, class S>
RotationAngle<F, S> log(const Rotation2<F, F, S>& r) {
  return r.log();
}

/// Prints "Rotation2<To, From>(angle rad)".
template <class To, class From, class S>
std::ostream& operator<<(std::ostream& os, const Rotation2<To, From, S>& r) {
  return os << "Rotation2<" << frame_name<To>() << ", " << frame_name<From>() << ">(" << r.angle() << " rad)";
}

/// Frame-free aliases, on rtf::DefaultFrame.
using Rotation2d = Rotation2<DefaultFrame, DefaultFrame, double>;
using Rotation2f = Rotation2<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
