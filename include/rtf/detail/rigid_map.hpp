// rtf/detail/rigid_map.hpp: RigidMap, the empty base of every rotation and rigid transform of
// the plane and of space, and what they share through it: composition, and the action on
// points, vectors and batches, each written once.
#pragma once

#include <Eigen/Core>

#include <type_traits>
#include <utility>

#include "rtf/detail/attributes.hpp"
#include "rtf/detail/rotation_product.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"

namespace rtf::detail {

/// Tag of the constructors that skip validation: products and inverses of rotations are
/// rotations by construction, and checking them again would cost on the hot path.
struct trusted_t {
  explicit trusted_t() = default;
};
inline constexpr trusted_t trusted{};

/// The two kinds of rigid map, each naming its class template of dimension Dim.
struct rotation_kind {
  template <class To, class From, class Scalar, int Dim>
  using type = typename space<Dim>::template rotation<To, From, Scalar>;
};
struct transform_kind {
  template <class To, class From, class Scalar, int Dim>
  using type = typename space<Dim>::template transform<To, From, Scalar>;
};
template <class Kind>
inline constexpr bool is_rotation_kind = std::is_same_v<Kind, rotation_kind>;

/// What every rigid map X<To, From> declares: its frames, scalar, dimension, product family
/// and public class (self_type). It holds nothing: the kind keeps a transform's own base
/// apart from its rotation's, so that both sit at the same address and sizeof stays the
/// storage alone.
template <class Kind, class To, class From, class Scalar, int Dim>
class RigidMap {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  static constexpr int dimension = Dim;
  static constexpr product_family family = product_family::rigid;
  using self_type = typename Kind::template type<To, From, Scalar, Dim>;

 protected:
  RigidMap() = default;
};

/// The rotation matrix and translation of a rigid motion, without frames: what the inverse's
/// frame-free half returns. A frame-typed operation is a one-line forwarder to frame-free
/// functions (these; rotation_product and apply_rigid for composition), so that a program
/// with many pairs of frames compiles the arithmetic once per scalar type, not once per pair.
template <class Scalar, int Dim>
struct RigidParts {
  Eigen::Matrix<Scalar, Dim, Dim> r;
  Eigen::Matrix<Scalar, Dim, 1> d;
};

/// R v, row by row, (r_i0 v_0 + r_i1 v_1) + r_i2 v_2, and R p + d. Written out rather than
/// as Eigen's product expression: inlined at every call, Eigen's expression leaves g++ -O2
/// an assignment kernel to build and optimize for each (about 47 million compiler
/// instructions per point a program transforms, against 6 for these; BENCH.md, run T3).
template <class Scalar, int Dim>
Eigen::Matrix<Scalar, Dim, 1> rotate_coordinates(const Eigen::Matrix<Scalar, Dim, Dim>& r,
                                                 const Eigen::Matrix<Scalar, Dim, 1>& v) noexcept {
  if constexpr (Dim == 2) {
    return {r(0, 0) * v[0] + r(0, 1) * v[1], r(1, 0) * v[0] + r(1, 1) * v[1]};
  } else {
    return {r(0, 0) * v[0] + r(0, 1) * v[1] + r(0, 2) * v[2], r(1, 0) * v[0] + r(1, 1) * v[1] + r(1, 2) * v[2],
            r(2, 0) * v[0] + r(2, 1) * v[1] + r(2, 2) * v[2]};
  }
}
template <class Scalar, int Dim>
Eigen::Matrix<Scalar, Dim, 1> apply_rigid(const Eigen::Matrix<Scalar, Dim, Dim>& r,
                                          const Eigen::Matrix<Scalar, Dim, 1>& d,
                                          const Eigen::Matrix<Scalar, Dim, 1>& p) noexcept {
  Eigen::Matrix<Scalar, Dim, 1> moved = rotate_coordinates(r, p);
  moved[0] += d[0];
  moved[1] += d[1];
  if constexpr (Dim == 3) moved[2] += d[2];
  return moved;
}

/// The translation of a product whose rotation part is computed into the object
/// (RotationFactors): R1 d2 + d1 for [R1 d1][R2 d2] (`offset`, d1 non-null), R1 d2 for
/// R1 [R2 d2]; for [R1 d1] R2 the constructor takes d1 itself. The trusted constructors taking
/// one evaluate it after the rotation: computed first, as an argument, its three numbers are
/// live across the product, which g++ -O2 calls out of line and clang inlines, and both spill
/// them (149.7 and 129.5 instructions a transform composition, against 145.7 and 119.4;
/// BENCH.md, "Instructions per composition").
template <class Scalar, int Dim, bool offset>
struct ProductTranslation {
  const Eigen::Matrix<Scalar, Dim, Dim>& r1;
  const Eigen::Matrix<Scalar, Dim, 1>& d2;
  const Eigen::Matrix<Scalar, Dim, 1>* d1;
};

#if defined(EIGEN_VECTORIZE_SSE2) && !defined(EIGEN_VECTORIZE_AVX2)
/// R v, and R v + d when `offset`, for a column-major 3x3 `r` of doubles: rows 0 and 1 by
/// columns in one register, row 2 alone, the sums of rotate_coordinates and apply_rigid in
/// their order, so their bits. After an inlined SSE2 rotation product (g++ -O3) the scalar
/// form would reuse the product's nine scalar loads of R1 and hold them across it, spilling
/// three (135.7 instructions a composition against 121.7); column loads are not the product's.
/// Its inlining is left to the compiler: forced into each of the 50 compositions of
/// bench/compile_time's program, it made g++ -O2 compile 9% more instructions (11,870 M
/// against 10,870 M).
template <bool offset>
inline Eigen::Vector3d rigid_by_columns(const double* r, const double* v, const double* d) noexcept {
  __m128d xy = _mm_add_pd(
      _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(r), _mm_set1_pd(v[0])), _mm_mul_pd(_mm_loadu_pd(r + 3), _mm_set1_pd(v[1]))),
      _mm_mul_pd(_mm_loadu_pd(r + 6), _mm_set1_pd(v[2])));
  double z = r[2] * v[0] + r[5] * v[1] + r[8] * v[2];
  if constexpr (offset) {
    xy = _mm_add_pd(xy, _mm_loadu_pd(d));
    z += d[2];
  }
  Eigen::Vector3d result;
  _mm_storeu_pd(result.data(), xy);
  result[2] = z;
  return result;
}
#endif

template <class Scalar, int Dim, bool offset>
inline Eigen::Matrix<Scalar, Dim, 1> product_translation(const ProductTranslation<Scalar, Dim, offset>& t) noexcept {
#if defined(EIGEN_VECTORIZE_SSE2) && !defined(EIGEN_VECTORIZE_AVX2)
  if constexpr (std::is_same_v<Scalar, double> && Dim == 3) {
    return rigid_by_columns<offset>(t.r1.data(), t.d2.data(), offset ? t.d1->data() : nullptr);
  }
#endif
  if constexpr (offset) {
    return apply_rigid(t.r1, *t.d1, t.d2);
  } else {
    return rotate_coordinates(t.r1, t.d2);
  }
}
template <class Scalar, int Dim>
RTF_ALWAYS_INLINE const Eigen::Matrix<Scalar, Dim, 1>& product_translation(
    const Eigen::Matrix<Scalar, Dim, 1>& d1) noexcept {
  return d1;
}

/// [R d]^-1 = [R^T, -R^T d].
template <class Scalar, int Dim>
RigidParts<Scalar, Dim> invert_rigid(const Eigen::Matrix<Scalar, Dim, Dim>& r,
                                     const Eigen::Matrix<Scalar, Dim, 1>& d) noexcept {
  RigidParts<Scalar, Dim> inverse{r.transpose(), {}};
  inverse.d = -rotate_coordinates(inverse.r, d);
  return inverse;
}

/// The class of X * Y for rigid maps of kinds K1 and K2: a rotation for two rotations, else
/// a transform.
template <class K1, class K2, class To, class From, class Scalar, int Dim>
using rigid_product_t = typename std::conditional_t<is_rotation_kind<K1> && is_rotation_kind<K2>, rotation_kind,
                                                    transform_kind>::template type<To, From, Scalar, Dim>;

}  // namespace rtf::detail

namespace rtf {

/// The product of two rigid maps of one dimension, X<A, B> * Y<B, C> -> Z<A, C>: two
/// rotations give a rotation, R_C^A = R_B^A R_C^B (Spong, Hutchinson & Vidyasagar, Robot
/// Modeling and Control, 2.4); a transform on either side gives a transform,
/// [R1 d1][R2 d2] = [R1 R2, R1 d2 + d1] (2.7), a rotation being [R 0]. R1 R2 stays a rotation
/// however many products are chained (rtf/detail/rotation_product.hpp). Any other pairing
/// stops at maps_must_compose, which names the rule that failed. The operators of this file
/// are friends of TransformBase and read a transform's parts as members: through rotation()
/// and translation(), g++ would compile two more functions for every pair of frames a
/// program composes (a few million instructions each at -O2; bench/compile_time). The
/// result's constructor computes R1 R2 into its own storage, then R1 d2 + d1
/// (RotationFactors, ProductTranslation): a product returned first, as a matrix, is copied
/// into the result (through an intermediate RigidParts, twice: clang -O2 took 170
/// instructions a composition against 119; BENCH.md).
template <class K1, class K2, class A, class B, class C, class D, class S1, class S2, int D1, int D2>
inline detail::rigid_product_t<K1, K2, A, D, S1, D1> operator*(const detail::RigidMap<K1, A, B, S1, D1>& left,
                                                               const detail::RigidMap<K2, C, D, S2, D2>& right) {
  using Result = detail::rigid_product_t<K1, K2, A, D, S1, D1>;
  if constexpr (detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value) {
    const auto& l = static_cast<const typename detail::RigidMap<K1, A, B, S1, D1>::self_type&>(left);
    const auto& r = static_cast<const typename detail::RigidMap<K2, C, D, S2, D2>::self_type&>(right);
    using Factors = detail::RotationFactors<S1, D1>;
    if constexpr (detail::is_rotation_kind<K1> && detail::is_rotation_kind<K2>) {
      return Result(detail::trusted, Factors{l.matrix(), r.matrix()});
    } else if constexpr (detail::is_rotation_kind<K2>) {
      return Result(detail::trusted, Factors{l.rotation_.matrix(), r.matrix()}, l.translation_.eigen());
    } else if constexpr (detail::is_rotation_kind<K1>) {
      return Result(detail::trusted, Factors{l.matrix(), r.rotation_.matrix()},
                    detail::ProductTranslation<S1, D1, false>{l.matrix(), r.translation_.eigen(), nullptr});
    } else {
      return Result(detail::trusted, Factors{l.rotation_.matrix(), r.rotation_.matrix()},
                    detail::ProductTranslation<S1, D1, true>{l.rotation_.matrix(), r.translation_.eigen(),
                                                             &l.translation_.eigen()});
    }
  } else {
    return Result();
  }
}

namespace detail {
/// left * right for two transforms, the same bits, with the rotation product forced inline
/// (rotation_product_inlined) where operator* leaves its inlining to the compiler: for a loop
/// of compositions in one function, each from the last (FrameTree::set recomposing a run),
/// where each product called out of line waits for the last one's result through memory (a
/// UR5's forward kinematics, six links set at once: 141-147 ns out of line, 103-109 ns
/// inlined; g++ -O3 -march=native, Zen 5; BENCH.md, "Frame trees and DH chains").
template <class A, class B, class C, class S, int Dim>
RTF_ALWAYS_INLINE rigid_product_t<transform_kind, transform_kind, A, C, S, Dim> compose_inlined(
    const RigidMap<transform_kind, A, B, S, Dim>& left, const RigidMap<transform_kind, B, C, S, Dim>& right) noexcept {
  const auto& l = static_cast<const typename RigidMap<transform_kind, A, B, S, Dim>::self_type&>(left);
  const auto& r = static_cast<const typename RigidMap<transform_kind, B, C, S, Dim>::self_type&>(right);
  const auto& r1 = l.rotation().matrix();
  return rigid_product_t<transform_kind, transform_kind, A, C, S, Dim>(
      trusted, rotation_product_inlined(r1, r.rotation().matrix()),
      product_translation(ProductTranslation<S, Dim, true>{r1, r.translation().eigen(), &l.translation().eigen()}));
}
}  // namespace detail

/// A rigid map X<A, B> applied to a point or a free vector of B, of the same dimension: the
/// same position or direction with coordinates in A. A rotation turns both about the common
/// origin; a transform moves a point, p_A = R p_B + d, and only turns a vector, v_A = R v_B.
template <class K, class A, class B, class S1, int D1, template <class, class> class Kind, class F, class S2, int D2>
Kind<A, S1> operator*(const detail::RigidMap<K, A, B, S1, D1>& map, const detail::Coordinates<Kind, F, S2, D2>& x) {
  if constexpr (detail::map_must_act<B, F, S1, S2, D1, D2>::value) {
    const auto& m = static_cast<const typename detail::RigidMap<K, A, B, S1, D1>::self_type&>(map);
    if constexpr (detail::is_rotation_kind<K>) {
      return Kind<A, S1>(detail::rotate_coordinates(m.matrix(), x.eigen()));
    } else if constexpr (Kind<F, S2>::is_position) {
      return Kind<A, S1>(detail::apply_rigid(m.rotation_.matrix(), m.translation_.eigen(), x.eigen()));
    } else {
      return Kind<A, S1>(detail::rotate_coordinates(m.rotation_.matrix(), x.eigen()));
    }
  } else {
    return Kind<A, S1>();
  }
}

/// A rigid map X<A, B> of space applied to a batch of points of B: one matrix product (and,
/// for a transform, one broadcast add) over all columns, vectorized by Eigen.
template <class K, class A, class B, class S1, int D1, class F, class S2>
Points<A, S1> operator*(const detail::RigidMap<K, A, B, S1, D1>& map, const Points<F, S2>& p) {
  constexpr bool ok = detail::dimensions_must_match<D1, 3, F>::value && detail::map_must_accept<B, F>::value &&
                      detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    const auto& m = static_cast<const typename detail::RigidMap<K, A, B, S1, D1>::self_type&>(map);
    if constexpr (detail::is_rotation_kind<K>) {
      return Points<A, S1>(m.matrix() * p.eigen());
    } else {
      typename Points<A, S1>::eigen_type out(3, p.eigen().cols());
      out.noalias() = m.rotation_.matrix() * p.eigen();
      out.colwise() += m.translation_.eigen();
      return Points<A, S1>(std::move(out));
    }
  } else {
    return Points<A, S1>();
  }
}

}  // namespace rtf
