// rtf/camera/detail/project_point.hpp: the pinhole projection of one point, the one formulation
// every projection call of a camera shares: Camera::project and project_with_jacobians
// evaluate it as written here, and every path of the batched kernel reproduces it bit for bit.
#pragma once

#include <Eigen/Core>

#include <cstddef>

#include "rtf/camera/detail/lane.hpp"
#include "rtf/camera/pixel.hpp"

namespace rtf::detail {

/// One row (p0, p1, p2, p3) of a 3x4 map applied to (x, y, z, 1), as ((p0 x + p3) + p1 y) + p2 z.
template <class Scalar>
inline Scalar apply_row(const Scalar* p, Scalar x, Scalar y, Scalar z) noexcept {
  return simd::madd(p[2], z, simd::madd(p[1], y, simd::madd(p[0], x, p[3])));
}

/// What projecting through a camera without lens distortion reads, once per call. K is split
/// as K = [1 0 cx; 0 1 cy; 0 0 1] K0 with K0 = [fx skew 0; 0 fy 0; 0 0 1]: `rows` holds
/// K0 [R | t] row-major (fx r0 + skew r1, fy r1 and r2, each with its entry of t), and the
/// principal point is added after the division, rounded once. Folded into the rows as well
/// (P = K [R | t]), its rounding in cx r2 + fx r0 would be multiplied by |X| / z for every
/// point X (see project_point for what that costs).
template <class Scalar>
struct PinholeRows {
  Scalar rows[12];
  Scalar cx, cy;
};

/// The rows for extrinsics [R | t] (3x4) and K = [fx skew cx; 0 fy cy; 0 0 1].
template <class Derived>
PinholeRows<typename Derived::Scalar> pinhole_rows(const Eigen::MatrixBase<Derived>& rt, typename Derived::Scalar fx,
                                                   typename Derived::Scalar fy, typename Derived::Scalar cx,
                                                   typename Derived::Scalar cy, typename Derived::Scalar skew) {
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 4, "rtf: [R | t] must be 3x4");
  PinholeRows<typename Derived::Scalar> m{};
  for (int c = 0; c < 4; ++c) {
    m.rows[c] = simd::madd(skew, rt(1, c), fx * rt(0, c));
    m.rows[4 + c] = fy * rt(1, c);
    m.rows[8 + c] = rt(2, c);
  }
  m.cx = cx;
  m.cy = cy;
  return m;
}

/// The pixel K (x, y, 1) of normalized image coordinates: u = fx x + (skew y + cx),
/// v = fy y + cy (Intrinsics::to_pixel, and the last step of a projection through a lens).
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

/// The projection of one world point (x, y, z) by a camera without lens distortion, the
/// reference every path of the batched kernel reproduces: a, b and z the rows of K0 [R | t]
/// applied to it (apply_row), one reciprocal of z, then u = a (1/z) + cx and v = b (1/z) + cy
/// by one multiply-add each. Where the pixel does not exist (pixel_exists) both coordinates
/// are no_pixel_coordinate. Returns whether it exists.
///
/// This is P = K [R | t] (Hartley & Zisserman 6.1) with the principal point kept out of the
/// rows. Pixel errors against a long-double reference, 4e5 points of 400 cameras, in units of
/// the ulp at 1000 px: mean 0.58, 99.9th percentile 5.5 (with FMA; 0.67 and 6.4 without);
/// the rows of P: 0.73 and 6.1 (0.81, 7.1); extrinsics, division and then all of K: 0.57 and
/// 5.3 (0.66, 6.2), for three more operations per point. Float and double alike.
template <class Scalar>
inline bool project_point(const PinholeRows<Scalar>& m, Scalar x, Scalar y, Scalar z, Scalar& u, Scalar& v) noexcept {
  const Scalar a = apply_row(m.rows, x, y, z);
  const Scalar b = apply_row(m.rows + 4, x, y, z);
  const Scalar inv_z = Scalar(1) / apply_row(m.rows + 8, x, y, z);
  const Scalar pu = simd::madd(a, inv_z, m.cx);
  const Scalar pv = simd::madd(b, inv_z, m.cy);
  const bool exists = pixel_exists(inv_z, pu, pv);
  u = exists ? pu : no_pixel_coordinate<Scalar>();
  v = exists ? pv : no_pixel_coordinate<Scalar>();
  return exists;
}

/// What projecting through a lens reads, once per call: [R | t] row-major, K's five numbers
/// and the lens model (RadialTangential, RationalThinPrism or Fisheye, its coefficients). The batched kernel's
/// input; its single-point form is project_through_lens with the model's distort, whose
/// operations the kernel repeats lane by lane.
template <class Scalar, class Lens>
struct LensRows {
  Scalar rt[12];
  Scalar fx, fy, cx, cy, skew;
  Lens lens;
};

/// What projecting with Jacobians reads, once per call: the camera's LensRows (with
/// NoDistortion for a camera without a lens, whose Jacobians need [R | t] and K apart) and,
/// without a lens, its PinholeRows, from which its pixel is computed as project_point does.
template <class Scalar, class Lens>
struct JacobianRows {
  LensRows<Scalar, Lens> camera;
  PinholeRows<Scalar> pinhole;
};

/// Where a batched projection with Jacobians writes, for points i = 0, 1, ...: any pointer may
/// be null (that output is not written). Per-point blocks (planes = 0): u and v at u[2 i] and
/// v[2 i] (v = u + 1: uv interleaved), and entry e (row-major) of J_pixel_point at point[6 i +
/// e], of J_pixel_pose at pose[12 i + e], of J_pixel_intrinsics at intrinsics[10 i + e].
/// Planes (planes = the stride between them): u[i], v[i], and entry e at [e * planes + i].
template <class Scalar>
struct JacobianOutputs {
  Scalar* u;
  Scalar* v;
  Scalar* point;
  Scalar* pose;
  Scalar* intrinsics;
  std::size_t planes;

  /// Where a Jacobian's entry e of point i lies, for blocks of `block` entries.
  static Scalar* entry(Scalar* base, std::size_t planes, std::size_t block, std::size_t i, std::size_t e) noexcept {
    return planes != 0 ? base + e * planes + i : base + block * i + e;
  }
  /// The outputs of the points from `begin` on.
  JacobianOutputs from(std::size_t begin) const noexcept {
    const auto shift = [&](Scalar* p, std::size_t block) { return p ? entry(p, planes, block, begin, 0) : p; };
    return {shift(u, 2), shift(v, 2), shift(point, 6), shift(pose, 12), shift(intrinsics, 10), planes};
  }
};

/// The steps of a projection through a lens, which its Jacobians reuse.
template <class Scalar>
struct LensProjection {
  Eigen::Matrix<Scalar, 3, 1> camera;      ///< X^c = [R | t] (x, y, z, 1)
  Scalar inv_z;                            ///< 1 / z^c
  Eigen::Matrix<Scalar, 2, 1> normalized;  ///< (x^c / z^c, y^c / z^c)
  Eigen::Matrix<Scalar, 2, 1> distorted;   ///< the lens model's image of `normalized`
  Scalar u, v;                             ///< the pixel, both no_pixel_coordinate where it does not exist
  bool exists;
};

/// The projection of one world point through a lens: X^c = [R | t] (x, y, z, 1) row by row
/// (apply_row on `rt`, row-major 3x4), one reciprocal of z^c, the normalized point
/// (x^c / z^c, y^c / z^c) by two products, `distort` (the lens model), then K
/// (normalized_to_pixel). The pixel exists as for project_point. The model needs the
/// normalized point, so K cannot be folded into the rows here: a lens model with zero
/// coefficients gives the pinhole's pixel to rounding, not bit for bit.
template <class Scalar, class Distort>
LensProjection<Scalar> project_through_lens(const Scalar* rt, Scalar fx, Scalar fy, Scalar cx, Scalar cy, Scalar skew,
                                            const Distort& distort, Scalar x, Scalar y, Scalar z) {
  const Scalar none = no_pixel_coordinate<Scalar>();
  LensProjection<Scalar> p{
      {none, none, apply_row(rt + 8, x, y, z)}, none, {none, none}, {none, none}, none, none, false};
  // Behind the camera pixel_exists fails whatever u and v are: skip the lens model.
  if (p.camera.z() > Scalar(0)) {
    p.camera.x() = apply_row(rt, x, y, z);
    p.camera.y() = apply_row(rt + 4, x, y, z);
    p.inv_z = Scalar(1) / p.camera.z();
    p.normalized = Eigen::Matrix<Scalar, 2, 1>(p.camera.x() * p.inv_z, p.camera.y() * p.inv_z);
    p.distorted = distort(p.normalized);
    normalized_to_pixel(fx, fy, cx, cy, skew, p.distorted.x(), p.distorted.y(), p.u, p.v);
  }
  p.exists = pixel_exists(p.inv_z, p.u, p.v);
  if (!p.exists) p.u = p.v = none;
  return p;
}

}  // namespace rtf::detail
