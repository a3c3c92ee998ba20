// rtf/ceres.hpp: Ceres Solver's ceres::Manifold for Rotation and Transform parameter blocks,
// with the perturbation side in the type, and the conversions between rtf values and the
// blocks. Optional: include it only where Ceres (2.1 or later) is available; rtf.hpp does not.
#pragma once

#include <ceres/manifold.h>

#include <Eigen/Core>

#include <type_traits>

#include "rtf/detail/so3.hpp"
#include "rtf/detail/tangent_base.hpp"
#include "rtf/lie/plus_minus.hpp"
#include "rtf/rotation.hpp"
#include "rtf/tangent.hpp"
#include "rtf/transform.hpp"

namespace rtf {

namespace detail {

/// What a parameter block of Value holds: its storage, as rtf lays it out.
template <class Value>
struct ceres_block;
template <class To, class From, class Scalar>
struct ceres_block<Rotation<To, From, Scalar>> {
  static constexpr int ambient = 9;
  static constexpr int tangent = 3;
};
template <class To, class From, class Scalar>
struct ceres_block<Transform<To, From, Scalar>> {
  static constexpr int ambient = 12;
  static constexpr int tangent = 6;
};

}  // namespace detail

/// The number of doubles in the Ceres parameter block of a Rotation (9: the matrix, column
/// by column) or a Transform (12: the rotation's 9, then the translation).
template <class Value>
inline constexpr int ceres_block_size = detail::ceres_block<Value>::ambient;

/// Writes x into a parameter block of ceres_block_size<Value> scalars.
template <class To, class From, class Scalar>
void to_ceres_block(const Rotation<To, From, Scalar>& x, Scalar* block) {
  Eigen::Map<Eigen::Matrix<Scalar, 3, 3>> r(block);
  r = x.matrix();
}
template <class To, class From, class Scalar>
void to_ceres_block(const Transform<To, From, Scalar>& x, Scalar* block) {
  Eigen::Map<Eigen::Matrix<Scalar, 3, 3>> r(block);
  Eigen::Map<Eigen::Matrix<Scalar, 3, 1>> d(block + 9);
  r = x.rotation().matrix();
  d = x.translation().eigen();
}

/// The value a parameter block holds, for Value = Rotation<To, From, T> or Transform<To, From,
/// T> with T double or a ceres::Jet (in an autodiff cost functor). Unchecked: a block that
/// to_ceres_block wrote and the manifold moved holds a rotation by construction.
template <class Value, class T>
Value from_ceres_block(const T* block) {
  using Scalar = typename Value::scalar_type;
  static_assert(std::is_same_v<Scalar, T>, "rtf: the block's scalar is the value's");
  const Eigen::Map<const Eigen::Matrix<Scalar, 3, 3>> r(block);
  if constexpr (detail::ceres_block<Value>::ambient == 9) {
    return Value(detail::trusted, Eigen::Matrix<Scalar, 3, 3>(r));
  } else {
    return Value(detail::trusted, Eigen::Matrix<Scalar, 3, 3>(r),
                 Eigen::Matrix<Scalar, 3, 1>(Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>>(block + 9)));
  }
}

/// ceres::Manifold for a parameter block holding Value = Rotation<To, From> or Transform<To,
/// From> (see ceres_block_size), moved along the group: Plus(x, delta) is x * exp(delta) for
/// Side = Right, delta a tangent of From (RotationVector<From> or Twist<From>, (rho, omega)),
/// or exp(delta) * x for Side = Left, delta a tangent of To; Minus(y, x) is rminus(y, x) or
/// lminus(y, x) correspondingly. The ambient block is the matrix itself (9 or 12 doubles,
/// against 4 or 7 for a quaternion parameterization): rtf's storage, so a solution is read
/// back without a conversion, and every Plus returns a rotation kept in SO(3) by rtf's
/// product.
template <class Value, class Side = Right>
class CeresManifold final : public ceres::Manifold {
  using Block = detail::ceres_block<Value>;
  using To = typename Value::to_frame;
  using From = typename Value::from_frame;
  static_assert(std::is_same_v<typename Value::scalar_type, double>, "rtf: Ceres parameter blocks are of doubles");
  static_assert(std::is_same_v<Side, Right> || std::is_same_v<Side, Left>,
                "rtf: the perturbation side is rtf::Right (x * exp(delta)) or rtf::Left (exp(delta) * x)");

 public:
  using value_type = Value;
  using side = Side;
  /// The tangent a step is: of From on the right, of To on the left.
  using tangent_type = typename Value::template tangent_type<std::conditional_t<std::is_same_v<Side, Right>, From, To>>;

  int AmbientSize() const override { return Block::ambient; }
  int TangentSize() const override { return Block::tangent; }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    const Value value = from_ceres_block<Value>(x);
    const typename tangent_type::eigen_type coordinates = Eigen::Map<const typename tangent_type::eigen_type>(delta);
    const tangent_type step(coordinates);
    if constexpr (std::is_same_v<Side, Right>) {
      to_ceres_block(rplus(value, step), x_plus_delta);
    } else {
      to_ceres_block(lplus(step, value), x_plus_delta);
    }
    return true;
  }

  /// d Plus(x, delta) / d delta at delta = 0, row-major (ambient x tangent): the block of
  /// x * hat(e_k) (right) or hat(e_k) * x (left) for each tangent direction e_k.
  bool PlusJacobian(const double* x, double* jacobian) const override {
    const Value value = from_ceres_block<Value>(x);
    Eigen::Map<Eigen::Matrix<double, Block::ambient, Block::tangent, Eigen::RowMajor>> j(jacobian);
    for (int k = 0; k < Block::tangent; ++k) {
      j.col(k) = plus_derivative(value, k);
    }
    return true;
  }

  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const Value a = from_ceres_block<Value>(y), b = from_ceres_block<Value>(x);
    Eigen::Map<typename tangent_type::eigen_type> out(y_minus_x);
    if constexpr (std::is_same_v<Side, Right>) {
      out = rminus(a, b).eigen();
    } else {
      out = lminus(a, b).eigen();
    }
    return true;
  }

  /// d Minus(y, x) / d y at y = x, row-major (tangent x ambient). Off the manifold Minus is
  /// what rtf's product makes of a block that is not a rotation: the first two columns of
  /// x^-1 y (right) or y x^-1 (left), I + M to first order, re-orthonormalized from the first
  /// (Gram-Schmidt; rtf/detail/rotation_product.hpp), so omega = (M21, -M20, M10), with
  /// M = R^T dR or dR R^T; and rho = R^T dt (right) or dt - M t (left). A left inverse of
  /// PlusJacobian, and the derivative Ceres' numeric checks see.
  bool MinusJacobian(const double* x, double* jacobian) const override {
    const Value value = from_ceres_block<Value>(x);
    Eigen::Map<Eigen::Matrix<double, Block::tangent, Block::ambient, Eigen::RowMajor>> j(jacobian);
    for (int i = 0; i < Block::ambient; ++i) {
      Eigen::Matrix<double, Block::ambient, 1> e = Eigen::Matrix<double, Block::ambient, 1>::Zero();
      e(i) = 1;
      j.col(i) = minus_derivative(value, e);
    }
    return true;
  }

 private:
  static const Eigen::Matrix3d& rotation_of(const Value& v) {
    if constexpr (Block::ambient == 9) {
      return v.matrix();
    } else {
      return v.rotation().matrix();
    }
  }

  // The block of x * hat(e_k) or hat(e_k) * x.
  static Eigen::Matrix<double, Block::ambient, 1> plus_derivative(const Value& v, int k) {
    const Eigen::Matrix3d& r = rotation_of(v);
    Eigen::Matrix<double, Block::ambient, 1> out = Eigen::Matrix<double, Block::ambient, 1>::Zero();
    Eigen::Map<Eigen::Matrix3d> dr(out.data());
    const int rotational = Block::ambient == 9 ? k : k - 3;
    if (rotational >= 0) {
      const Eigen::Matrix3d w = detail::skew(Eigen::Vector3d(Eigen::Vector3d::Unit(rotational)));
      dr = std::is_same_v<Side, Right> ? Eigen::Matrix3d(r * w) : Eigen::Matrix3d(w * r);
      if constexpr (Block::ambient == 12) {
        // Right: the translation of x * hat(e) is R * (rho part) = 0; left: [w]x t.
        if constexpr (std::is_same_v<Side, Left>) {
          Eigen::Map<Eigen::Vector3d>(out.data() + 9) = w * v.translation().eigen();
        }
      }
    } else if constexpr (Block::ambient == 12) {
      // A translational direction: R e_k (right) or e_k (left).
      Eigen::Map<Eigen::Vector3d>(out.data() + 9) =
          std::is_same_v<Side, Right> ? Eigen::Vector3d(r.col(k)) : Eigen::Vector3d(Eigen::Vector3d::Unit(k));
    }
    return out;
  }

  // The first-order change of Minus(x + dy, x) for an ambient change dy.
  static typename tangent_type::eigen_type minus_derivative(const Value& v,
                                                            const Eigen::Matrix<double, Block::ambient, 1>& dy) {
    const Eigen::Matrix3d& r = rotation_of(v);
    const Eigen::Map<const Eigen::Matrix3d> dr(dy.data());
    const Eigen::Matrix3d m =
        std::is_same_v<Side, Right> ? Eigen::Matrix3d(r.transpose() * dr) : Eigen::Matrix3d(dr * r.transpose());
    const Eigen::Vector3d omega(m(2, 1), -m(2, 0), m(1, 0));
    typename tangent_type::eigen_type out;
    if constexpr (Block::ambient == 9) {
      out = omega;
    } else {
      const Eigen::Map<const Eigen::Vector3d> dt(dy.data() + 9);
      const Eigen::Vector3d rho = std::is_same_v<Side, Right> ? Eigen::Vector3d(r.transpose() * dt)
                                                              : Eigen::Vector3d(dt - m * v.translation().eigen());
      out = detail::stacked(rho, omega);
    }
    return out;
  }
};

}  // namespace rtf
