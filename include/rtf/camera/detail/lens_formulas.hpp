// rtf/camera/detail/lens_formulas.hpp: the lens models' formulas, written once against a lane
// interface L (set1 of a small integer, mul, madd, add: rtf/camera/detail/lane.hpp's ScalarLane
// for one point, a vec of rtf/camera/detail/simd.hpp or a group of them for several), so that
// the single-point and the batched projections through a lens evaluate the same operations in
// the same order and give the same bits. Each is forced inline: on a group of four vectors they
// outgrow g++'s inlining limits, and called out of line their vectors would pass through memory.
//
// No include guard, and no includes: it is included inside a namespace, with
// RTF_DETAIL_LENS_FORMULAS defined, once by rtf/camera/distortion.hpp (rtf::detail, for one
// point, after rtf/detail/literal.hpp and rtf/detail/attributes.hpp) and once per instruction
// set by the kernel's tiles (project_kernel_tiles.hpp), inside that set's target region, so
// that each copy is compiled for the vectors it takes. Included any other way it is empty.
#if defined(RTF_DETAIL_LENS_FORMULAS)

/// OpenCV's radial-tangential model of (x, y): r^2 = y y + x x, radial = 1 + r^2 (k1 + r^2
/// (k2 + r^2 k3)) by Horner's rule, and OpenCV's x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2),
/// y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y grouped around the factor the two share: with
/// c = radial + (2 p1 y + 2 p2 x), x' = x c + p2 r^2 and y' = y c + p1 r^2 (one sum c for both
/// coordinates and the products by 2 on the coefficients: fourteen operations, three of them
/// additions, where OpenCV's grouping takes sixteen products and multiply-adds). Each "a b + c"
/// is one madd, rounded once where the build fuses multiply-add.
template <class L, class T>
RTF_ALWAYS_INLINE void radial_tangential_distort(T k1, T k2, T p1, T p2, T k3, T x, T y, T& xd, T& yd) noexcept {
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T radial = L::madd(r2, L::madd(r2, L::madd(r2, k3, k2), k1), L::set1(1));
  const T tangential = L::madd(L::add(p1, p1), y, L::mul(L::add(p2, p2), x));
  const T rest_x = L::mul(p2, r2);
  const T rest_y = L::mul(p1, r2);
  const T shared = L::add(radial, tangential);
  xd = L::madd(x, shared, rest_x);
  yd = L::madd(y, shared, rest_y);
}

/// d distort / d (x, y) of the radial-tangential model, row-major into j (j[1] = j[2]): with
/// radial' = d radial / d r^2 = k1 + r^2 (2 k2 + 3 k3 r^2),
///     j00 = radial + 2 x^2 radial' + 2 p1 y + 6 p2 x,   j01 = j10 = 2 x y radial' + 2 p1 x + 2 p2 y,
///     j11 = radial + 2 y^2 radial' + 6 p1 y + 2 p2 x,
/// each sum accumulated onto radial (or onto the product p2 2y) by multiply-adds.
template <class L, class T>
RTF_ALWAYS_INLINE void radial_tangential_jacobian(T k1, T k2, T p1, T p2, T k3, T x, T y, T* j) noexcept {
  const T two = L::set1(2);
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T radial = L::madd(r2, L::madd(r2, L::madd(r2, k3, k2), k1), L::set1(1));
  const T d_radial = L::madd(r2, L::madd(L::mul(L::set1(3), k3), r2, L::mul(two, k2)), k1);
  const T two_x = L::mul(two, x);
  const T two_y = L::mul(two, y);
  j[0] = L::madd(L::mul(two_x, x), d_radial, L::madd(p1, two_y, L::madd(p2, L::mul(L::set1(6), x), radial)));
  j[1] = L::madd(L::mul(two_x, y), d_radial, L::madd(p1, two_x, L::mul(p2, two_y)));
  j[2] = j[1];
  j[3] = L::madd(L::mul(two_y, y), d_radial, L::madd(p1, L::mul(L::set1(6), y), L::madd(p2, two_x, radial)));
}

/// OpenCV's rational model with thin prism terms (cv::projectPoints with 8 or 12 distCoeffs)
/// of (x, y): r^2 as above, radial = (1 + r^2 (k1 + r^2 (k2 + r^2 k3))) / (1 + r^2 (k4 + r^2 (k5
/// + r^2 k6))), prism_x = r^2 (s1 + r^2 s2), prism_y = r^2 (s3 + r^2 s4), then, regrouped as the
/// radial-tangential model is, x' = x c + (p2 r^2 + prism_x) and y' = y c + (p1 r^2 + prism_y)
/// with c = radial + (2 p1 y + 2 p2 x). With k4..k6 and s1..s4 zero the denominator is exactly
/// 1 and the prism terms exactly 0: the bits of radial_tangential_distort.
template <class L, class T>
RTF_ALWAYS_INLINE void rational_thin_prism_distort(const T* c, T x, T y, T& xd, T& yd) noexcept {
  // c: k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4, OpenCV's order.
  const T one = L::set1(1);
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T numerator = L::madd(r2, L::madd(r2, L::madd(r2, c[4], c[1]), c[0]), one);
  const T denominator = L::madd(r2, L::madd(r2, L::madd(r2, c[7], c[6]), c[5]), one);
  const T radial = L::div(numerator, denominator);
  const T prism_x = L::mul(r2, L::madd(r2, c[9], c[8]));
  const T prism_y = L::mul(r2, L::madd(r2, c[11], c[10]));
  const T tangential = L::madd(L::add(c[2], c[2]), y, L::mul(L::add(c[3], c[3]), x));
  const T rest_x = L::madd(c[3], r2, prism_x);
  const T rest_y = L::madd(c[2], r2, prism_y);
  const T shared = L::add(radial, tangential);
  xd = L::madd(x, shared, rest_x);
  yd = L::madd(y, shared, rest_y);
}

/// d distort / d (x, y) of the rational thin-prism model, row-major into j: with N and D the
/// radial numerator and denominator, radial' = d radial / d r^2 = (N' - radial D') / D,
/// N' = k1 + r^2 (2 k2 + 3 k3 r^2), D' = k4 + r^2 (2 k5 + 3 k6 r^2), and the prisms'
/// d prism_x / d r^2 = s1 + 2 s2 r^2 (and s3, s4 for y):
///     j00 = radial + 2 x^2 radial' + 2 p1 y + 6 p2 x + 2 x prism_x',
///     j01 = 2 x y radial' + 2 p1 x + 2 p2 y + 2 y prism_x',
///     j10 = 2 x y radial' + 2 p1 x + 2 p2 y + 2 x prism_y',
///     j11 = radial + 2 y^2 radial' + 6 p1 y + 2 p2 x + 2 y prism_y'.
template <class L, class T>
RTF_ALWAYS_INLINE void rational_thin_prism_jacobian(const T* c, T x, T y, T* j) noexcept {
  const T two = L::set1(2);
  const T three = L::set1(3);
  const T one = L::set1(1);
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T numerator = L::madd(r2, L::madd(r2, L::madd(r2, c[4], c[1]), c[0]), one);
  const T denominator = L::madd(r2, L::madd(r2, L::madd(r2, c[7], c[6]), c[5]), one);
  const T radial = L::div(numerator, denominator);
  const T d_numerator = L::madd(r2, L::madd(L::mul(three, c[4]), r2, L::mul(two, c[1])), c[0]);
  const T d_denominator = L::madd(r2, L::madd(L::mul(three, c[7]), r2, L::mul(two, c[6])), c[5]);
  const T d_radial = L::div(L::madd(L::mul(L::set1(-1), radial), d_denominator, d_numerator), denominator);
  const T d_prism_x = L::madd(L::mul(two, c[9]), r2, c[8]);
  const T d_prism_y = L::madd(L::mul(two, c[11]), r2, c[10]);
  const T two_x = L::mul(two, x);
  const T two_y = L::mul(two, y);
  const T cross = L::madd(L::mul(two_x, y), d_radial, L::madd(c[2], two_x, L::mul(c[3], two_y)));
  j[0] = L::madd(L::mul(two_x, x), d_radial,
                 L::madd(c[2], two_y, L::madd(c[3], L::mul(L::set1(6), x), L::madd(two_x, d_prism_x, radial))));
  j[1] = L::madd(two_y, d_prism_x, cross);
  j[2] = L::madd(two_x, d_prism_y, cross);
  j[3] = L::madd(L::mul(two_y, y), d_radial,
                 L::madd(c[2], L::mul(L::set1(6), y), L::madd(c[3], two_x, L::madd(two_y, d_prism_y, radial))));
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
RTF_ALWAYS_INLINE T atan_of_nonnegative(T x) noexcept {
  const T one = L::set1(S(1));
  const auto big = L::less(L::set1(literal<S>(2.41421356237309504880168872420969808L)), x);
  const auto mid = L::less(L::set1(literal<S>(0.66L)), x);
  const T minus_one = L::set1(S(-1));
  const T num = L::select(big, minus_one, L::select(mid, L::add(x, minus_one), x));
  const T den = L::select(big, x, L::select(mid, L::add(x, one), one));
  const T a = L::div(num, den);
  const T z = L::mul(a, a);
  const T p = L::madd(L::madd(L::madd(L::madd(L::set1(literal<S>(-8.750608600031904122785e-1L)), z,
                                              L::set1(literal<S>(-1.615753718733365076637e1L))),
                                      z, L::set1(literal<S>(-7.500855792314704667340e1L))),
                              z, L::set1(literal<S>(-1.228866684490136173410e2L))),
                      z, L::set1(literal<S>(-6.485021904942025371773e1L)));
  const T q = L::madd(L::madd(L::madd(L::madd(L::add(z, L::set1(literal<S>(2.485846490142306297962e1L))), z,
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
  return L::add(base, L::add(reduced, low_bits));
}

/// The wide-angle models of a projection through the unit sphere (rtf/camera/wide_angle.hpp)
/// scale the normalized point n = (x/z, y/z) by a factor s(r^2) of r^2 = |n|^2 alone, n' = s n;
/// d n' / d n = s I + 2 s' n n^T with s' = ds / dr^2, row-major into j.
template <class L, class T>
RTF_ALWAYS_INLINE void scaled_lens_jacobian(T s, T ds, T x, T y, T* j) noexcept {
  const T two_ds = L::mul(L::set1(2), ds);
  const T off_diagonal = L::mul(L::mul(two_ds, x), y);
  j[0] = L::madd(L::mul(two_ds, x), x, s);
  j[1] = off_diagonal;
  j[2] = off_diagonal;
  j[3] = L::madd(L::mul(two_ds, y), y, s);
}

/// The factor s(r^2) of a wide-angle model in the scalar S, its formula named by a tag of rtf/camera/
/// distortion.hpp (a template argument, not a function argument, so that no copy of these
/// formulas in another namespace is found beside this one):
/// - Mei and Rives' unified model (ICRA 2007), xi = c[0]: the point X on the unit sphere seen
///   from (0, 0, -xi), m = (x, y) / (z + xi |X|); in n, with rho = sqrt(1 + r^2),
///   s = 1 / (1 + xi rho).
/// - Khomutenko, Garcia and Martinet's enhanced unified model (RA-L 2016), alpha = c[0], beta =
///   c[1]: m = (x, y) / (alpha d + (1 - alpha) z), d = sqrt(beta (x^2 + y^2) + z^2); in n, with
///   q = sqrt(1 + beta r^2), s = 1 / (alpha q + (1 - alpha)).
/// - Usenko, Demmel and Cremers' double sphere model (3DV 2018), xi = c[0], alpha = c[1]:
///   m = (x, y) / (alpha d2 + (1 - alpha) (xi d1 + z)), d1 = |X|, d2 = |(x, y, xi d1 + z)|; in n,
///   with rho1 = sqrt(1 + r^2), w = xi rho1 + 1 and rho2 = sqrt(r^2 + w^2),
///   s = 1 / (alpha rho2 + (1 - alpha) w).
/// - Devernay and Faugeras' field-of-view model (MVA 2001, eq. 13), a = c[0] = 2 tan(omega / 2)
///   and g = c[1] = a / omega: r_d = atan(a r) / omega with r = |n|, so with u = a r,
///   s = g atan(u) / u (atan_of_nonnegative), or g where u < 1e-8 (on the axis; there
///   atan(u) / u = 1 - u^2 / 3 + ... is 1 after rounding, in double and in float).
/// (1 - a is a * -1 + 1: one rounding, as the lanes have no subtraction.)
template <class Formula, class L, class S, class T>
RTF_ALWAYS_INLINE T scaled_lens_factor(const T* c, T r2) noexcept {
  const T one = L::set1(1);
  if constexpr (std::is_same_v<Formula, field_of_view_formula>) {
    const T u = L::mul(c[0], L::sqrt(r2));
    return L::select(L::less(u, L::set1(literal<S>(1e-8L))), c[1],
                     L::div(L::mul(c[1], atan_of_nonnegative<L, S>(u)), u));
  } else if constexpr (std::is_same_v<Formula, unified_formula>) {
    return L::div(one, L::madd(c[0], L::sqrt(L::add(r2, one)), one));
  } else if constexpr (std::is_same_v<Formula, extended_unified_formula>) {
    const T q = L::sqrt(L::madd(c[1], r2, one));
    return L::div(one, L::madd(c[0], q, L::madd(c[0], L::set1(-1), one)));
  } else {
    static_assert(std::is_same_v<Formula, double_sphere_formula>, "rtf: a wide-angle lens formula");
    const T w = L::madd(c[0], L::sqrt(L::add(r2, one)), one);
    const T rho2 = L::sqrt(L::madd(w, w, r2));
    return L::div(one, L::madd(c[1], rho2, L::mul(L::madd(c[1], L::set1(-1), one), w)));
  }
}

/// s' = ds / dr^2 of the wide-angle model's factor s (scaled_lens_factor):
/// - unified: s' = -xi s^2 / (2 rho);
/// - enhanced unified: s' = -alpha beta s^2 / (2 q);
/// - double sphere: s' = -s^2 (alpha rho2' + (1 - alpha) w'), with w' = xi / (2 rho1) and
///   rho2' = (1 + 2 w w') / (2 rho2);
/// - field of view: s' = (g / (1 + u^2) - s) / (2 r^2), and its limit -g a^2 / 3 where u < 1e-8
///   (the difference cancels as u -> 0, but J = s I + 2 s' n n^T multiplies it by r^2).
template <class Formula, class L, class S, class T>
RTF_ALWAYS_INLINE T scaled_lens_factor_derivative(const T* c, T r2, T s) noexcept {
  const T one = L::set1(1);
  const T two = L::set1(2);
  const T minus_s2 = L::mul(L::set1(-1), L::mul(s, s));
  if constexpr (std::is_same_v<Formula, field_of_view_formula>) {
    const T a2 = L::mul(c[0], c[0]);
    const T u = L::mul(c[0], L::sqrt(r2));
    const T slope = L::madd(s, L::set1(-1), L::div(c[1], L::madd(a2, r2, one)));
    return L::select(L::less(u, L::set1(literal<S>(1e-8L))),
                     L::mul(L::mul(c[1], a2), L::set1(literal<S>(-1.0L / 3.0L))), L::div(slope, L::mul(two, r2)));
  } else if constexpr (std::is_same_v<Formula, unified_formula>) {
    const T rho = L::sqrt(L::add(r2, one));
    return L::div(L::mul(minus_s2, c[0]), L::mul(two, rho));
  } else if constexpr (std::is_same_v<Formula, extended_unified_formula>) {
    const T q = L::sqrt(L::madd(c[1], r2, one));
    return L::div(L::mul(minus_s2, L::mul(c[0], c[1])), L::mul(two, q));
  } else {
    static_assert(std::is_same_v<Formula, double_sphere_formula>, "rtf: a wide-angle lens formula");
    const T rho1 = L::sqrt(L::add(r2, one));
    const T w = L::madd(c[0], rho1, one);
    const T rho2 = L::sqrt(L::madd(w, w, r2));
    const T d_w = L::div(c[0], L::mul(two, rho1));
    const T d_rho2 = L::div(L::madd(L::mul(two, w), d_w, one), L::mul(two, rho2));
    return L::mul(minus_s2, L::madd(c[1], d_rho2, L::mul(L::madd(c[1], L::set1(-1), one), d_w)));
  }
}

/// The steps of OpenCV's equidistant fisheye model at (x, y) that its image and its Jacobian
/// share: r^2 = y y + x x, r = sqrt(r^2), theta = atan(r) (atan_of_nonnegative), t = theta^2,
/// and the scale s = theta_d / r with theta_d = theta (1 + t (k1 + t (k2 + t (k3 + t k4)))), or
/// s = 1 + (k1 - 1/3) r^2 (its series, from r^2 itself) where r < 1e-8 (on_axis).
template <class T, class Mask>
struct FisheyeSteps {
  T r2, t, s;
  Mask on_axis;
};
template <class L, class S, class T>
RTF_ALWAYS_INLINE auto fisheye_steps(T k1, T k2, T k3, T k4, T x, T y) noexcept {
  const T one = L::set1(S(1));
  const T r2 = L::madd(y, y, L::mul(x, x));
  const T r = L::sqrt(r2);
  const T theta = atan_of_nonnegative<L, S>(r);
  const T t = L::mul(theta, theta);
  const T theta_d = L::mul(theta, L::madd(t, L::madd(t, L::madd(t, L::madd(t, k4, k3), k2), k1), one));
  const T near_axis = L::madd(L::add(k1, L::set1(literal<S>(-1.0L / 3.0L))), r2, one);
  const auto on_axis = L::less(r, L::set1(literal<S>(1e-8L)));
  const T s = L::select(on_axis, near_axis, L::div(theta_d, r));
  return FisheyeSteps<T, decltype(on_axis)>{r2, t, s, on_axis};
}

/// OpenCV's equidistant fisheye model of (x, y): (x', y') = s (x, y) with s of fisheye_steps.
template <class L, class S, class T>
RTF_ALWAYS_INLINE void fisheye_distort(T k1, T k2, T k3, T k4, T x, T y, T& xd, T& yd) noexcept {
  const T s = fisheye_steps<L, S>(k1, k2, k3, k4, x, y).s;
  xd = L::mul(s, x);
  yd = L::mul(s, y);
}

/// d distort / d (x, y) of the fisheye model at (x, y), row-major into j, from its steps: with
/// theta_d' = d theta_d / d theta = 1 + t (3 k1 + t (5 k2 + t (7 k3 + t 9 k4))) and d theta / d r
/// = 1 / (1 + r^2), J = s I + c (x, y)^T (x, y) with c = (ds/dr) / r = (theta_d' / (1 + r^2) -
/// s) / r^2, computed as (theta_d' - s (1 + r^2)) / ((1 + r^2) r^2), one division; on the axis
/// (r < 1e-8) J = s I (c p p^T is below s's rounding there).
template <class L, class S, class T, class Mask>
RTF_ALWAYS_INLINE void fisheye_jacobian(T k1, T k2, T k3, T k4, T x, T y, const FisheyeSteps<T, Mask>& steps,
                                        T* j) noexcept {
  const T one = L::set1(S(1));
  const T t = steps.t;
  const T d_theta_d =
      L::madd(t,
              L::madd(t, L::madd(t, L::madd(t, L::mul(L::set1(9), k4), L::mul(L::set1(7), k3)), L::mul(L::set1(5), k2)),
                      L::mul(L::set1(3), k1)),
              one);
  const T one_plus_r2 = L::add(steps.r2, one);
  const T slope = L::madd(L::mul(steps.s, L::set1(-1)), one_plus_r2, d_theta_d);
  const T c = L::select(steps.on_axis, L::set1(S(0)), L::div(slope, L::mul(one_plus_r2, steps.r2)));
  j[0] = L::madd(L::mul(c, x), x, steps.s);
  j[1] = L::mul(L::mul(c, x), y);
  j[2] = j[1];
  j[3] = L::madd(L::mul(c, y), y, steps.s);
}

/// The Jacobians of a pixel by the chain rule (Hartley & Zisserman 6.1; Barfoot 7.1.2 for the
/// pose), from the steps of its projection: X^c = (xc, yc, zc), inv_z = 1 / zc, the normalized
/// point (nx, ny), and with a lens its Jacobian d (row-major 2x2; WithLens false: d = I, not
/// read). With A = [fx skew; 0 fy] d, the 2x3 g = d pixel / d X^c = A [inv_z 0 -nx inv_z; 0
/// inv_z -ny inv_z]; then J_pixel_point = g R (R row-major in rt, the rows of [R | t]) and
/// J_pixel_pose = [g, g (-[X^c]x)] for the left perturbation exp(delta) [R | t], whose rows are
/// (g_r, X^c x g_r). Row-major, into point[6] and pose[12].
template <bool WithLens, class L, class T>
RTF_ALWAYS_INLINE void projection_jacobians(const T* rt, T fx, T fy, T skew, T xc, T yc, T zc, T inv_z, T nx, T ny,
                                            const T* d, T* point, T* pose) noexcept {
  const T minus_one = L::set1(-1);
  T a[4];
  if constexpr (WithLens) {
    a[0] = L::madd(fx, d[0], L::mul(skew, d[2]));
    a[1] = L::madd(fx, d[1], L::mul(skew, d[3]));
    a[2] = L::mul(fy, d[2]);
    a[3] = L::mul(fy, d[3]);
  }
  const T minus_inv_z = L::mul(inv_z, minus_one);
  const T qx = L::mul(nx, minus_inv_z);
  const T qy = L::mul(ny, minus_inv_z);
  const T minus_x = L::mul(xc, minus_one);
  const T minus_y = L::mul(yc, minus_one);
  const T minus_z = L::mul(zc, minus_one);
  for (int r = 0; r < 2; ++r) {
    T g0, g1, g2;
    if constexpr (WithLens) {
      g0 = L::mul(a[2 * r], inv_z);
      g1 = L::mul(a[2 * r + 1], inv_z);
      g2 = L::madd(a[2 * r + 1], qy, L::mul(a[2 * r], qx));
    } else if (r == 0) {
      g0 = L::mul(fx, inv_z);
      g1 = L::mul(skew, inv_z);
      g2 = L::madd(skew, qy, L::mul(fx, qx));
    } else {
      g0 = L::set1(0);
      g1 = L::mul(fy, inv_z);
      g2 = L::mul(fy, qy);
    }
    for (int c = 0; c < 3; ++c) point[3 * r + c] = L::madd(g2, rt[8 + c], L::madd(g1, rt[4 + c], L::mul(g0, rt[c])));
    pose[6 * r] = g0;
    pose[6 * r + 1] = g1;
    pose[6 * r + 2] = g2;
    pose[6 * r + 3] = L::madd(yc, g2, L::mul(minus_z, g1));
    pose[6 * r + 4] = L::madd(zc, g0, L::mul(minus_x, g2));
    pose[6 * r + 5] = L::madd(xc, g1, L::mul(minus_y, g0));
  }
}

#endif  // RTF_DETAIL_LENS_FORMULAS
