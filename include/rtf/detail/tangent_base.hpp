// rtf/detail/tangent_base.hpp: TangentBase, what every tangent (Twist, RotationVector, Twist2, RotationAngle)
// shares: N coordinates in the Lie algebra of the motions of frame F, their vector-space
// operations, relabel, cast, comparison and printing, written once.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <ostream>
#include <type_traits>

#include "rtf/frame.hpp"
#include "rtf/tolerance.hpp"

namespace rtf::detail {

/// The coordinates (top, bottom) of two fixed-size column vectors, stacked by fixed-size
/// halves. Not Eigen's comma initializer: it fills runtime-sized blocks, which g++ 12 at -O2
/// and above with AVX vectorizes with a 4-double load it then reports as partly outside a
/// 3-vector (-Warray-bounds, a false positive) in every program that stacks a twist.
template <class Top, class Bottom, int TopRows = int{Top::RowsAtCompileTime},
          int BottomRows = int{Bottom::RowsAtCompileTime}>
Eigen::Matrix<typename Top::Scalar, TopRows + BottomRows, 1> stacked(const Eigen::MatrixBase<Top>& top,
                                                                     const Eigen::MatrixBase<Bottom>& bottom) {
  static_assert(int{Top::ColsAtCompileTime} == 1 && int{Bottom::ColsAtCompileTime} == 1,
                "rtf: stacked takes two column vectors");
  Eigen::Matrix<typename Top::Scalar, TopRows + BottomRows, 1> out;
  out.template head<TopRows>() = top;
  out.template tail<BottomRows>() = bottom;
  return out;
}

/// Two tangents combined by + or -, or converted, must be of one frame: tangents of
/// different frames are coordinates in different bases of the Lie algebra.
template <class Left, class Right>
struct tangents_must_share_frame {
  static_assert(same_frame<Left, Right>,
                "rtf: frame mismatch: tangents of different frames never mix (add, subtract, compare "
                "or convert); carry one into the other's frame first with the adjoint (T_ab * xi_b "
                "is a Twist<A>), or say .relabel<F>() if the two frames are really one");
  static constexpr bool value = same_frame<Left, Right>;
};

/// An element of the Lie algebra of the motions of frame F (so(3), se(3), so(2), se(2)) in
/// exponential coordinates, N of them. `Self` is the public class template, so results keep
/// their type. Tangents form a vector space: they add, subtract and scale, within one frame.
template <template <class, class> class Self, class F, class Scalar, int N>
class TangentBase {
 public:
  using frame = F;
  using scalar_type = Scalar;
  using eigen_type = Eigen::Matrix<Scalar, N, 1>;
  static constexpr int dimension = N;

  /// The zero tangent: exp of it is the identity.
  TangentBase() : c_(eigen_type::Zero()) {}
  /// From Eigen coordinates, which the caller asserts are in F and in Self's order.
  explicit TangentBase(const eigen_type& c) noexcept : c_(c) {}
  template <class Derived>
  explicit TangentBase(const Eigen::MatrixBase<Derived>& c) : c_(c) {
    static_assert(Derived::SizeAtCompileTime == N,
                  "rtf: wrong number of coordinates for this tangent (Twist: 6 (rho, omega), RotationVector: 3, "
                  "Twist2: 3 (rho, omega), RotationAngle: 1)");
  }
  /// Tangents of other frames or scalars never convert implicitly; the public classes'
  /// converting constructors call this only to say why (use relabel<>(), cast<>(), or the
  /// adjoint to carry a tangent into another frame).
  template <class OtherF, class OtherScalar>
  explicit TangentBase(const TangentBase<Self, OtherF, OtherScalar, N>&) : c_(eigen_type::Zero()) {
    static_assert(tangents_must_share_frame<F, OtherF>::value);
    static_assert(scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Self<F, Scalar> zero() { return Self<F, Scalar>(); }

  /// The N exponential coordinates, in Self's documented order.
  const eigen_type& eigen() const noexcept { return c_; }
  Scalar operator[](Eigen::Index i) const { return c_[i]; }
  Scalar norm() const { return c_.norm(); }
  Scalar squared_norm() const { return c_.squaredNorm(); }

  Self<F, Scalar> operator-() const { return Self<F, Scalar>(eigen_type(-c_)); }
  Self<F, Scalar>& operator+=(const Self<F, Scalar>& other) {
    c_ += other.eigen();
    return self();
  }
  Self<F, Scalar>& operator-=(const Self<F, Scalar>& other) {
    c_ -= other.eigen();
    return self();
  }
  Self<F, Scalar>& operator*=(Scalar s) {
    c_ *= s;
    return self();
  }
  Self<F, Scalar>& operator/=(Scalar s) {
    c_ /= s;
    return self();
  }

  /// The same coordinates tagged with another frame: the explicit, greppable way to say so.
  template <class NewF>
  Self<NewF, Scalar> relabel() const {
    return Self<NewF, Scalar>(c_);
  }
  /// The same tangent in another scalar type (float <-> double, or an autodiff type).
  template <class NewScalar>
  Self<F, NewScalar> cast() const {
    return Self<F, NewScalar>(Eigen::Matrix<NewScalar, N, 1>(c_.template cast<NewScalar>()));
  }
  /// True if every coordinate differs by at most `tolerance * max(1, |coordinates|)`.
  bool is_approx(const Self<F, Scalar>& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    const Scalar scale = max(Scalar(1), max(c_.cwiseAbs().maxCoeff(), other.eigen().cwiseAbs().maxCoeff()));
    return (c_ - other.eigen()).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

 protected:
  eigen_type c_;

 private:
  Self<F, Scalar>& self() { return static_cast<Self<F, Scalar>&>(*this); }
};

}  // namespace rtf::detail

namespace rtf {

template <template <class, class> class T, class F1, class F2, class S, int N>
T<F1, S> operator+(const detail::TangentBase<T, F1, S, N>& a, const detail::TangentBase<T, F2, S, N>& b) {
  if constexpr (detail::tangents_must_share_frame<F1, F2>::value) {
    return T<F1, S>(typename T<F1, S>::eigen_type(a.eigen() + b.eigen()));
  } else {
    return {};
  }
}
template <template <class, class> class T, class F1, class F2, class S, int N>
T<F1, S> operator-(const detail::TangentBase<T, F1, S, N>& a, const detail::TangentBase<T, F2, S, N>& b) {
  if constexpr (detail::tangents_must_share_frame<F1, F2>::value) {
    return T<F1, S>(typename T<F1, S>::eigen_type(a.eigen() - b.eigen()));
  } else {
    return {};
  }
}
// The scalar argument is not deduced, so `0.5 * xi` works for a Twist<F, double>.
template <template <class, class> class T, class F, class S, int N>
T<F, S> operator*(const detail::TangentBase<T, F, S, N>& x, typename detail::TangentBase<T, F, S, N>::scalar_type s) {
  return T<F, S>(typename T<F, S>::eigen_type(x.eigen() * s));
}
template <template <class, class> class T, class F, class S, int N>
T<F, S> operator*(typename detail::TangentBase<T, F, S, N>::scalar_type s, const detail::TangentBase<T, F, S, N>& x) {
  return T<F, S>(typename T<F, S>::eigen_type(s * x.eigen()));
}
template <template <class, class> class T, class F, class S, int N>
T<F, S> operator/(const detail::TangentBase<T, F, S, N>& x, typename detail::TangentBase<T, F, S, N>::scalar_type s) {
  return T<F, S>(typename T<F, S>::eigen_type(x.eigen() / s));
}

/// Exact equality of the coordinates (use is_approx for computed tangents).
template <template <class, class> class T, class F, class S, int N>
bool operator==(const detail::TangentBase<T, F, S, N>& a, const detail::TangentBase<T, F, S, N>& b) {
  return a.eigen() == b.eigen();
}
template <template <class, class> class T, class F, class S, int N>
bool operator!=(const detail::TangentBase<T, F, S, N>& a, const detail::TangentBase<T, F, S, N>& b) {
  return !(a == b);
}

/// Prints e.g. "Twist<Camera>(1, 2, 3, 0.1, 0.2, 0.3)": the kind, the frame, the N coordinates.
template <template <class, class> class T, class F, class S, int N>
std::ostream& operator<<(std::ostream& os, const detail::TangentBase<T, F, S, N>& x) {
  os << T<F, S>::kind_name << "<" << frame_name<F>() << ">(";
  for (int i = 0; i < N; ++i) os << (i > 0 ? ", " : "") << x.eigen()[i];
  return os << ")";
}

}  // namespace rtf
