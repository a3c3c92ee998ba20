// rtf/camera/pixel.hpp: Pixel (image coordinates u, v) and Pixels (a 2xN batch).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <type_traits>
#include <utility>

#include "rtf/tolerance.hpp"

namespace rtf {

namespace detail {
/// The coordinate of a pixel that does not exist: for float and double the NaN with every
/// bit set (what a vector compare mask is, so that the batched kernel writes it with one
/// OR, and the single-point calls write the same bits); the quiet NaN for other scalars.
template <class Scalar>
inline Scalar no_pixel_coordinate() noexcept {
  if constexpr (std::is_floating_point_v<Scalar> && (sizeof(Scalar) == 4 || sizeof(Scalar) == 8)) {
    using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
    const Bits ones = ~Bits{0};
    Scalar nan;
    std::memcpy(&nan, &ones, sizeof nan);
    return nan;
  } else {
    return std::numeric_limits<Scalar>::quiet_NaN();
  }
}
}  // namespace detail

/// Image coordinates (u, v) in pixels: u to the right (column), v down (row), the origin
/// at the top-left corner of the top-left pixel, as in OpenCV. A pixel that could not be
/// projected (a point behind the camera) is (NaN, NaN): is_valid() says which.
template <class Scalar = double>
class Pixel {
 public:
  using scalar_type = Scalar;
  using eigen_type = Eigen::Matrix<Scalar, 2, 1>;

  Pixel() : p_(eigen_type::Zero()) {}
  Pixel(Scalar u, Scalar v) : p_(u, v) {}
  template <class Derived>
  explicit Pixel(const Eigen::MatrixBase<Derived>& p) : p_(p) {}

  /// The pixel of nothing: (NaN, NaN), in float and double the NaN with every bit set
  /// (printed -nan), the same bits from every projection call.
  static Pixel invalid() { return Pixel(detail::no_pixel_coordinate<Scalar>(), detail::no_pixel_coordinate<Scalar>()); }

  Scalar u() const { return p_.x(); }
  Scalar v() const { return p_.y(); }
  const eigen_type& eigen() const noexcept { return p_; }
  /// False for the (NaN, NaN) of a point that could not be projected.
  bool is_valid() const { return p_.allFinite(); }
  /// True if u and v differ by at most `tolerance * max(1, |u|, |v|)`.
  bool is_approx(const Pixel& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    const Scalar scale = max(Scalar(1), max(p_.cwiseAbs().maxCoeff(), other.p_.cwiseAbs().maxCoeff()));
    return (p_ - other.p_).cwiseAbs().maxCoeff() <= tolerance * scale;
  }
  /// The same pixel in another scalar type.
  template <class NewScalar>
  Pixel<NewScalar> cast() const {
    return Pixel<NewScalar>(Eigen::Matrix<NewScalar, 2, 1>(p_.template cast<NewScalar>()));
  }

 private:
  eigen_type p_;
};

/// A batch of N pixels, the columns of a 2xN matrix (u, v interleaved in memory).
template <class Scalar = double>
class Pixels {
 public:
  using scalar_type = Scalar;
  using eigen_type = Eigen::Matrix<Scalar, 2, Eigen::Dynamic>;

  Pixels() = default;
  explicit Pixels(std::size_t n) : p_(2, static_cast<Eigen::Index>(n)) {}
  template <class Derived>
  explicit Pixels(const Eigen::MatrixBase<Derived>& p) : p_(p) {}
  explicit Pixels(eigen_type&& p) noexcept : p_(std::move(p)) {}

  std::size_t size() const noexcept { return static_cast<std::size_t>(p_.cols()); }
  bool empty() const noexcept { return p_.cols() == 0; }
  const eigen_type& eigen() const noexcept { return p_; }
  eigen_type& eigen() noexcept { return p_; }
  Pixel<Scalar> operator[](std::size_t i) const {
    return Pixel<Scalar>(Eigen::Matrix<Scalar, 2, 1>(p_.col(static_cast<Eigen::Index>(i))));
  }
  /// The same pixels in another scalar type.
  template <class NewScalar>
  Pixels<NewScalar> cast() const {
    return Pixels<NewScalar>(typename Pixels<NewScalar>::eigen_type(p_.template cast<NewScalar>()));
  }

 private:
  eigen_type p_;
};

template <class S>
bool operator==(const Pixel<S>& a, const Pixel<S>& b) {
  return a.eigen() == b.eigen();
}
template <class S>
bool operator!=(const Pixel<S>& a, const Pixel<S>& b) {
  return !(a == b);
}
template <class S>
std::ostream& operator<<(std::ostream& os, const Pixel<S>& p) {
  return os << "Pixel(" << p.u() << ", " << p.v() << ")";
}
/// Exact equality of size and coordinates (NaN, the pixel of nothing, is unequal to itself).
template <class S>
bool operator==(const Pixels<S>& a, const Pixels<S>& b) {
  return a.size() == b.size() && a.eigen() == b.eigen();
}
template <class S>
bool operator!=(const Pixels<S>& a, const Pixels<S>& b) {
  return !(a == b);
}
template <class S>
std::ostream& operator<<(std::ostream& os, const Pixels<S>& p) {
  return os << "Pixels[" << p.size() << "]";
}

}  // namespace rtf
