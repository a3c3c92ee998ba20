// tests/support/dual.hpp: a minimal forward-mode dual number a + b eps (eps^2 = 0), the
// autodiff scalar the scalar-genericity tests use when ceres::Jet is not available.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <ostream>

namespace rtf_test {

struct Dual {
  double a = 0;  // value
  double b = 0;  // derivative

  Dual() = default;
  Dual(double value) : a(value) {}  // NOLINT: implicit, as a scalar literal must convert
  Dual(double value, double derivative) : a(value), b(derivative) {}

  Dual& operator+=(const Dual& o) {
    a += o.a;
    b += o.b;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    a -= o.a;
    b -= o.b;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    b = b * o.a + a * o.b;
    a *= o.a;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    b = (b * o.a - a * o.b) / (o.a * o.a);
    a /= o.a;
    return *this;
  }
};

inline Dual operator+(Dual x, const Dual& y) { return x += y; }
inline Dual operator-(Dual x, const Dual& y) { return x -= y; }
inline Dual operator*(Dual x, const Dual& y) { return x *= y; }
inline Dual operator/(Dual x, const Dual& y) { return x /= y; }
inline Dual operator-(const Dual& x) { return {-x.a, -x.b}; }
inline Dual operator+(const Dual& x) { return x; }
inline bool operator<(const Dual& x, const Dual& y) { return x.a < y.a; }
inline bool operator>(const Dual& x, const Dual& y) { return x.a > y.a; }
inline bool operator<=(const Dual& x, const Dual& y) { return x.a <= y.a; }
inline bool operator>=(const Dual& x, const Dual& y) { return x.a >= y.a; }
inline bool operator==(const Dual& x, const Dual& y) { return x.a == y.a; }
inline bool operator!=(const Dual& x, const Dual& y) { return x.a != y.a; }

inline Dual sin(const Dual& x) { return {std::sin(x.a), std::cos(x.a) * x.b}; }
inline Dual cos(const Dual& x) { return {std::cos(x.a), -std::sin(x.a) * x.b}; }
inline Dual sqrt(const Dual& x) {
  const double s = std::sqrt(x.a);
  return {s, x.b / (2 * s)};
}
inline Dual atan2(const Dual& y, const Dual& x) {
  const double r2 = x.a * x.a + y.a * y.a;
  return {std::atan2(y.a, x.a), (x.a * y.b - y.a * x.b) / r2};
}
inline Dual abs(const Dual& x) { return x.a < 0 ? -x : x; }
inline Dual abs2(const Dual& x) { return x * x; }
inline bool isfinite(const Dual& x) { return std::isfinite(x.a) && std::isfinite(x.b); }
inline bool isnan(const Dual& x) { return std::isnan(x.a) || std::isnan(x.b); }
inline bool isinf(const Dual& x) { return std::isinf(x.a) || std::isinf(x.b); }
inline Dual max(const Dual& x, const Dual& y) { return x < y ? y : x; }
inline Dual min(const Dual& x, const Dual& y) { return y < x ? y : x; }

inline std::ostream& operator<<(std::ostream& os, const Dual& x) { return os << x.a << "+" << x.b << "e"; }

}  // namespace rtf_test

template <>
struct std::numeric_limits<rtf_test::Dual> : std::numeric_limits<double> {
  static rtf_test::Dual epsilon() noexcept { return std::numeric_limits<double>::epsilon(); }
  static rtf_test::Dual max() noexcept { return std::numeric_limits<double>::max(); }
  static rtf_test::Dual lowest() noexcept { return std::numeric_limits<double>::lowest(); }
};

namespace Eigen {
template <>
struct NumTraits<rtf_test::Dual> : NumTraits<double> {
  using Real = rtf_test::Dual;
  using NonInteger = rtf_test::Dual;
  using Nested = rtf_test::Dual;
  using Literal = rtf_test::Dual;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 4
  };
  static rtf_test::Dual epsilon() { return NumTraits<double>::epsilon(); }
  static rtf_test::Dual dummy_precision() { return NumTraits<double>::dummy_precision(); }
  static rtf_test::Dual highest() { return NumTraits<double>::highest(); }
  static rtf_test::Dual lowest() { return NumTraits<double>::lowest(); }
  static int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
