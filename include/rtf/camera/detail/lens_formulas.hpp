// rtf/camera/detail/lens_formulas.hpp: the lens models' formulas, written once against a lane
// interface L (set1 of a small integer, mul, madd: rtf/camera/detail/lane.hpp's ScalarLane for
// one point, a vec of rtf/camera/detail/simd.hpp for several), so that the single-point and
// the batched projections through a lens evaluate the same operations in the same order and
// give the same bits.
//
// No include guard, and no includes: it is included inside a namespace, once by
// rtf/camera/distortion.hpp (rtf::detail, for one point) and once per instruction set by the
// kernel's tiles (project_kernel_tiles.hpp), inside that set's target region, so that each
// copy is compiled for the vectors it takes.

/// OpenCV's radial-tangential model of (x, y): r^2 = y y + x x, radial = 1 + r^2 (k1 + r^2
/// (k2 + r^2 k3)) by Horner's rule, then x' = x radial + (p1 (2 x y) + p2 (2 x x + r^2)) and
/// y' = y radial + (p2 (2 x y) + p1 (2 y y + r^2)), each "a b + c" one madd (rounded once
/// where the build fuses multiply-add).
template <class L, class T>
inline void radial_tangential_distort(T k1, T k2, T p1, T p2, T k3, T x, T y, T& xd, T& yd) noexcept {
  const T two = L::set1(2);
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T radial = L::madd(r2, L::madd(r2, L::madd(r2, k3, k2), k1), L::set1(1));
  const T two_x = L::mul(two, x);
  const T two_y = L::mul(two, y);
  const T two_xy = L::mul(two_x, y);
  xd = L::madd(x, radial, L::madd(p1, two_xy, L::mul(p2, L::madd(two_x, x, r2))));
  yd = L::madd(y, radial, L::madd(p2, two_xy, L::mul(p1, L::madd(two_y, y, r2))));
}
