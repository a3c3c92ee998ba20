// rtf/camera/detail/project_point.hpp: the pinhole projection of one point, the one formulation
// every projection call shares: Camera::project and project_with_jacobians evaluate it as
// written here, and every path of the batched kernel reproduces it bit for bit.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

#include "rtf/camera/pixel.hpp"

// a * b + c rounded once, in every path of the kernel (the scalar one with std::fma), when
// the baseline has fused multiply-add; otherwise rounded twice, again in every path.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
#define RTF_SIMD_FMA 1
#endif

namespace rtf::detail {
namespace simd {

/// a * b + c for one scalar, rounded once exactly where the vector paths fuse it.
template <class Scalar>
inline Scalar madd(Scalar a, Scalar b, Scalar c) noexcept {
#if defined(RTF_SIMD_FMA)
  if constexpr (std::is_floating_point_v<Scalar>) return std::fma(a, b, c);
#endif
  return a * b + c;
}

}  // namespace simd

/// What projecting through one camera reads, once per call: the extrinsics [R | t]
/// (Transform<Cam, World>, row-major) and K's five entries.
template <class Scalar>
struct PinholeParameters {
  Scalar rt[12];
  Scalar fx, fy, cx, cy, skew;
};

/// The parameters of extrinsics [R | t] (3x4) and K = [fx skew cx; 0 fy cy; 0 0 1].
template <class Derived>
PinholeParameters<typename Derived::Scalar> pinhole_parameters(const Eigen::MatrixBase<Derived>& rt,
                                                               typename Derived::Scalar fx, typename Derived::Scalar fy,
                                                               typename Derived::Scalar cx, typename Derived::Scalar cy,
                                                               typename Derived::Scalar skew) {
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 4, "rtf: [R | t] must be 3x4");
  PinholeParameters<typename Derived::Scalar> m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m.rt[4 * r + c] = rt(r, c);
  m.fx = fx;
  m.fy = fy;
  m.cx = cx;
  m.cy = cy;
  m.skew = skew;
  return m;
}

/// Row `row` of the camera-frame point X^c = R X + t, as ((r0 x + t) + r1 y) + r2 z.
template <class Scalar>
inline Scalar camera_coordinate(const PinholeParameters<Scalar>& m, int row, Scalar x, Scalar y, Scalar z) noexcept {
  const Scalar* r = m.rt + 4 * row;
  return simd::madd(r[2], z, simd::madd(r[1], y, simd::madd(r[0], x, r[3])));
}

/// The pixel K (x, y, 1) of normalized image coordinates: u = fx x + (skew y + cx),
/// v = fy y + cy (Intrinsics::to_pixel).
template <class Scalar>
inline void normalized_to_pixel(Scalar fx, Scalar fy, Scalar cx, Scalar cy, Scalar skew, Scalar x, Scalar y, Scalar& u,
                                Scalar& v) noexcept {
  u = simd::madd(fx, x, simd::madd(skew, y, cx));
  v = simd::madd(fy, y, cy);
}

/// Whether the pixel (u, v) of a point at camera-frame depth z, inv_z = 1 / z, exists: z
/// positive and finite, u and v finite, tested in one comparison. v * 0 + u * 0 (one product
/// and one multiply-add, both exact) is +-0 for finite u, v and NaN otherwise, and
/// "(that) < inv_z" is false for NaN, for z < 0 (behind the camera), for z = +inf (where
/// 1 / z = 0, and X^c / z^c would be a finite pixel of a point at no finite depth) and for a
/// NaN z. At z = +0 (on the camera's plane) 1 / z = +inf, but then u and v are not finite.
/// Needs IEEE arithmetic: -ffast-math folds u * 0 to 0.
template <class Scalar>
inline bool pixel_exists(Scalar inv_z, Scalar u, Scalar v) noexcept {
  return simd::madd(v, Scalar(0), u * Scalar(0)) < inv_z;
}

/// The projection of one world point (x, y, z) by a camera with lens model `distort` (a
/// function of the normalized image point; the identity without distortion):
///   X^c = R X + t (camera_coordinate), one reciprocal of z^c, the normalized point
///   (x^c / z^c, y^c / z^c) by two products, distorted, then K (normalized_to_pixel).
/// Where the pixel does not exist (pixel_exists) both coordinates are
/// no_pixel_coordinate. Returns whether it exists.
///
/// This is the projection of Hartley & Zisserman 6.1 evaluated as extrinsics, division, K
/// rather than as the rows of P = K [R | t]: with the same one division per point, it is the
/// more accurate of the two (pixel errors against a long-double reference, 4e5 points of 400
/// cameras, in units of the ulp at 1000 px: mean 0.57 and 99.9th percentile 5.3, against
/// 0.73 and 6.1, in float and in double, with or without FMA).
template <class Scalar, class Distort>
inline bool project_point(const PinholeParameters<Scalar>& m, const Distort& distort, Scalar x, Scalar y, Scalar z,
                          Scalar& u, Scalar& v) {
  const Scalar zc = camera_coordinate(m, 2, x, y, z);
  Scalar pu = no_pixel_coordinate<Scalar>();
  Scalar pv = pu;
  Scalar inv_z = pu;
  // Behind the camera pixel_exists fails whatever u and v are: skip the lens model.
  if (zc > Scalar(0)) {
    inv_z = Scalar(1) / zc;
    const Eigen::Matrix<Scalar, 2, 1> normalized(camera_coordinate(m, 0, x, y, z) * inv_z,
                                                 camera_coordinate(m, 1, x, y, z) * inv_z);
    const Eigen::Matrix<Scalar, 2, 1> d = distort(normalized);
    normalized_to_pixel(m.fx, m.fy, m.cx, m.cy, m.skew, d.x(), d.y(), pu, pv);
  }
  const bool exists = pixel_exists(inv_z, pu, pv);
  u = exists ? pu : no_pixel_coordinate<Scalar>();
  v = exists ? pv : no_pixel_coordinate<Scalar>();
  return exists;
}

/// The same without lens distortion: the reference the batched kernel reproduces.
template <class Scalar>
inline bool project_point(const PinholeParameters<Scalar>& m, Scalar x, Scalar y, Scalar z, Scalar& u,
                          Scalar& v) noexcept {
  return project_point(
      m, [](const Eigen::Matrix<Scalar, 2, 1>& normalized) { return normalized; }, x, y, z, u, v);
}

}  // namespace rtf::detail
