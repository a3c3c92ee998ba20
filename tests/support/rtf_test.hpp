// tests/support/rtf_test.hpp: frames, random samples and independent reference formulas
// shared by the tests. Nothing here calls the rtf code under test.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <rtf/error.hpp>
#include <rtf/frame.hpp>

#include <cmath>
#include <random>
#include <string>

#include "catch.hpp"

namespace rtf_test {

RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Body);
RTF_FRAME(Link);
RTF_FRAME(Camera);

inline constexpr double pi = 3.141592653589793238462643383279502884;
// The machine epsilon of double, the unit of the tests' tolerances in double.
inline constexpr double eps = std::numeric_limits<double>::epsilon();

template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;

/// d distort / d p of a lens model at p, by central differences of step h.
template <class Model>
Eigen::Matrix2d numeric_lens_jacobian(const Model& model, const Eigen::Vector2d& p, double h) {
  Eigen::Matrix2d j;
  for (int c = 0; c < 2; ++c) {
    const Eigen::Vector2d e = Eigen::Vector2d::Unit(c) * h;
    j.col(c) = (model.distort(p + e) - model.distort(p - e)) / (2 * h);
  }
  return j;
}

/// Largest absolute entry of a - b.
template <class A, class B>
auto max_abs_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

/// M x summed row by row from the left, (m_i0 x_0 + m_i1 x_1) + m_i2 x_2: the order in which
/// rtf's rotations and transforms act on coordinates (rtf/detail/rigid_map.hpp), so that their
/// results can be checked to the bit. (Eigen's own product may sum a row in another order, per
/// vector unit, and differ in the last bit.)
inline Eigen::Vector3d row_sums(const Eigen::Matrix3d& m, const Eigen::Vector3d& x) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    double sum = m(i, 0) * x[0];
    sum += m(i, 1) * x[1];
    sum += m(i, 2) * x[2];
    out[i] = sum;
  }
  return out;
}

/// The lecture's basic rotation matrices, typed in entry by entry ("Rotation With Respect
/// To The Current Frame" slides), as references for rot_x, rot_y, rot_z.
template <class S>
Mat3<S> lecture_rx(S t) {
  Mat3<S> m;
  m << 1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t);
  return m;
}
template <class S>
Mat3<S> lecture_ry(S t) {
  Mat3<S> m;
  m << std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t);
  return m;
}
template <class S>
Mat3<S> lecture_rz(S t) {
  Mat3<S> m;
  m << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  return m;
}

/// |a - b| as angles: the distance on the circle, in [0, pi].
inline double wrapped_difference(double a, double b) { return std::abs(std::remainder(a - b, 2 * pi)); }

/// A rigid motion with a uniformly random rotation (a normalized Gaussian quaternion) and a
/// Gaussian translation.
inline Eigen::Isometry3d random_isometry(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  return t;
}

/// The message of the rtf::InvalidArgument that f throws, or "(no exception)".
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const rtf::InvalidArgument& e) {
    return e.what();
  }
  return "(no exception)";
}

/// Deterministic random source for property tests (fixed seed: failures reproduce).
class Random {
 public:
  explicit Random(unsigned long long seed = 20261213) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double angle() { return uniform(-pi, pi); }

  template <class S = double>
  Vec3<S> vector(double scale = 10.0) {
    return Vec3<double>(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)).template cast<S>();
  }

  /// A rotation uniformly distributed on SO(3): the matrix of a uniformly random unit
  /// quaternion (normalized Gaussian 4-vector), written out by hand from its entries.
  template <class S = double>
  Mat3<S> rotation() {
    std::normal_distribution<double> normal;
    double w = normal(rng_), x = normal(rng_), y = normal(rng_), z = normal(rng_);
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    Mat3<double> m;
    // clang-format off: one matrix row per line
    m << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
        1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
    // clang-format on
    return m.cast<S>();
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace rtf_test
