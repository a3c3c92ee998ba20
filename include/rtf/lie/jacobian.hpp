// rtf/lie/jacobian.hpp: Jacobian<Out, In>, a derivative whose rows are the coordinates of Out
// and whose columns those of In, so that the chain rule J_c_b * J_b_a is checked by the
// compiler.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <ostream>
#include <type_traits>

#include "rtf/frame.hpp"

namespace rtf {

namespace detail {

/// The number of coordinates of a value type that can be differentiated: points, vectors,
/// tangents (Twist, RotationVector, Twist2) and pixels, each an Eigen column vector.
template <class T>
constexpr int coordinate_count() {
  static_assert(T::eigen_type::ColsAtCompileTime == 1 && T::eigen_type::RowsAtCompileTime > 0,
                "rtf: a Jacobian's Out and In are fixed-size value types (a point, a vector, a tangent such as "
                "Twist<F>, or a pixel)");
  return T::eigen_type::RowsAtCompileTime;
}

/// The check behind J_c_b * J_b_a: the left factor's In is the right factor's Out.
template <class LeftIn, class RightOut>
struct jacobians_must_chain {
  static_assert(std::is_same_v<LeftIn, RightOut>,
                "rtf: Jacobian mismatch: the chain rule J_c_b * J_b_a needs the left factor's In (its "
                "columns) to be the right factor's Out (its rows); these differ (another frame, another "
                "kind of tangent, or a perturbation of the other side)");
  static constexpr bool value = std::is_same_v<LeftIn, RightOut>;
};

}  // namespace detail

/// The derivative d Out / d In of a function from In to Out, at a point: rows are Out's
/// coordinates, columns In's, each in that type's documented order. For a Lie group value
/// the coordinates are those of its tangent (a Twist<F> for a Transform perturbed on the
/// side of frame F), so the type records which perturbation the derivative is for: for
/// T : Transform<A, B>, a Jacobian<..., Twist<B>> is for T * exp(xi_b), one in Twist<A> for
/// exp(xi_a) * T. Named J_out_in in rtf (as in manif). J_c_b * J_b_a is a Jacobian<C, A>;
/// a product whose inner types differ does not compile.
template <class Out, class In, class Scalar = typename Out::scalar_type>
class Jacobian {
 public:
  using out_type = Out;
  using in_type = In;
  using scalar_type = Scalar;
  static constexpr int rows = detail::coordinate_count<Out>();
  static constexpr int cols = detail::coordinate_count<In>();
  using matrix_type = Eigen::Matrix<Scalar, rows, cols>;
  static_assert(std::is_same_v<typename Out::scalar_type, Scalar> && std::is_same_v<typename In::scalar_type, Scalar>,
                "rtf: scalar mismatch: a Jacobian's Out and In have its scalar type");

  /// Zero.
  Jacobian() : m_(matrix_type::Zero()) {}
  /// From the Eigen matrix, whose rows the caller asserts are Out's and columns In's.
  explicit Jacobian(const matrix_type& m) noexcept : m_(m) {}
  template <class Derived>
  explicit Jacobian(const Eigen::MatrixBase<Derived>& m) : m_(m) {}

  /// d x / d x: the identity, for Out = In.
  static Jacobian identity() {
    static_assert(std::is_same_v<Out, In>, "rtf: only a Jacobian of a type with respect to itself can be the identity");
    return Jacobian(matrix_type::Identity());
  }

  const matrix_type& matrix() const noexcept { return m_; }
  Scalar operator()(Eigen::Index row, Eigen::Index col) const { return m_(row, col); }

  /// The derivative of the inverse function, d In / d Out, for a square Jacobian (the
  /// inverse matrix; NaN or Inf for a singular one, as Eigen's inverse).
  Jacobian<In, Out, Scalar> inverse() const {
    static_assert(rows == cols, "rtf: only a square Jacobian has an inverse");
    return Jacobian<In, Out, Scalar>(Eigen::Matrix<Scalar, cols, rows>(m_.inverse()));
  }

  Jacobian operator-() const { return Jacobian(matrix_type(-m_)); }
  /// The sum of two derivatives of the same Out with respect to the same In.
  Jacobian operator+(const Jacobian& other) const { return Jacobian(matrix_type(m_ + other.m_)); }
  Jacobian operator-(const Jacobian& other) const { return Jacobian(matrix_type(m_ - other.m_)); }

  /// True if every entry differs by at most `tolerance * max(1, |entries|)`.
  bool is_approx(const Jacobian& other, Scalar tolerance) const {
    using std::max;
    const Scalar scale = max(Scalar(1), max(m_.cwiseAbs().maxCoeff(), other.m_.cwiseAbs().maxCoeff()));
    return (m_ - other.m_).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

 private:
  matrix_type m_;
};

/// The chain rule: d C / d B times d B / d A is d C / d A.
template <class C, class B, class B2, class A, class S>
Jacobian<C, A, S> operator*(const Jacobian<C, B, S>& j_c_b, const Jacobian<B2, A, S>& j_b_a) {
  if constexpr (detail::jacobians_must_chain<B, B2>::value) {
    return Jacobian<C, A, S>(typename Jacobian<C, A, S>::matrix_type(j_c_b.matrix() * j_b_a.matrix()));
  } else {
    return Jacobian<C, A, S>();
  }
}

template <class Out, class In, class S>
Jacobian<Out, In, S> operator*(S s, const Jacobian<Out, In, S>& j) {
  return Jacobian<Out, In, S>(typename Jacobian<Out, In, S>::matrix_type(s * j.matrix()));
}

/// Exact equality of the matrices.
template <class Out, class In, class S>
bool operator==(const Jacobian<Out, In, S>& a, const Jacobian<Out, In, S>& b) {
  return a.matrix() == b.matrix();
}
template <class Out, class In, class S>
bool operator!=(const Jacobian<Out, In, S>& a, const Jacobian<Out, In, S>& b) {
  return !(a == b);
}

/// Prints "Jacobian (rows x cols)" and the matrix.
template <class Out, class In, class S>
std::ostream& operator<<(std::ostream& os, const Jacobian<Out, In, S>& j) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Jacobian (" << j.rows << " x " << j.cols << ")\n" << j.matrix().format(format);
}

}  // namespace rtf
