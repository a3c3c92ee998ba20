// tests/property/lie_groups.hpp: what the Lie-calculus property tests share: the four groups
// (SO(2), SE(2), SO(3), SE(3)) with their samplers and scalar variants, central differences
// on a group and on a tangent, and the angles every Jacobian is checked at.
#pragma once

#include <rtf/lie/jacobians.hpp>
#include <rtf/lie/se2.hpp>
#include <rtf/lie/se3.hpp>
#include <rtf/lie/so2.hpp>
#include <rtf/lie/so3.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

namespace lie_test {

using namespace rtf_test;

// The four groups, each with its samplers and `with_scalar` for its autodiff and float
// variants; the two of space share the points and vectors they act on, as do the two of the
// plane.
template <class S>
struct Space {
  template <class F>
  using P = rtf::Point<F, S>;
  template <class F>
  using V = rtf::Vector<F, S>;
  template <class F>
  static P<F> point(Random& random) {
    return P<F>(random.vector<S>(3.0));
  }
  template <class F>
  static V<F> vector(Random& random) {
    return V<F>(random.vector<S>(3.0));
  }
};

template <class S>
struct SO3 : Space<S> {
  template <class S2>
  using with_scalar = SO3<S2>;
  template <class A, class B>
  using X = rtf::Rotation<A, B, S>;
  template <class F>
  using T = rtf::RotationVector<F, S>;
  static constexpr int n = 3;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>::from_matrix_unchecked(random.rotation<S>());
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    return T<F>(Eigen::Matrix<S, 3, 1>((random.vector().normalized() * angle).template cast<S>()));
  }
};

template <class S>
struct SE3 : Space<S> {
  template <class S2>
  using with_scalar = SE3<S2>;
  template <class A, class B>
  using X = rtf::Transform<A, B, S>;
  template <class F>
  using T = rtf::Twist<F, S>;
  static constexpr int n = 6;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>(rtf::Rotation<A, B, S>::from_matrix_unchecked(random.rotation<S>()),
                   rtf::Vector<A, S>(random.vector<S>(3.0)));
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    Eigen::Matrix<double, 6, 1> xi;
    xi << random.vector(2.0), random.vector().normalized() * angle;
    return T<F>(Eigen::Matrix<S, 6, 1>(xi.cast<S>()));
  }
};

template <class S>
struct Plane {
  template <class F>
  using P = rtf::Point2<F, S>;
  template <class F>
  using V = rtf::Vector2<F, S>;
  template <class F>
  static P<F> point(Random& random) {
    return P<F>(S(random.uniform(-3, 3)), S(random.uniform(-3, 3)));
  }
  template <class F>
  static V<F> vector(Random& random) {
    return V<F>(S(random.uniform(-3, 3)), S(random.uniform(-3, 3)));
  }
};

template <class S>
struct SO2 : Plane<S> {
  template <class S2>
  using with_scalar = SO2<S2>;
  template <class A, class B>
  using X = rtf::Rotation2<A, B, S>;
  template <class F>
  using T = rtf::RotationAngle<F, S>;
  static constexpr int n = 1;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>::from_angle(S(random.angle()));
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    return T<F>(S(random.uniform(0, 1) < 0.5 ? -angle : angle));
  }
};

template <class S>
struct SE2 : Plane<S> {
  template <class S2>
  using with_scalar = SE2<S2>;
  template <class A, class B>
  using X = rtf::Transform2<A, B, S>;
  template <class F>
  using T = rtf::Twist2<F, S>;
  static constexpr int n = 3;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>(rtf::Rotation2<A, B, S>::from_angle(S(random.angle())),
                   rtf::Vector2<A, S>(S(random.uniform(-3, 3)), S(random.uniform(-3, 3))));
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    return T<F>(Eigen::Matrix<S, 3, 1>(S(random.uniform(-2, 2)), S(random.uniform(-2, 2)),
                                       S(random.uniform(0, 1) < 0.5 ? -angle : angle)));
  }
};

template <class Y, class = void>
struct is_group_value : std::false_type {};
template <class Y>
struct is_group_value<Y, std::void_t<typename Y::template tangent_type<void>>> : std::true_type {};

/// y1 - y0 in the coordinates a Jacobian's rows use: a right or left difference of group
/// values, the plain difference of points, vectors and tangents.
template <class Side, class Y>
Eigen::VectorXd difference(const Y& y1, const Y& y0) {
  if constexpr (is_group_value<Y>::value) {
    if constexpr (std::is_same_v<Side, rtf::Right>) {
      return rtf::rminus(y1, y0).eigen().template cast<double>();
    } else {
      return rtf::lminus(y1, y0).eigen().template cast<double>();
    }
  } else {
    return (y1.eigen() - y0.eigen()).template cast<double>();
  }
}

/// Central differences of f at the group value x, perturbed on `Side` (x exp(d) or exp(d) x).
template <class Side, class OutSide = Side, class X, class Fn>
Eigen::MatrixXd numeric_jacobian(const X& x, Fn f, double h = 1e-6) {
  using F = std::conditional_t<std::is_same_v<Side, rtf::Right>, typename X::from_frame, typename X::to_frame>;
  using Tangent = typename X::template tangent_type<F>;
  const auto y0 = f(x);
  Eigen::MatrixXd m;
  for (int i = 0; i < Tangent::dimension; ++i) {
    typename Tangent::eigen_type e = Tangent::eigen_type::Zero();
    e(i) = typename Tangent::scalar_type(h);
    const Tangent d(e);
    const auto perturb = [&](const Tangent& t) {
      if constexpr (std::is_same_v<Side, rtf::Right>) {
        return rtf::rplus(x, t);
      } else {
        return rtf::lplus(t, x);
      }
    };
    const X plus = perturb(d), minus = perturb(-d);
    const Eigen::VectorXd column = (difference<OutSide>(f(plus), y0) - difference<OutSide>(f(minus), y0)) / (2 * h);
    if (i == 0) m.resize(column.size(), Tangent::dimension);
    m.col(i) = column;
  }
  return m;
}

/// Central differences of f at the tangent tau (perturbed additively).
template <class OutSide, class Tangent, class Fn>
Eigen::MatrixXd numeric_jacobian_of_tangent(const Tangent& tau, Fn f, double h = 1e-6) {
  const auto y0 = f(tau);
  Eigen::MatrixXd m;
  for (int i = 0; i < Tangent::dimension; ++i) {
    typename Tangent::eigen_type e = Tangent::eigen_type::Zero();
    e(i) = h;
    const Eigen::VectorXd column =
        (difference<OutSide>(f(Tangent(tau.eigen() + e)), y0) - difference<OutSide>(f(Tangent(tau.eigen() - e)), y0)) /
        (2 * h);
    if (i == 0) m.resize(column.size(), Tangent::dimension);
    m.col(i) = column;
  }
  return m;
}

template <class J>
double error(const J& analytic, const Eigen::MatrixXd& numeric) {
  const Eigen::MatrixXd a = analytic.matrix().template cast<double>();
  REQUIRE(a.rows() == numeric.rows());
  REQUIRE(a.cols() == numeric.cols());
  return (a - numeric).cwiseAbs().maxCoeff() / std::max(1.0, a.cwiseAbs().maxCoeff());
}

// The angles every Jacobian is checked at: random ones, and within 1e-6 of 0 and of pi.
inline const std::vector<double> angles = {0.0, 1e-7, 1e-3, 0.3, 0.9, 1.7, 2.5, pi - 1e-3, pi - 1e-6};
inline constexpr double fd_tolerance = 2e-7;

}  // namespace lie_test
