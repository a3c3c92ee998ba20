// rtf/detail/rotation_product.hpp: the product of two rotation matrices, kept in SO(n) however
// many products are chained.
//
// Rounding leaves a plain product a few eps from orthonormal, and chains compound it: in
// r = r q r each step doubles the defect (scipy's test_multiplication_stability reaches
// |R R^T - I| = 2.4 after 50 steps). Here only the first columns of R1 R2 are computed; the
// last one is fixed by them (SO(3): c2 = c0 x c1; SO(2): c1 is c0 turned by +90 degrees), so
// the whole defect of the result sits in the Gram matrix of the computed columns: three
// numbers in SO(3) (|c0|^2 - 1, |c1|^2 - 1, c0 . c1), one in SO(2). They are checked on every
// product, and the rare product they put past drift_tolerance (8 eps) is re-orthonormalized
// by Gram-Schmidt, out of line (Barfoot, State Estimation for Robotics, 7.1.1, on why a
// chain of rotations must be projected back onto the group). Every product is then within
// about 2 drift_tolerance of SO(n) (|c2|^2 - 1 = g00 + g11 + g00 g11 - g01^2), whatever its
// factors' defects; a factor that is far from a rotation (built with from_matrix_unchecked)
// comes out of the product replaced by its nearest orthonormal frame.
//
// The SO(3) product of doubles has vector forms for the instruction sets Eigen itself
// vectorizes with (so no header is added): AVX2 with FMA, and SSE2 (every x86-64 CPU). With
// the check they take 1.07-1.24x the instructions of Eigen's plain 3x3 product in every build
// counted, g++ -O2 included, where the checked product is called out of line and Eigen's is
// inlined; the AVX2 form takes less time than Eigen's in a chain of products (BENCH.md,
// "Instructions per composition").
// Being functions of doubles, not templates, they write to a caller's array instead of
// returning an Eigen::Matrix3d: a non-template function naming Matrix3d as a value makes every
// includer of rtf.hpp instantiate the class (49 M of g++ -O2's instructions for the umbrella,
// 1.2% of <Eigen/Geometry>'s; BENCH.md, "Run T6").
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <type_traits>

#include "rtf/detail/attributes.hpp"

namespace rtf::detail {

/// The largest Gram-matrix defect a product keeps without re-orthonormalization: 8 eps.
/// Products of rotations reach it by a random walk of rounding errors every few hundred
/// products, or at once from a factor accepted with a loose tolerance.
template <class Scalar>
constexpr Scalar drift_tolerance() noexcept {
  return Scalar(8) * std::numeric_limits<Scalar>::epsilon();
}

/// Whether a Gram defect (|c0|^2 - 1, |c1|^2 - 1, c0 . c1) is within drift_tolerance; false
/// for NaN, so that a NaN product takes the repair path (and stays NaN).
template <class Scalar>
bool within_drift(const Scalar& g00, const Scalar& g11, const Scalar& g01) noexcept {
  using std::abs;
  const Scalar tolerance = drift_tolerance<Scalar>();
  return abs(g00) <= tolerance && abs(g11) <= tolerance && abs(g01) <= tolerance;
}

/// R1 R2 for column-major 3x3 `a`, `b`, its columns 0 and 1 made orthonormal by Gram-Schmidt
/// and column 2 their cross product, written column-major to `out`: the repair of a product
/// that drifted. It computes the product anew from the factors and writes to a scratch
/// array of the caller's, so that the common path's result never has its address taken (it
/// stays in registers and is stored once, into the caller's object). `out` comes first because
/// rotation_product's own arguments arrive as (result, r1, r2): where it is out of line (g++
/// -O2), the call then needs only the scratch address, and no argument moves on the hot path.
template <class Scalar>
RTF_COLD void reorthonormalized_product(Scalar* out, const Scalar* a, const Scalar* b) noexcept {
  using std::sqrt;
  Scalar c[2][3];
  for (int j = 0; j < 2; ++j) {
    for (int k = 0; k < 3; ++k) c[j][k] = a[k] * b[3 * j] + a[3 + k] * b[3 * j + 1] + a[6 + k] * b[3 * j + 2];
  }
  const Scalar n0 = sqrt(c[0][0] * c[0][0] + c[0][1] * c[0][1] + c[0][2] * c[0][2]);
  for (Scalar& x : c[0]) x /= n0;
  const Scalar d = c[0][0] * c[1][0] + c[0][1] * c[1][1] + c[0][2] * c[1][2];
  for (int k = 0; k < 3; ++k) c[1][k] -= d * c[0][k];
  const Scalar n1 = sqrt(c[1][0] * c[1][0] + c[1][1] * c[1][1] + c[1][2] * c[1][2]);
  for (Scalar& x : c[1]) x /= n1;
  for (int k = 0; k < 3; ++k) {
    out[k] = c[0][k];
    out[3 + k] = c[1][k];
  }
  out[6] = c[0][1] * c[1][2] - c[0][2] * c[1][1];
  out[7] = c[0][2] * c[1][0] - c[0][0] * c[1][2];
  out[8] = c[0][0] * c[1][1] - c[0][1] * c[1][0];
}

/// SO(3) for any scalar (float, long double, autodiff types), column-major `a`, `b`, `out`.
template <class Scalar>
RTF_ALWAYS_INLINE void so3_product_generic(const Scalar* a, const Scalar* b, Scalar* out) noexcept {
  Scalar c0[3], c1[3];
  for (int k = 0; k < 3; ++k) {
    c0[k] = a[k] * b[0] + a[3 + k] * b[1] + a[6 + k] * b[2];
    c1[k] = a[k] * b[3] + a[3 + k] * b[4] + a[6 + k] * b[5];
  }
  Scalar c2[3] = {c0[1] * c1[2] - c0[2] * c1[1], c0[2] * c1[0] - c0[0] * c1[2], c0[0] * c1[1] - c0[1] * c1[0]};
  const Scalar g00 = c0[0] * c0[0] + c0[1] * c0[1] + c0[2] * c0[2] - Scalar(1);
  const Scalar g11 = c1[0] * c1[0] + c1[1] * c1[1] + c1[2] * c1[2] - Scalar(1);
  const Scalar g01 = c0[0] * c1[0] + c0[1] * c1[1] + c0[2] * c1[2];
  if (!within_drift(g00, g11, g01)) {
    Scalar repaired[9];
    reorthonormalized_product(repaired, a, b);
    for (int k = 0; k < 3; ++k) {
      c0[k] = repaired[k];
      c1[k] = repaired[3 + k];
      c2[k] = repaired[6 + k];
    }
  }
  for (int k = 0; k < 3; ++k) {
    out[k] = c0[k];
    out[3 + k] = c1[k];
    out[6 + k] = c2[k];
  }
}

#if defined(EIGEN_VECTORIZE_AVX2) && defined(EIGEN_VECTORIZE_FMA)
/// The name of the form so3_product_double takes in this translation unit.
inline constexpr const char* so3_product_double_form = "AVX2 with FMA";

// The steps of the forms below are functions forced inline rather than lambdas: g++ -O2 calls
// a lambda out of line from a large function (a frame tree's recomposition of a chain), a call
// for each column.

/// A column of three doubles, lane 3 zero, loaded as the two loads (two doubles, then one) that
/// avx2_store3 stores it with: in a chain x = x * y the product reads what the last one wrote,
/// and a four-wide load spanning two stores cannot take their data from the store buffer (a
/// masked four-wide load took 26 ns per chained composition against 12 ns; BENCH.md).
RTF_ALWAYS_INLINE __m256d avx2_load3(const double* p) noexcept {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_load_sd(p + 2), 1);
}
/// Three doubles a column, as two stores: four-wide stores that overlap the next column count
/// fewer instructions but measured twice the time per composition (BENCH.md).
RTF_ALWAYS_INLINE void avx2_store3(double* p, __m256d v) noexcept {
  _mm_storeu_pd(p, _mm256_castpd256_pd128(v));
  _mm_store_sd(p + 2, _mm256_extractf128_pd(v, 1));
}

/// SO(3) of doubles with AVX2 and FMA: each column in one register, lane 3 zero.
RTF_ALWAYS_INLINE void so3_product_double(const double* a, const double* b, double* out) noexcept {
  const __m256d a0 = avx2_load3(a);
  const __m256d a1 = avx2_load3(a + 3);
  const __m256d a2 = avx2_load3(a + 6);
  __m256d c0 =
      _mm256_fmadd_pd(a2, _mm256_broadcast_sd(b + 2),
                      _mm256_fmadd_pd(a1, _mm256_broadcast_sd(b + 1), _mm256_mul_pd(a0, _mm256_broadcast_sd(b))));
  __m256d c1 =
      _mm256_fmadd_pd(a2, _mm256_broadcast_sd(b + 5),
                      _mm256_fmadd_pd(a1, _mm256_broadcast_sd(b + 4), _mm256_mul_pd(a0, _mm256_broadcast_sd(b + 3))));
  // c2 = c0 x c1 = c0.yzx c1.zxy - c0.zxy c1.yzx (lane 3 stays 0).
  constexpr int yzx = 1 | (2 << 2) | (0 << 4) | (3 << 6);
  constexpr int zxy = 2 | (0 << 2) | (1 << 4) | (3 << 6);
  __m256d c2 = _mm256_fmsub_pd(_mm256_permute4x64_pd(c0, yzx), _mm256_permute4x64_pd(c1, zxy),
                               _mm256_mul_pd(_mm256_permute4x64_pd(c0, zxy), _mm256_permute4x64_pd(c1, yzx)));
  // The horizontal adds sum lanes 0, 1 (low half) and lanes 2, 3 (high half) of c0 c0, c1 c1
  // and c0 c1; adding the halves gives (|c0|^2, |c1|^2, c0 . c1, c0 . c1).
  const __m256d squares = _mm256_hadd_pd(_mm256_mul_pd(c0, c0), _mm256_mul_pd(c1, c1));
  const __m256d cross_terms = _mm256_hadd_pd(_mm256_mul_pd(c0, c1), _mm256_mul_pd(c0, c1));
  const __m256d gram = _mm256_add_pd(_mm256_permute2f128_pd(squares, cross_terms, 0x20),
                                     _mm256_permute2f128_pd(squares, cross_terms, 0x31));
  const __m256d defect = _mm256_and_pd(_mm256_sub_pd(gram, _mm256_setr_pd(1.0, 1.0, 0.0, 0.0)),
                                       _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff)));
  // NaN compares "not less or equal" (unordered): a NaN product takes the repair path.
  const __m256d drifted = _mm256_cmp_pd(defect, _mm256_set1_pd(drift_tolerance<double>()), _CMP_NLE_UQ);
  if (!_mm256_testz_pd(drifted, drifted)) {
    double repaired[9];
    reorthonormalized_product(repaired, a, b);
    c0 = avx2_load3(repaired);
    c1 = avx2_load3(repaired + 3);
    c2 = avx2_load3(repaired + 6);
  }
  avx2_store3(out, c0);
  avx2_store3(out + 3, c1);
  avx2_store3(out + 6, c2);
}
#elif defined(EIGEN_VECTORIZE_SSE2)
inline constexpr const char* so3_product_double_form = "SSE2";

// The steps of the SSE2 form, functions forced inline as the AVX2 form's are.
/// (p[0], p[3]): one entry of a column-major 3x3's column 0 and the same entry of column 1.
RTF_ALWAYS_INLINE __m128d sse2_row_pair(const double* p) noexcept { return _mm_loadh_pd(_mm_load_sd(p), p + 3); }
/// Row k of R1 R2's first two columns, a_k0 (b00, b01) + a_k1 (b10, b11) + a_k2 (b20, b21), with
/// ak = R1 + k (column-major) and b0, b1, b2 the row pairs of R2.
RTF_ALWAYS_INLINE __m128d sse2_product_row(const double* ak, __m128d b0, __m128d b1, __m128d b2) noexcept {
  return _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(ak[0]), b0), _mm_mul_pd(_mm_set1_pd(ak[3]), b1)),
                    _mm_mul_pd(_mm_set1_pd(ak[6]), b2));
}

/// SO(3) of doubles with SSE2, by rows: x = (c0.x, c1.x), y and z hold the rows of the two
/// computed columns, so that one register swap (c1.x, c0.x) serves the dot product and the
/// cross product, and the Gram entries come out two at a time. The sums run in the order of
/// so3_product_generic, so the bits are its bits.
RTF_ALWAYS_INLINE void so3_product_double(const double* a, const double* b, double* out) noexcept {
  const __m128d b0 = sse2_row_pair(b), b1 = sse2_row_pair(b + 1), b2 = sse2_row_pair(b + 2);  // b0 = (b00, b01)
  __m128d x = sse2_product_row(a, b0, b1, b2), y = sse2_product_row(a + 1, b0, b1, b2),
          z = sse2_product_row(a + 2, b0, b1, b2);
  const __m128d sx = _mm_shuffle_pd(x, x, 1), sy = _mm_shuffle_pd(y, y, 1), sz = _mm_shuffle_pd(z, z, 1);
  // c2 = c0 x c1: y sz = (c0.y c1.z, c1.y c0.z) gives c2.x as its low lane less its high one;
  // z sx gives c2.y, x sy gives c2.z.
  const __m128d p = _mm_mul_pd(y, sz), q = _mm_mul_pd(z, sx), r = _mm_mul_pd(x, sy);
  __m128d c2xy = _mm_sub_pd(_mm_unpacklo_pd(p, q), _mm_unpackhi_pd(p, q));
  __m128d c2z = _mm_sub_sd(r, _mm_unpackhi_pd(r, r));
  // (|c0|^2 - 1, |c1|^2 - 1) and c0 . c1 in both lanes.
  const __m128d norms = _mm_add_pd(_mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y)), _mm_mul_pd(z, z));
  const __m128d dots = _mm_add_pd(_mm_add_pd(_mm_mul_pd(x, sx), _mm_mul_pd(y, sy)), _mm_mul_pd(z, sz));
  // The check compares squares, max(g00^2, g11^2, g01^2) <= tol^2: the decision of |g| <= tol
  // (tol = 2^-49, so tol^2 is exact and rounding is monotone), without the mask an absolute
  // value takes (g++ builds each constant vector of two equal lanes from a scalar load and a
  // shuffle). NaN fails the comparison: a NaN product takes the repair path. (max_pd and max_sd
  // return their second operand when either is NaN; a norm is NaN only when its column holds
  // a NaN, which makes c0 . c1, in both lanes, NaN too.)
  const __m128d g = _mm_sub_pd(norms, _mm_set1_pd(1.0));
  const __m128d squared_defect = _mm_max_pd(_mm_mul_pd(g, g), _mm_mul_pd(dots, dots));
  const double worst = _mm_cvtsd_f64(_mm_max_sd(squared_defect, _mm_unpackhi_pd(squared_defect, squared_defect)));
  constexpr double tolerance = drift_tolerance<double>();
  if (!(worst <= tolerance * tolerance)) {
    double repaired[9];
    reorthonormalized_product(repaired, a, b);
    x = sse2_row_pair(repaired), y = sse2_row_pair(repaired + 1), z = sse2_row_pair(repaired + 2);
    c2xy = _mm_loadu_pd(repaired + 6), c2z = _mm_load_sd(repaired + 8);
  }
  _mm_storel_pd(out, x);
  _mm_storel_pd(out + 1, y);
  _mm_storel_pd(out + 2, z);
  _mm_storeh_pd(out + 3, x);
  _mm_storeh_pd(out + 4, y);
  _mm_storeh_pd(out + 5, z);
  _mm_storeu_pd(out + 6, c2xy);
  _mm_store_sd(out + 8, c2z);
}
#else
inline constexpr const char* so3_product_double_form = "scalar";

RTF_ALWAYS_INLINE void so3_product_double(const double* a, const double* b, double* out) noexcept {
  so3_product_generic(a, b, out);
}
#endif

/// SO(2): c0 = R1 (R2's first column), c1 = c0 turned by +90 degrees, c0 rescaled to unit
/// length when |c0|^2 - 1 passes drift_tolerance.
template <class Scalar>
RTF_ALWAYS_INLINE Eigen::Matrix<Scalar, 2, 2> so2_product(const Scalar* a, const Scalar* b) noexcept {
  using std::sqrt;
  Scalar x = a[0] * b[0] + a[2] * b[1];
  Scalar y = a[1] * b[0] + a[3] * b[1];
  if (!within_drift(x * x + y * y - Scalar(1), Scalar(0), Scalar(0))) {
    const Scalar n = sqrt(x * x + y * y);
    x /= n;
    y /= n;
  }
  Eigen::Matrix<Scalar, 2, 2> r;
  r << x, -y,  //
      y, x;
  return r;
}

/// R1 R2 for rotation matrices, kept in SO(n) (see the top of this file), always inline:
/// for the loops that compose many products in one function (a frame tree recomposing a
/// chain, rtf/tree/frame_tree.hpp), where g++ would call rotation_product out of line and
/// each product would wait for the last one's result to come back through memory. The
/// compositions of user code keep rotation_product, whose inlining is the compiler's choice:
/// forced into each of the 50 compositions of bench/compile_time's program, it made g++
/// compile 29% more instructions at -O2 (13,917 M against 10,778 M) and 20% more at -O3
/// -march=native (17,322 M against 14,408 M). NaN propagates.
template <class Scalar, int Dim>
RTF_ALWAYS_INLINE Eigen::Matrix<Scalar, Dim, Dim> rotation_product_inlined(
    const Eigen::Matrix<Scalar, Dim, Dim>& r1, const Eigen::Matrix<Scalar, Dim, Dim>& r2) noexcept {
  static_assert(Dim == 2 || Dim == 3, "rtf: rotations are of the plane or of space");
  if constexpr (Dim == 2) {
    return so2_product(r1.data(), r2.data());
  } else {
    Eigen::Matrix<Scalar, 3, 3> r;
    if constexpr (std::is_same_v<Scalar, double>) {
      so3_product_double(r1.data(), r2.data(), r.data());
    } else {
      so3_product_generic(r1.data(), r2.data(), r.data());
    }
    return r;
  }
}

/// R1 R2 for rotation matrices, kept in SO(n) (see the top of this file). NaN propagates.
template <class Scalar, int Dim>
inline Eigen::Matrix<Scalar, Dim, Dim> rotation_product(const Eigen::Matrix<Scalar, Dim, Dim>& r1,
                                                        const Eigen::Matrix<Scalar, Dim, Dim>& r2) noexcept {
  return rotation_product_inlined(r1, r2);
}

/// The factors of R1 R2, for the trusted constructors that compute the product into the new
/// object's own storage (RotationStorage: rotation_product's result initializes the matrix
/// member directly). Through a matrix argument instead, the product is a temporary that the
/// constructor copies: where g++ -O2 calls rotation_product out of line, the copy's loads and
/// stores stay in every transform composition, its stores even when dead.
template <class Scalar, int Dim>
struct RotationFactors {
  const Eigen::Matrix<Scalar, Dim, Dim>& left;
  const Eigen::Matrix<Scalar, Dim, Dim>& right;
};

}  // namespace rtf::detail
