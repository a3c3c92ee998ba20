// rtf/camera/detail/lens_formulas.hpp: the lens models' formulas, written once against a lane
// interface L (set1 of a small integer, mul, madd: rtf/camera/detail/lane.hpp's ScalarLane for
// one point, a vec of rtf/camera/detail/simd.hpp for several), so that the single-point and
// the batched projections through a lens evaluate the same operations in the same order and
// give the same bits.
//
// No include guard, and no includes: it is included inside a namespace, with
// RTF_DETAIL_LENS_FORMULAS defined, once by rtf/camera/distortion.hpp (rtf::detail, for one
// point, after rtf/detail/literal.hpp) and once per instruction set by the kernel's tiles
// (project_kernel_tiles.hpp), inside that set's target region, so that each copy is compiled
// for the vectors it takes. Included any other way it is empty.
#if defined(RTF_DETAIL_LENS_FORMULAS)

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

/// atan(x) for x >= 0, +inf or NaN, in the lanes: Moshier's algorithm (Cephes Math Library,
/// atan.c): the argument reduced to [0, 0.66] by atan(x) = pi/2 + atan(-1/x) above tan(3 pi/8)
/// and pi/4 + atan((x - 1)/(x + 1)) above 0.66, then x + x z P(z)/Q(z) with z = x^2 and the
/// minimax rational function of degrees 4/5, and the low bits of pi/2 (or pi/4) added last.
/// Within 1 ulp of the correctly rounded atan in double and in float (the coefficients
/// rounded to float), measured over 2^-40 .. 2^41 and at the switches by
/// tests/unit/distortion.cpp. Every lane computes every branch and selects, so that one point
/// and a vector of points give the same bits.
template <class L, class S, class T>
inline T atan_of_nonnegative(T x) noexcept {
  const T one = L::set1(S(1));
  const auto big = L::less(L::set1(literal<S>(2.41421356237309504880168872420969808L)), x);
  const auto mid = L::less(L::set1(literal<S>(0.66L)), x);
  const T minus_one = L::set1(S(-1));
  const T num = L::select(big, minus_one, L::select(mid, L::madd(x, one, minus_one), x));
  const T den = L::select(big, x, L::select(mid, L::madd(x, one, one), one));
  const T a = L::div(num, den);
  const T z = L::mul(a, a);
  const T p = L::madd(L::madd(L::madd(L::madd(L::set1(literal<S>(-8.750608600031904122785e-1L)), z,
                                              L::set1(literal<S>(-1.615753718733365076637e1L))),
                                      z, L::set1(literal<S>(-7.500855792314704667340e1L))),
                              z, L::set1(literal<S>(-1.228866684490136173410e2L))),
                      z, L::set1(literal<S>(-6.485021904942025371773e1L)));
  const T q = L::madd(L::madd(L::madd(L::madd(L::madd(z, one, L::set1(literal<S>(2.485846490142306297962e1L))), z,
                                              L::set1(literal<S>(1.650270098316988542046e2L))),
                                      z, L::set1(literal<S>(4.328810604912902668951e2L))),
                              z, L::set1(literal<S>(4.853903996359136964868e2L))),
                      z, L::set1(literal<S>(1.945506571482613964425e2L)));
  const T reduced = L::madd(a, L::div(L::mul(z, p), q), a);
  const T zero = L::set1(S(0));
  const T base = L::select(big, L::set1(literal<S>(1.57079632679489661923132169163975144L)),
                           L::select(mid, L::set1(literal<S>(0.785398163397448309615660845819875721L)), zero));
  const T low_bits = L::select(big, L::set1(literal<S>(6.123233995736765886130e-17L)),
                               L::select(mid, L::set1(literal<S>(3.061616997868382943065e-17L)), zero));
  return L::madd(base, one, L::madd(reduced, one, low_bits));
}

/// OpenCV's equidistant fisheye model of (x, y): r^2 = y y + x x, r = sqrt(r^2), theta =
/// atan(r) (atan_of_nonnegative), theta_d = theta (1 + t (k1 + t (k2 + t (k3 + t k4)))) with
/// t = theta^2, and (x', y') = s (x, y) with s = theta_d / r, or s = 1 + (k1 - 1/3) r^2 (its
/// series, from r^2 itself) where r < 1e-8.
template <class L, class S, class T>
inline void fisheye_distort(T k1, T k2, T k3, T k4, T x, T y, T& xd, T& yd) noexcept {
  const T one = L::set1(S(1));
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T r = L::sqrt(r2);
  const T theta = atan_of_nonnegative<L, S>(r);
  const T t = L::mul(theta, theta);
  const T theta_d = L::mul(theta, L::madd(t, L::madd(t, L::madd(t, L::madd(t, k4, k3), k2), k1), one));
  const T near_axis = L::madd(L::madd(k1, one, L::set1(literal<S>(-1.0L / 3.0L))), r2, one);
  const T s = L::select(L::less(r, L::set1(literal<S>(1e-8L))), near_axis, L::div(theta_d, r));
  xd = L::mul(s, x);
  yd = L::mul(s, y);
}

#endif  // RTF_DETAIL_LENS_FORMULAS
