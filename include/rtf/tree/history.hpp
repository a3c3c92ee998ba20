// rtf/tree/history.hpp: the stamped transforms of a dynamic edge of a FrameTree: a bounded,
// time-ordered history that one thread writes while any number of threads read it, and the
// transform at a stamp between two of its entries (slerp of the rotation, linear
// translation, as tf2 interpolates).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "rtf/detail/attributes.hpp"
#include "rtf/detail/quaternion.hpp"
#include "rtf/time.hpp"
#include "rtf/tree/detail/slot_rows.hpp"

namespace rtf {

/// What a dynamic edge keeps: at most `capacity` transforms, and none stamped more than
/// `duration` before its newest one (tf2 keeps 10 s by default; a zero or negative duration
/// keeps by capacity alone). The capacity is allocated once, when the tree is built, as a ring
/// of the next power of two slots (64 bytes a slot of doubles: 64 KiB for 1024).
struct History {
  std::size_t capacity = 1024;
  std::chrono::nanoseconds duration = std::chrono::seconds(10);
};

namespace detail {

/// A rigid motion as a unit quaternion (w, x, y, z) of the rotation and a translation.
template <class Scalar>
struct Pose {
  Scalar q[4];
  Scalar d[3];
};

/// A stamped rigid motion as a history stores it.
template <class Scalar>
struct StampedPose {
  std::int64_t stamp;  // nanoseconds since the epoch
  Pose<Scalar> pose;
};

/// Why a history has no pose at a stamp: it is empty, or the stamp is before its oldest
/// entry or after its newest (whose stamps are then given).
struct HistoryMiss {
  enum class Reason { none, empty, before, after };
  Reason reason = Reason::none;
  std::int64_t oldest = 0;
  std::int64_t newest = 0;
};

/// 2 / |q|^2 for p's quaternion q, the factor that makes the rotation matrix of q
/// (matrix_from_quaternion) without normalizing q first. A product of unit quaternions is of
/// unit length to a few rounding errors, |q|^2 = 1 + e with e of the order of the epsilon, and
/// there 2 (1 - e) is 2 / |q|^2 to a relative e^2 (below an eighth of the epsilon for
/// e^2 <= epsilon / 8): a subtraction on the lookup's chain rather than a division. Further
/// from unit length, the division.
template <class Scalar>
RTF_ALWAYS_INLINE Scalar two_over_squared_norm(const Pose<Scalar>& p) noexcept {
  const Scalar squared = p.q[0] * p.q[0] + p.q[1] * p.q[1] + p.q[2] * p.q[2] + p.q[3] * p.q[3];
  const Scalar e = squared - Scalar(1);
  return e * e <= std::numeric_limits<Scalar>::epsilon() / Scalar(8) ? Scalar(2) - Scalar(2) * e : Scalar(2) / squared;
}

/// The least power of two that is at least n and at least `least` (itself a power of two).
constexpr std::size_t power_of_two_at_least(std::size_t n, std::size_t least = 1) noexcept {
  while (least < n) least *= 2;
  return least;
}

/// The lanes a run of n dynamic edges is interpolated in, one edge a lane: one for a single
/// edge; otherwise n rounded up to a power of two, and to at least one 256-bit vector's lanes
/// (four doubles, eight floats), so that every loop over the lanes fills whole vectors and the
/// lanes can be composed by halves (compose_lanes).
template <class Scalar>
constexpr std::size_t interpolation_lanes(std::size_t edges) noexcept {
  return edges <= 1 ? 1 : power_of_two_at_least(edges, 32 / sizeof(Scalar));
}

/// The edge of a run of n (in path order, 0 first) that lane j of `lanes` holds, for the lanes
/// to be composed by halves: lane j stands for position r(j) of the product, r reversing the
/// bits of j (log2 lanes of them), so that halving pairs neighbours (r(k + lanes / 2) =
/// r(k) + 1 for k < lanes / 2, and so on down). Lanes 0..n-1 hold the edges, in the order of
/// their positions; the others are the identity, which is the same wherever it stands.
constexpr std::size_t reversed_bits(std::size_t j, std::size_t lanes) noexcept {
  std::size_t r = 0;
  for (std::size_t bit = 1; bit < lanes; bit *= 2) r = 2 * r + ((j & bit) != 0 ? std::size_t{1} : std::size_t{0});
  return r;
}
constexpr std::size_t edge_in_lane(std::size_t j, std::size_t n, std::size_t lanes) noexcept {
  std::size_t edge = 0;  // how many of lanes 0..n-1 stand for an earlier position
  for (std::size_t i = 0; i < n; ++i) {
    if (reversed_bits(i, lanes) < reversed_bits(j, lanes)) ++edge;
  }
  return edge;
}
/// The lane that holds edge k of the n.
constexpr std::size_t lane_of_edge(std::size_t k, std::size_t n, std::size_t lanes) noexcept {
  std::size_t j = 0;
  while (edge_in_lane(j, n, lanes) != k) ++j;
  return j;
}

/// One value per lane, aligned for the vector registers a loop over the lanes runs in.
template <class Scalar, std::size_t Lanes>
struct LaneArray {
  alignas(Lanes * sizeof(Scalar) >= 64 ? 64 : Lanes * sizeof(Scalar) >= 32 ? 32 : alignof(Scalar)) Scalar lane[Lanes];
  Scalar& operator[](std::size_t k) noexcept { return lane[k]; }
  const Scalar& operator[](std::size_t k) const noexcept { return lane[k]; }
};

/// The entries around a stamp of several dynamic edges, one edge a lane, structure of arrays:
/// component c of lane k's entry at or before the stamp is a[c][k] and of the entry after it
/// b[c][k] (q0..q3 the unit quaternion (w, x, y, z), then the translation d0..d2), taken
/// elapsed[k] / span[k] of the way from a to b. A lane whose stamp is an entry's (and a lane
/// made the identity) has b = a and elapsed 0: it is that entry, as it was set. Every value
/// of every lane is its filler's to set (TransformHistory::bracket_all fills them all).
template <class Scalar, std::size_t Lanes>
struct InterpolationLanes {
  LaneArray<Scalar, Lanes> a[7];
  LaneArray<Scalar, Lanes> b[7];
  LaneArray<double, Lanes> elapsed;
  LaneArray<double, Lanes> span;

  /// Makes lane k the identity.
  void reset(std::size_t k) noexcept {
    for (std::size_t c = 0; c < 7; ++c) a[c][k] = b[c][k] = Scalar(c == 0 ? 1 : 0);
    at_entry(k);
  }
  /// Makes lane k its entry a, as it was set.
  void at_entry(std::size_t k) noexcept {
    for (std::size_t c = 0; c < 7; ++c) b[c][k] = a[c][k];
    elapsed[k] = 0;
    span[k] = 1;
  }
  /// Lane k is `from_a` nanoseconds past entry a, of the `a_to_b` from a to b.
  void between(std::size_t k, double from_a, double a_to_b) noexcept {
    elapsed[k] = from_a;
    span[k] = a_to_b;
  }
};

/// The weights of the two ends in a spherical linear interpolation at fraction t in [0, 1],
/// sin((1 - t) theta) / sin(theta) and sin(t theta) / sin(theta), from y = cos(theta) - 1 by
/// Eberly's series (A Fast and Accurate Algorithm for Computing SLERP, Journal of Graphics,
/// GPU, and Game Tools 15(3), 2011): sin(u theta) / sin(theta) is the sum of a_i y^i with
/// a_0 = u and a_i = a_(i-1) c_i, c_i = (u^2 - i^2) / (i (2 i + 1)), evaluated in Horner's form
/// u (1 + c_1 y (1 + c_2 y (1 + ...))). For theta <= 0.59 (y >= -0.17) fourteen terms are
/// within a few ulp of the sines (tests/unit/frame_tree.cpp checks them against long double),
/// at a fraction of their cost.
///
/// How many terms a lane takes depends on its own y only: |c_i| <= i / (2 i + 1) for u in [0, 1],
/// so |a_i y^i| <= u P_i |y|^i with P_i the product of j / (2 j + 1) for j = 1..i, and the sum is
/// at least u (sin being concave on [0, theta]); term i is taken where |y| exceeds
/// slerp_term_threshold<Scalar>[i - 1], the largest power of two at which u P_i |y|^i is at most
/// 2^-(p + 4) of the sum (p the significand's bits; each term beyond is less than |y| / 2 of the
/// one before, so the rest is then below 2^-(p + 3) of the sum, an eighth of an ulp). The
/// thresholds grow with i, so the terms a lane takes are its first ones: the evaluation runs from
/// the highest term any lane takes down, a lane whose terms begin lower multiplying by y = 0 until
/// they do (1 + 0 h = 1, exactly). Between entries a few milliseconds apart theta is small and
/// three or four terms do. The loops over the lanes are branch-free, so that they run as vector
/// instructions.
inline constexpr double slerp_series_limit = -0.17;
inline constexpr std::size_t slerp_series_terms = 14;  // beyond the first, u
template <class Scalar>
inline constexpr Scalar slerp_term_threshold[slerp_series_terms] = {0x1p-56, 0x1p-28, 0x1p-18, 0x1p-13, 0x1p-11,
                                                                    0x1p-9,  0x1p-7,  0x1p-6,  0x1p-6,  0x1p-5,
                                                                    0x1p-5,  0x1p-4,  0x1p-4,  0x1p-3};
template <>
inline constexpr float slerp_term_threshold<float>[slerp_series_terms] = {0x1p-27f, 0x1p-13f, 0x1p-8f, 0x1p-6f, 0x1p-5f,
                                                                          0x1p-4f,  0x1p-3f,  0x1p-3f, 0x1p-2f, 0x1p-2f,
                                                                          0x1p-2f,  0x1p-2f,  0x1p-1f, 0x1p-1f};

/// The least of the lanes (Lanes a power of two, none of them NaN), by halves: log2(Lanes)
/// steps deep, each a loop of whole vectors.
template <class Scalar, std::size_t Lanes>
RTF_ALWAYS_INLINE Scalar lanes_min(const LaneArray<Scalar, Lanes>& x) noexcept {
  static_assert((Lanes & (Lanes - 1)) == 0, "rtf: lanes come in powers of two");
  LaneArray<Scalar, Lanes> least = x;
  for (std::size_t half = Lanes / 2; half >= 1; half /= 2) {
    for (std::size_t k = 0; k < half; ++k) least[k] = least[k + half] < least[k] ? least[k + half] : least[k];
  }
  return least[0];
}
/// The weights at fractions t and y = cos(theta) - 1, lane by lane; a lane of y below the
/// series' limit (or NaN) is given u, for interpolate_lanes to replace. Returns whether any
/// lane is.
template <class Scalar, std::size_t Lanes>
RTF_ALWAYS_INLINE bool slerp_weights_series(const LaneArray<Scalar, Lanes>& t, const LaneArray<Scalar, Lanes>& y,
                                            LaneArray<Scalar, Lanes>& near_weight,
                                            LaneArray<Scalar, Lanes>& far_weight) noexcept {
  // 1 / (i (2 i + 1)) for i = 1..14, rounded once (a multiplication instead of a division per term).
  constexpr double reciprocal[slerp_series_terms] = {1.0 / 3,   1.0 / 10,  1.0 / 21,  1.0 / 36,  1.0 / 55,
                                                     1.0 / 78,  1.0 / 105, 1.0 / 136, 1.0 / 171, 1.0 / 210,
                                                     1.0 / 253, 1.0 / 300, 1.0 / 351, 1.0 / 406};
  LaneArray<Scalar, Lanes> s, s2, t2, series_y, in_series, near_h, far_h;
  for (std::size_t k = 0; k < Lanes; ++k) {
    s[k] = Scalar(1) - t[k];
    s2[k] = s[k] * s[k];
    t2[k] = t[k] * t[k];
    const bool inside = y[k] >= Scalar(slerp_series_limit);
    series_y[k] = inside ? y[k] : Scalar(0);
    in_series[k] = inside ? Scalar(1) : Scalar(0);
    near_h[k] = far_h[k] = Scalar(1);
  }
  const Scalar lowest = lanes_min(series_y);
  std::size_t terms = 0;  // the most any lane takes
  while (terms < slerp_series_terms && lowest < -slerp_term_threshold<Scalar>[terms]) ++terms;
  // Horner's scheme from term `terms` down, one multiply-add a term on each weight's chain.
  // The loops' shapes are for g++ 12: a constant trip count outside, and the lanes' loop kept
  // rolled until it is vectorized (unrolled first, its select ran lane by lane).
  for (std::size_t i = slerp_series_terms; i >= 1; --i) {
    if (i > terms) continue;
    const Scalar i2 = Scalar(i * i), r = Scalar(reciprocal[i - 1]), below = -slerp_term_threshold<Scalar>[i - 1];
#pragma GCC unroll 1
    for (std::size_t k = 0; k < Lanes; ++k) {
      const Scalar taken_y = series_y[k] < below ? series_y[k] : Scalar(0);  // 0: term i not taken in lane k
      near_h[k] = (s2[k] - i2) * r * taken_y * near_h[k] + Scalar(1);
      far_h[k] = (t2[k] - i2) * r * taken_y * far_h[k] + Scalar(1);
    }
  }
  for (std::size_t k = 0; k < Lanes; ++k) {
    near_weight[k] = s[k] * near_h[k];
    far_weight[k] = t[k] * far_h[k];
  }
  return lanes_min(in_series) == Scalar(0);
}

/// The weights of one interpolation (one lane of the above).
template <class Scalar>
void slerp_weights_series(Scalar t, Scalar y, Scalar& near_weight, Scalar& far_weight) noexcept {
  LaneArray<Scalar, 1> near_lane, far_lane;
  slerp_weights_series(LaneArray<Scalar, 1>{{t}}, LaneArray<Scalar, 1>{{y}}, near_lane, far_lane);
  near_weight = near_lane[0];
  far_weight = far_lane[0];
}

/// Spherical linear interpolation of unit quaternions along the shorter arc, and linear
/// interpolation of the translations, lane by lane (the lanes side by side: the edges of a
/// path are independent until they are composed). The shorter arc is the caller's: each
/// lane's a and b have a dot product of at least 0 (q and -q being one rotation, a history
/// stores each entry's quaternion in the hemisphere of its neighbours', so that the lookup
/// tests no sign; interpolate_poses turns b itself). The angle theta between the quaternions
/// comes from |a - b|^2 = 2 - 2 cos(theta) (accurate also where acos of their dot product is
/// not: nearly equal rotations, the usual case between consecutive stamps); up to 0.59 the
/// weights are the series above, beyond it the sines. Lane k of q and d is the result, its
/// quaternion of unit length to rounding and not normalized: a path of edges is normalized
/// once, after they are composed (a square root per lane would keep the lanes from running as
/// vectors: std::sqrt sets errno).
template <class Scalar, std::size_t Lanes>
RTF_ALWAYS_INLINE void interpolate_lanes(const InterpolationLanes<Scalar, Lanes>& in, LaneArray<Scalar, Lanes> (&q)[4],
                                         LaneArray<Scalar, Lanes> (&d)[3]) noexcept {
  using std::atan2;
  using std::sin;
  using std::sqrt;
  const auto& a = in.a;
  const auto& b = in.b;
  LaneArray<Scalar, Lanes> t, difference, y, wa, wb;
  for (std::size_t k = 0; k < Lanes; ++k) {
    t[k] = static_cast<Scalar>(in.elapsed[k] / in.span[k]);
    difference[k] = 0;
  }
  for (std::size_t c = 0; c < 4; ++c) {
    for (std::size_t k = 0; k < Lanes; ++k) difference[k] += (a[c][k] - b[c][k]) * (a[c][k] - b[c][k]);
  }
  for (std::size_t k = 0; k < Lanes; ++k) y[k] = -difference[k] / Scalar(2);  // cos(theta) - 1
  if (slerp_weights_series(t, y, wa, wb)) {                                   // a lane beyond the series' limit
    for (std::size_t k = 0; k < Lanes; ++k) {
      if (y[k] >= Scalar(slerp_series_limit)) continue;
      Scalar sum = 0;
      for (std::size_t c = 0; c < 4; ++c) sum += (a[c][k] + b[c][k]) * (a[c][k] + b[c][k]);
      const Scalar theta = Scalar(2) * atan2(sqrt(difference[k]), sqrt(sum));
      const Scalar s = sin(theta);
      wa[k] = sin((Scalar(1) - t[k]) * theta) / s;
      wb[k] = sin(t[k] * theta) / s;
    }
  }
  // A lane at an entry's stamp (b = a, t = 0, so weights 1 and 0) is that entry, as it was set.
  for (std::size_t c = 0; c < 4; ++c) {
    for (std::size_t k = 0; k < Lanes; ++k) q[c][k] = wa[k] * a[c][k] + wb[k] * b[c][k];
  }
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < Lanes; ++k) d[c][k] = a[4 + c][k] + t[k] * (b[4 + c][k] - a[4 + c][k]);
  }
}

/// The product of lanes 0..Lanes-1 of q and d (unit quaternions and translations) taken in
/// the order edge_in_lane gives them, by halves: lane k and lane k + Lanes / 2 composed into
/// lane k (neighbours in the product), then the same on the first half, down to lane 0. The
/// same motion as composing them one after another, as tf2 accumulates a path (composition is
/// associative), its chain of dependent compositions log2(Lanes) deep instead of Lanes - 1,
/// and each half composed as vectors. The arrays are overwritten.
///
/// The composition a b (the motion b, then a) is q = qa qb, d = da + qa db qa*, the rotation
/// of db by qa as db + w c + (x, y, z) x c with c = 2 (x, y, z) x db, for unit qa = (w, x, y,
/// z). The product is left unnormalized: the path's rotation matrix takes its length into
/// account once, at its end (two_over_squared_norm).
template <std::size_t Half, class Scalar, std::size_t Lanes>
RTF_ALWAYS_INLINE void compose_halves(LaneArray<Scalar, Lanes> (&q)[4], LaneArray<Scalar, Lanes> (&d)[3]) noexcept {
  // One loop a level, its trip count a constant (whole vectors), the levels unrolled.
  for (std::size_t k = 0; k < Half; ++k) {
    // (lane k) (lane k + Half)
    const Scalar w = q[0][k], x = q[1][k], y = q[2][k], z = q[3][k];
    const Scalar bw = q[0][k + Half], bx = q[1][k + Half], by = q[2][k + Half], bz = q[3][k + Half];
    const Scalar dx = d[0][k + Half], dy = d[1][k + Half], dz = d[2][k + Half];
    q[0][k] = w * bw - x * bx - y * by - z * bz;
    q[1][k] = w * bx + x * bw + y * bz - z * by;
    q[2][k] = w * by - x * bz + y * bw + z * bx;
    q[3][k] = w * bz + x * by - y * bx + z * bw;
    const Scalar cx = Scalar(2) * (y * dz - z * dy);
    const Scalar cy = Scalar(2) * (z * dx - x * dz);
    const Scalar cz = Scalar(2) * (x * dy - y * dx);
    d[0][k] = d[0][k] + dx + w * cx + (y * cz - z * cy);
    d[1][k] = d[1][k] + dy + w * cy + (z * cx - x * cz);
    d[2][k] = d[2][k] + dz + w * cz + (x * cy - y * cx);
  }
  if constexpr (Half > 1) compose_halves<Half / 2>(q, d);
}
template <class Scalar, std::size_t Lanes>
RTF_ALWAYS_INLINE Pose<Scalar> compose_lanes(LaneArray<Scalar, Lanes> (&q)[4],
                                             LaneArray<Scalar, Lanes> (&d)[3]) noexcept {
  if constexpr (Lanes > 1) compose_halves<Lanes / 2>(q, d);
  return {{q[0][0], q[1][0], q[2][0], q[3][0]}, {d[0][0], d[1][0], d[2][0]}};
}

/// The dot product of two poses' quaternions: below 0 where they are in opposite hemispheres.
template <class Scalar>
Scalar quaternion_dot(const Scalar (&a)[4], const Scalar (&b)[4]) noexcept {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/// The interpolation of one pair of poses at fraction t of the way from a to b (one lane of
/// the above) along the shorter arc, its quaternion normalized.
template <class Scalar>
Pose<Scalar> interpolate_poses(const Pose<Scalar>& a, const Pose<Scalar>& b, double t) noexcept {
  InterpolationLanes<Scalar, 1> in;
  const Scalar sign = quaternion_dot(a.q, b.q) < Scalar(0) ? Scalar(-1) : Scalar(1);
  for (std::size_t c = 0; c < 4; ++c) {
    in.a[c][0] = a.q[c];
    in.b[c][0] = sign * b.q[c];
  }
  for (std::size_t c = 0; c < 3; ++c) {
    in.a[4 + c][0] = a.d[c];
    in.b[4 + c][0] = b.d[c];
  }
  in.elapsed[0] = t;
  in.span[0] = 1;
  LaneArray<Scalar, 1> q[4], d[3];
  interpolate_lanes(in, q, d);
  using std::sqrt;
  const Scalar norm =
      t != 0.0 ? sqrt(q[0][0] * q[0][0] + q[1][0] * q[1][0] + q[2][0] * q[2][0] + q[3][0] * q[3][0]) : Scalar(1);
  return {{q[0][0] / norm, q[1][0] / norm, q[2][0] / norm, q[3][0] / norm}, {d[0][0], d[1][0], d[2][0]}};
}

/// A time-ordered ring of stamped poses. One writer (insert) may run concurrently with any
/// number of readers (at, newest); two writers may not. Readers never block the writer and
/// never see a half-written entry: the entries are atomics guarded by a sequence counter (a
/// seqlock: odd while the writer is inside; a reader retries when the counter changed under
/// it). The writer stores with release and the readers load with acquire, so that a reader
/// that sees any of a write's data also sees the counter it made odd (Boehm, "Can seqlocks get
/// along with programming language memory models?", MSPC 2012); on x86 these are plain moves,
/// and ThreadSanitizer, which does not model fences, checks them.
template <class Scalar>
class TransformHistory {
  static_assert(std::is_floating_point_v<Scalar>, "rtf: a dynamic edge holds float or double transforms");

 public:
  explicit TransformHistory(History history) {
    Storage* storage = new Storage(history);
    header_.slots = storage->slots.data();
    header_.ring_mask = storage->slots.size() - 1;
    header_.storage = storage;
  }
  // Move-only, the storage owned by hand: std::unique_ptr would bring <memory>, a fifth of
  // what the frame trees add to the compile time of <rtf/rtf.hpp> (BENCH.md, Compile time).
  TransformHistory(TransformHistory&& other) noexcept { take(other); }
  TransformHistory& operator=(TransformHistory&& other) noexcept {
    if (this != &other) {
      delete header_.storage;
      take(other);
    }
    return *this;
  }
  TransformHistory(const TransformHistory&) = delete;
  TransformHistory& operator=(const TransformHistory&) = delete;
  ~TransformHistory() { delete header_.storage; }

  /// Inserts p in stamp order (out-of-order inserts allowed); an entry of the same stamp is
  /// replaced. Entries older than duration before the newest, and the oldest beyond
  /// capacity, are dropped. Returns false, and changes nothing, when p itself would be
  /// dropped at once (older than the history keeps).
  ///
  /// Neighbouring entries' quaternions are kept in one hemisphere (a dot product of at least
  /// 0), for interpolate_lanes: p's quaternion is stored as it is or negated (the same
  /// rotation), as the entry before it is; where the entries after it are then in the other
  /// hemisphere, they are all negated (they are in one hemisphere among themselves already).
  /// An append, the usual insert, compares with the newest entry only.
  bool insert(const StampedPose<Scalar>& p) noexcept {
    const std::size_t size = header_.size.load(std::memory_order_relaxed);
    const std::size_t begin = header_.begin.load(std::memory_order_relaxed);
    if (size > 0) {
      const std::int64_t newest = header_.slots[index(begin, size - 1)].stamp.load(std::memory_order_relaxed);
      const std::int64_t oldest = header_.slots[begin].stamp.load(std::memory_order_relaxed);
      if (p.stamp < newest && newest - p.stamp > header_.storage->duration) return false;
      if (size == header_.storage->capacity && p.stamp < oldest) return false;
    }
    begin_write();
    // Position of p: after every entry stamped at or before it, scanning from the newest.
    std::size_t position = size;
    while (position > 0 && header_.slots[index(begin, position - 1)].stamp.load(std::memory_order_relaxed) > p.stamp) {
      --position;
    }
    if (position > 0 && header_.slots[index(begin, position - 1)].stamp.load(std::memory_order_relaxed) == p.stamp) {
      const std::size_t replaced = position - 1;
      const Signs signs = signs_between(begin, replaced, position, size, p);
      store(header_.slots[index(begin, replaced)], p, signs.negated);
      for (std::size_t i = position; signs.turn_after && i < size; ++i) negate(header_.slots[index(begin, i)]);
      end_write();
      return true;
    }
    std::size_t first = begin, count = size;
    if (count == header_.storage->capacity) {  // drop the oldest (p is not older: checked above)
      first = index(first, 1);
      --count;
      --position;
    }
    const Signs signs = signs_between(first, position, position, count, p);
    for (std::size_t i = count; i > position; --i) {
      copy(header_.slots[index(first, i - 1)], header_.slots[index(first, i)], signs.turn_after);
    }
    store(header_.slots[index(first, position)], p, signs.negated);
    ++count;
    // Drop what is now more than duration older than the newest.
    const std::int64_t newest = header_.slots[index(first, count - 1)].stamp.load(std::memory_order_relaxed);
    while (count > 1 &&
           newest - header_.slots[first].stamp.load(std::memory_order_relaxed) > header_.storage->duration) {
      first = index(first, 1);
      --count;
    }
    header_.begin.store(first, std::memory_order_release);
    header_.size.store(count, std::memory_order_release);
    const std::int64_t oldest = header_.slots[first].stamp.load(std::memory_order_relaxed);
    header_.oldest.store(oldest, std::memory_order_release);
    header_.entries_per_ns.store(count > 1 ? static_cast<double>(count - 1) / elapsed(oldest, newest) : 0.0,
                                 std::memory_order_release);
    end_write();
    return true;
  }

  /// Lane `lane` of `lanes` from the entries around `stamp`: the entry of that stamp, or the
  /// two entries around it and how far between them the stamp is. Otherwise the lane is left
  /// as it is and the miss says why.
  template <std::size_t Lanes>
  HistoryMiss bracket(std::int64_t stamp, InterpolationLanes<Scalar, Lanes>& lanes, std::size_t lane) const noexcept {
    HistoryMiss miss;
    std::int64_t before = 0, after = 0;
    bool exact = false;
    read_consistently([&](const Window& entries, std::size_t size) {
      miss.reason = HistoryMiss::Reason::none;
      if (size == 0) {
        miss.reason = HistoryMiss::Reason::empty;
        return;
      }
      miss.oldest = entries.stamp(0);
      miss.newest = entries.stamp(size - 1);
      if (stamp < miss.oldest) {
        miss.reason = HistoryMiss::Reason::before;
      } else if (stamp > miss.newest) {
        miss.reason = HistoryMiss::Reason::after;
      } else {
        const std::size_t i =
            last_at_or_before(entries, size, stamp, miss.newest, proportional_guess(header_, stamp, size - 1));
        before = load(entries[i], lanes.a, lane);
        exact = before == stamp || i + 1 == size;
        if (!exact) after = load(entries[i + 1], lanes.b, lane);
      }
    });
    if (miss.reason == HistoryMiss::Reason::none) {
      if (exact || after <= before) {
        lanes.at_entry(lane);
      } else {
        lanes.between(lane, elapsed(before, stamp), elapsed(before, after));
      }
    }
    return miss;
  }

  /// Lanes 0..N-1 of `lanes` from histories[0..N-1] at `stamp`, as bracket() fills each, and
  /// misses[k] as it returns for history k (left as it is, HistoryMiss{} from the caller, for
  /// a history found). A first pass reads each history once, with no retry and no search
  /// (the seqlock's counter, the header's words, the guessed bracket's two slots): the usual
  /// case, a stamp strictly inside a history that no write changed meanwhile, whose
  /// interpolation search finds the bracket at its first guess. With no loop in it that
  /// depends on what it reads, the reads of successive histories overlap in the processor;
  /// read by bracket() in turn, each waited for the one before (BENCH.md, Frame trees). For
  /// eight lanes of doubles on AVX-512 the eight headers are read as vectors, the guesses
  /// made side by side, and the bracket's slots read as vectors, each set transposed into
  /// lanes (read_rows); else value by value through the atomics. The counters are then
  /// checked again, and any other history is read again by bracket(), which handles every
  /// case (bracket_unusable, out of line: the usual case is inlined into the lookup). Lanes
  /// N and after are made the identity.
  template <std::size_t N, std::size_t Lanes>
  RTF_ALWAYS_INLINE static void bracket_all(const TransformHistory* const (&histories)[N], std::int64_t stamp,
                                            InterpolationLanes<Scalar, Lanes>& lanes,
                                            HistoryMiss (&misses)[N]) noexcept {
    std::uint64_t sequence[N];
    bool usable[N];  // found, and no write since
#if RTF_TREE_VECTOR_ROWS
    if constexpr (reads_rows_as_vectors && Lanes == 8) {
      const unsigned found = read_rows(histories, stamp, lanes, sequence);
      unsigned unchanged = 0;
      for (std::size_t k = 0; k < N; ++k) {
        unchanged |= unsigned{histories[k]->header_.sequence.load(std::memory_order_relaxed) == sequence[k]} << k;
      }
      const unsigned usable_lanes = found & unchanged;
      if (usable_lanes == (1u << N) - 1) return;  // one branch for the usual case
      for (std::size_t k = 0; k < N; ++k) usable[k] = ((usable_lanes >> k) & 1u) != 0;
    } else
#endif
    {
      bool found[N];
      read_values(histories, stamp, lanes, sequence, found);
      bool every_edge_usable = true;  // one branch for the usual case
      for (std::size_t k = 0; k < N; ++k) {
        usable[k] = found[k] & (histories[k]->header_.sequence.load(std::memory_order_relaxed) == sequence[k]);
        every_edge_usable &= usable[k];
      }
      if (every_edge_usable) return;
    }
    bracket_unusable(histories, stamp, lanes, misses, usable);
  }
  /// bracket_all's other case: the histories not usable read again by bracket().
  template <std::size_t N, std::size_t Lanes>
  RTF_COLD static void bracket_unusable(const TransformHistory* const (&histories)[N], std::int64_t stamp,
                                        InterpolationLanes<Scalar, Lanes>& lanes, HistoryMiss (&misses)[N],
                                        const bool (&usable)[N]) noexcept {
    for (std::size_t k = 0; k < N; ++k) {
      if (!usable[k]) {
        lanes.reset(k);  // what was loaded above is not used
        misses[k] = histories[k]->bracket(stamp, lanes, k);
      }
    }
  }

  /// Whether bracket_all reads a run of eight lanes (five to eight edges) a slot at a time, as
  /// vectors (rtf/tree/detail/slot_rows.hpp), rather than value by value through the atomics.
  static constexpr bool reads_rows_as_vectors = RTF_TREE_VECTOR_ROWS && std::is_same_v<Scalar, double>;

  /// The newest stamp, if any entry.
  bool newest(std::int64_t& stamp) const noexcept {
    bool any = false;
    read_consistently([&](const Window& entries, std::size_t size) {
      any = size > 0;
      if (any) stamp = entries.stamp(size - 1);
    });
    return any;
  }

 private:
  /// A stamp and its pose; of doubles, 64 bytes on a cache line of its own, so that it is read
  /// as one vector (read_rows).
  struct alignas(sizeof(std::int64_t) + 7 * sizeof(Scalar) == 64 ? 64 : alignof(std::int64_t)) Slot {
    std::atomic<std::int64_t> stamp{0};
    std::atomic<Scalar> value[7] = {};
  };

  /// bracket_all's first pass, value by value: the guessed bracket of each history and its
  /// two entries into lane k, whether the stamp is inside it in found[k].
  template <std::size_t N, std::size_t Lanes>
  RTF_ALWAYS_INLINE static void read_values(const TransformHistory* const (&histories)[N], std::int64_t stamp,
                                            InterpolationLanes<Scalar, Lanes>& lanes, std::uint64_t (&sequence)[N],
                                            bool (&found)[N]) noexcept {
    for (std::size_t k = N; k < Lanes; ++k) lanes.reset(k);
    for (std::size_t k = 0; k < N; ++k) {
      const GuessedBracket guessed = guess_bracket(histories[k]->header_, stamp, sequence[k]);
      const Slot& at = *guessed.at;
      const Slot& next = *guessed.next;
      const std::int64_t before = at.stamp.load(std::memory_order_acquire);
      const std::int64_t after = next.stamp.load(std::memory_order_acquire);
      // Two neighbouring entries around the stamp: it is inside the history, strictly before
      // its newest entry (however the guess came about).
      found[k] = guessed.usual & (before <= stamp) & (stamp < after);
      load_values(at, lanes.a, k);
      if (before == stamp) {
        lanes.at_entry(k);
      } else {
        load_values(next, lanes.b, k);
        lanes.between(k, elapsed(before, stamp), elapsed(before, after));
      }
    }
  }

#if RTF_TREE_VECTOR_ROWS
  /// bracket_all's first pass for eight lanes of doubles, as read_values' and with the same
  /// guesses, in vectors: each history's counter read alone, then the eight headers loaded,
  /// a row each, and transposed into the lanes' words (transpose_rows), the guessed brackets
  /// made from them side by side, and the bracket's two slots loaded as rows (the stamp, then
  /// the pose: q0..q3, d0..d2), the identity in the lanes past the run, and transposed into
  /// the lanes' components. The stamps' row makes the lanes' fractions and whether each stamp
  /// is inside its bracket: bit k of the mask returned.
  template <std::size_t N, std::size_t Lanes>
  RTF_ALWAYS_INLINE static unsigned read_rows(const TransformHistory* const (&histories)[N], std::int64_t stamp,
                                              InterpolationLanes<Scalar, Lanes>& lanes,
                                              std::uint64_t (&sequence)[N]) noexcept {
    static_assert(sizeof(Slot) == 64 && Lanes == 8 && N <= Lanes, "rtf: a row of a slot is one vector of 8 doubles");
    static_assert(sizeof(Header) == 64 && offsetof(Header, sequence) == 8 * sequence_word &&
                      offsetof(Header, size) == 8 * size_word && offsetof(Header, begin) == 8 * begin_word &&
                      offsetof(Header, oldest) == 8 * oldest_word &&
                      offsetof(Header, entries_per_ns) == 8 * rate_word && offsetof(Header, slots) == 8 * slots_word &&
                      offsetof(Header, ring_mask) == 8 * ring_mask_word,
                  "rtf: a header's words are where read_rows reads them");
    alignas(64) static constexpr double identity_row[8] = {0, 1, 0, 0, 0, 0, 0, 0};  // stamp 0, the identity
    // The counters first, one by one, before any other word (the seqlock's order); then the
    // headers as vectors, the lanes past the run reading the run's first.
    unsigned odd_lanes = 0;
    for (std::size_t k = 0; k < N; ++k) {
      sequence[k] = histories[k]->header_.sequence.load(std::memory_order_acquire);
      odd_lanes |= unsigned(sequence[k] & 1) << k;
    }
    __m512d h[Lanes];
    for (std::size_t k = 0; k < Lanes; ++k) {
      h[k] = _mm512_load_pd(reinterpret_cast<const double*>(&histories[k < N ? k : 0]->header_));
    }
    transpose_rows(h);
    // guess_bracket, lane by lane: usual where no write is under way and two entries or more,
    // the guess proportional_guess's, the slots' addresses from the ring's.
    const __m512i size = _mm512_castpd_si512(h[size_word]), begin = _mm512_castpd_si512(h[begin_word]);
    const __m512i one = _mm512_set1_epi64(1);
    constexpr unsigned run_lanes = (1u << N) - 1;
    const __mmask8 usual =
        static_cast<__mmask8>(~odd_lanes & run_lanes & _mm512_cmpge_epu64_mask(size, _mm512_set1_epi64(2)));
    const __m512d last = _mm512_cvtepu64_pd(_mm512_maskz_sub_epi64(usual, size, one));
    const __m512i stamps = _mm512_set1_epi64(stamp);
    const __m512d scaled =
        _mm512_mul_pd(_mm512_cvtepu64_pd(_mm512_sub_epi64(stamps, _mm512_castpd_si512(h[oldest_word]))), h[rate_word]);
    const __mmask8 proportional =
        _mm512_cmp_pd_mask(scaled, _mm512_setzero_pd(), _CMP_GE_OQ) & _mm512_cmp_pd_mask(scaled, last, _CMP_LT_OQ);
    const __m512i guess = _mm512_maskz_cvttpd_epu64(proportional, scaled);
    const __m512i ring_mask = _mm512_castpd_si512(h[ring_mask_word]), slots = _mm512_castpd_si512(h[slots_word]);
    const __m512i at = _mm512_and_si512(_mm512_add_epi64(begin, guess), ring_mask);
    const __m512i next = _mm512_and_si512(_mm512_add_epi64(at, one), ring_mask);
    const __m512i identity = _mm512_set1_epi64(static_cast<long long>(reinterpret_cast<std::uintptr_t>(identity_row)));
    const __mmask8 past_run = static_cast<__mmask8>(~run_lanes);
    alignas(64) const double* at_row[Lanes];
    alignas(64) const double* next_row[Lanes];
    _mm512_store_si512(at_row,
                       _mm512_mask_mov_epi64(_mm512_add_epi64(slots, _mm512_slli_epi64(at, 6)), past_run, identity));
    _mm512_store_si512(next_row,
                       _mm512_mask_mov_epi64(_mm512_add_epi64(slots, _mm512_slli_epi64(next, 6)), past_run, identity));
    const unsigned usual_lanes = usual;
    __m512d a[Lanes], b[Lanes];
    for (std::size_t k = 0; k < Lanes; ++k) {
      a[k] = _mm512_load_pd(at_row[k]);
      b[k] = _mm512_load_pd(next_row[k]);
    }
    // The loads above before the counters' re-check in bracket_all (x86 keeps loads in order;
    // the fence keeps the compiler from moving them).
    std::atomic_thread_fence(std::memory_order_acquire);
    transpose_rows(a);
    transpose_rows(b);
    const __m512i before = _mm512_castpd_si512(a[0]), after = _mm512_castpd_si512(b[0]);
    // A lane at its entry's stamp, or past the run, is its entry a as it was set (at_entry).
    const __mmask8 at_entry = static_cast<__mmask8>(_mm512_cmpeq_epi64_mask(before, stamps) | past_run);
    const unsigned inside =
        usual_lanes & _mm512_cmple_epi64_mask(before, stamps) & _mm512_cmplt_epi64_mask(stamps, after);
    for (std::size_t c = 0; c < 7; ++c) {
      _mm512_store_pd(lanes.a[c].lane, a[c + 1]);
      _mm512_store_pd(lanes.b[c].lane, _mm512_mask_mov_pd(b[c + 1], at_entry, a[c + 1]));
    }
    // elapsed(before, stamp) and elapsed(before, after): unsigned differences, as doubles.
    _mm512_store_pd(lanes.elapsed.lane,
                    _mm512_maskz_cvtepu64_pd(static_cast<__mmask8>(~at_entry), _mm512_sub_epi64(stamps, before)));
    _mm512_store_pd(lanes.span.lane, _mm512_mask_mov_pd(_mm512_cvtepu64_pd(_mm512_sub_epi64(after, before)), at_entry,
                                                        _mm512_set1_pd(1.0)));
    return inside;
  }
#endif

  /// The entries as one read sees them: the ring's slots from the oldest entry's, `begin`.
  struct Window {
    const Slot* slots;
    std::size_t ring_mask;
    std::size_t begin;
    /// The entry `offset` after the oldest, in the ring whatever the two are.
    const Slot& operator[](std::size_t offset) const noexcept { return slots[(begin + offset) & ring_mask]; }
    std::int64_t stamp(std::size_t offset) const noexcept {
      return (*this)[offset].stamp.load(std::memory_order_acquire);
    }
  };

  /// The reader's side of the seqlock: runs read(entries, size) (loads only) until it ran
  /// while no write was in progress and none began. A size beyond the ring, read while a write
  /// was under way, is passed as 0 (any (begin, size) of such a read stays in the ring, and
  /// the read is done again).
  template <class Read>
  void read_consistently(Read&& read) const noexcept {
    for (;;) {
      const std::uint64_t sequence = header_.sequence.load(std::memory_order_acquire);
      if ((sequence & 1) != 0) continue;
      const std::size_t size = header_.size.load(std::memory_order_acquire);
      const std::size_t begin = header_.begin.load(std::memory_order_acquire);
      const bool valid = size <= header_.ring_mask + 1;
      read(Window{header_.slots, header_.ring_mask, begin}, valid ? size : 0);
      if (header_.sequence.load(std::memory_order_relaxed) == sequence) return;
    }
  }

  /// The nanoseconds from stamp `from` to a later one, `to`, taken unsigned: exact for any
  /// two stamps in order, where the signed difference could overflow.
  static double elapsed(std::int64_t from, std::int64_t to) noexcept {
    return static_cast<double>(static_cast<std::uint64_t>(to) - static_cast<std::uint64_t>(from));
  }

  /// The offset of the last entry stamped at or before `stamp`, at or after the oldest entry's
  /// stamp. Entries mostly come at a steady rate, so the search starts at `guess`
  /// (proportional_guess: an interpolation search, one or two loads); a wrong guess still
  /// narrows the bisection that follows. Values read while a write was under way give some
  /// offset in range, and the seqlock has the read done again.
  static std::size_t last_at_or_before(const Window& entries, std::size_t size, std::int64_t stamp, std::int64_t newest,
                                       std::size_t guess) noexcept {
    std::size_t high = size - 1;
    if (stamp >= newest) return high;
    // size >= 2 here, oldest <= stamp < newest, and guess < high.
    std::size_t low = 0;  // entries.stamp(low) <= stamp < entries.stamp(high)
    if (entries.stamp(guess) <= stamp) {
      if (entries.stamp(guess + 1) > stamp) return guess;
      low = guess + 1;
    } else if (guess > 0) {
      if (entries.stamp(guess - 1) <= stamp) return guess - 1;
      high = guess - 1;
    }
    while (high - low > 1) {
      const std::size_t middle = low + (high - low) / 2;
      if (entries.stamp(middle) <= stamp) {
        low = middle;
      } else {
        high = middle;
      }
    }
    return low;
  }

  /// The slot `offset` entries after slot `first`.
  std::size_t index(std::size_t first, std::size_t offset) const noexcept {
    return (first + offset) & header_.ring_mask;
  }

  void begin_write() noexcept {
    header_.sequence.store(header_.sequence.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  void end_write() noexcept {
    header_.sequence.store(header_.sequence.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

  /// Stores p in a slot, its quaternion negated if `negated` (the same rotation).
  static void store(Slot& slot, const StampedPose<Scalar>& p, bool negated = false) noexcept {
    slot.stamp.store(p.stamp, std::memory_order_release);
    // A branch rather than a select: the values stored do not wait for the dot product that
    // decided (an append's, on the entry the insert before stored).
    if (negated) {
      for (int i = 0; i < 4; ++i) slot.value[i].store(-p.pose.q[i], std::memory_order_release);
    } else {
      for (int i = 0; i < 4; ++i) slot.value[i].store(p.pose.q[i], std::memory_order_release);
    }
    for (int i = 0; i < 3; ++i) slot.value[4 + i].store(p.pose.d[i], std::memory_order_release);
  }
  static StampedPose<Scalar> load(const Slot& slot) noexcept {
    StampedPose<Scalar> p;
    p.stamp = slot.stamp.load(std::memory_order_acquire);
    for (int i = 0; i < 4; ++i) p.pose.q[i] = slot.value[i].load(std::memory_order_acquire);
    for (int i = 0; i < 3; ++i) p.pose.d[i] = slot.value[4 + i].load(std::memory_order_acquire);
    return p;
  }
  static void copy(const Slot& from, Slot& to, bool negated) noexcept { store(to, load(from), negated); }
  static void negate(Slot& slot) noexcept { copy(slot, slot, true); }
  /// How p goes in at offset `at` of the `count` entries from slot `first`, the entry before it
  /// at offset at - 1 (if at > 0) and the one after it at offset `next` (if next < count): its
  /// quaternion negated to the hemisphere of the entry before it, and whether the entries from
  /// `next` on are then to be negated (insert).
  struct Signs {
    bool negated;
    bool turn_after;
  };
  Signs signs_between(std::size_t first, std::size_t at, std::size_t next, std::size_t count,
                      const StampedPose<Scalar>& p) const noexcept {
    const bool negated = at > 0 && opposite(header_.slots[index(first, at - 1)], p, false);
    return {negated, next < count && opposite(header_.slots[index(first, next)], p, negated)};
  }
  /// Whether a slot's quaternion and p's (negated if `negated`) are in opposite hemispheres.
  static bool opposite(const Slot& slot, const StampedPose<Scalar>& p, bool negated) noexcept {
    const Scalar q[4] = {slot.value[0].load(std::memory_order_relaxed), slot.value[1].load(std::memory_order_relaxed),
                         slot.value[2].load(std::memory_order_relaxed), slot.value[3].load(std::memory_order_relaxed)};
    const Scalar dot = quaternion_dot(q, p.pose.q);
    return negated ? dot > Scalar(0) : dot < Scalar(0);
  }
  /// Loads a slot's values into lane `lane` of the components `to` (one statement a
  /// component: g++ keeps a loop of atomic loads a loop).
  template <class Lane>
  RTF_ALWAYS_INLINE static void load_values(const Slot& slot, Lane (&to)[7], std::size_t lane) noexcept {
    static_assert(std::size(decltype(slot.value){}) == 7);
    to[0][lane] = slot.value[0].load(std::memory_order_acquire);
    to[1][lane] = slot.value[1].load(std::memory_order_acquire);
    to[2][lane] = slot.value[2].load(std::memory_order_acquire);
    to[3][lane] = slot.value[3].load(std::memory_order_acquire);
    to[4][lane] = slot.value[4].load(std::memory_order_acquire);
    to[5][lane] = slot.value[5].load(std::memory_order_acquire);
    to[6][lane] = slot.value[6].load(std::memory_order_acquire);
  }
  /// Loads a slot into lane `lane` of the components `to`; returns its stamp.
  template <class Lane>
  RTF_ALWAYS_INLINE static std::int64_t load(const Slot& slot, Lane (&to)[7], std::size_t lane) noexcept {
    load_values(slot, to, lane);
    return slot.stamp.load(std::memory_order_acquire);
  }

  /// What a history allocates once: its ring of slots, and what only the writer reads.
  struct Storage {
    explicit Storage(History history)
        : capacity(history.capacity > 0 ? history.capacity : 1),
          duration(history.duration.count() > 0 ? history.duration.count() : std::numeric_limits<std::int64_t>::max()),
          slots(power_of_two_at_least(capacity)) {}
    std::size_t capacity;   // the most entries kept
    std::int64_t duration;  // in nanoseconds; a zero or negative History::duration keeps by capacity alone
    // A power of two of them, so that an offset wraps by a mask (and the slot after any slot
    // is in the ring).
    std::vector<Slot> slots;
  };

  /// What a reader reads of a history, in the history itself and on one cache line (of the
  /// FrameTree holding it): the seqlock's counter, where the entries are in the ring, the
  /// proportion that guesses an entry's offset, and the ring. Eight 64-bit words, so that the
  /// headers of a run of eight edges are read as vectors and transposed (read_rows), the
  /// word of each field the same in every header.
  struct alignas(64) Header {
    std::atomic<std::uint64_t> sequence{0};
    std::atomic<std::size_t> size{0};
    std::atomic<std::size_t> begin{0};      // the oldest entry's slot
    std::atomic<std::int64_t> oldest{0};    // the oldest entry's stamp
    std::atomic<double> entries_per_ns{0};  // (size - 1) / (newest - oldest), 0 below two entries
    Slot* slots = nullptr;                  // storage->slots.data()
    std::size_t ring_mask = 0;              // storage->slots.size() - 1
    Storage* storage = nullptr;
  };
  enum HeaderWord : int { sequence_word, size_word, begin_word, oldest_word, rate_word, slots_word, ring_mask_word };

  /// Moves other's header here (not while other threads use either).
  void take(TransformHistory& other) noexcept {
    Header& from = other.header_;
    header_.sequence.store(from.sequence.load(std::memory_order_relaxed), std::memory_order_relaxed);
    header_.size.store(from.size.load(std::memory_order_relaxed), std::memory_order_relaxed);
    header_.begin.store(from.begin.load(std::memory_order_relaxed), std::memory_order_relaxed);
    header_.oldest.store(from.oldest.load(std::memory_order_relaxed), std::memory_order_relaxed);
    header_.entries_per_ns.store(from.entries_per_ns.load(std::memory_order_relaxed), std::memory_order_relaxed);
    header_.slots = from.slots;
    header_.ring_mask = from.ring_mask;
    header_.storage = from.storage;
    from.slots = nullptr;
    from.storage = nullptr;
  }

  /// The first guess of the offset of the last entry at or before `stamp`, in proportion to
  /// the time: the writer keeps the oldest stamp and the entries per nanosecond beside the
  /// counter, so that the guess is a multiplication (no division, and no load of the ring's
  /// ends before the guessed entry's). An offset below `last`; 0 where the proportion is not
  /// (a stamp outside the history, values of different writes, NaN).
  static std::size_t proportional_guess(const Header& header, std::int64_t stamp, std::size_t last) noexcept {
    const double scaled = elapsed(header.oldest.load(std::memory_order_acquire), stamp) *
                          header.entries_per_ns.load(std::memory_order_acquire);
    return ((scaled >= 0.0) & (scaled < static_cast<double>(last))) ? static_cast<std::size_t>(scaled) : 0;
  }

  /// A history's bracket of a stamp as bracket_all's first pass guesses it: its counter (into
  /// `sequence`), whether the history is as usual (no write under way, two entries or more),
  /// and the guessed entry and the slot after it (its neighbour in a usual history, where the
  /// guess is below the newest entry).
  struct GuessedBracket {
    const Slot* at;
    const Slot* next;
    bool usual;
  };
  RTF_ALWAYS_INLINE static GuessedBracket guess_bracket(const Header& header, std::int64_t stamp,
                                                        std::uint64_t& sequence) noexcept {
    sequence = header.sequence.load(std::memory_order_acquire);
    const std::size_t size = header.size.load(std::memory_order_acquire);
    Window entries{header.slots, header.ring_mask, header.begin.load(std::memory_order_acquire)};
    // The reads stay in the ring whatever begin and size are, even from different writes
    // (what they give is then not used). Bitwise &: no branch a condition.
    const bool usual = ((sequence & 1) == 0) & (size >= 2);
    const std::size_t guess = proportional_guess(header, stamp, usual ? size - 1 : 0);
    return {&entries[guess], &entries[guess + 1], usual};
  }

  Header header_;
};

/// A rotation matrix and translation as a stamped pose.
template <class Scalar>
StampedPose<Scalar> to_stamped_pose(const Eigen::Matrix<Scalar, 3, 3>& r, const Eigen::Matrix<Scalar, 3, 1>& d,
                                    std::int64_t stamp) {
  const Eigen::Quaternion<Scalar> q = quaternion_from_matrix(r);
  StampedPose<Scalar> p;
  p.stamp = stamp;
  p.pose.q[0] = q.w();
  p.pose.q[1] = q.x();
  p.pose.q[2] = q.y();
  p.pose.q[3] = q.z();
  for (int i = 0; i < 3; ++i) p.pose.d[i] = d(i);
  return p;
}

}  // namespace detail
}  // namespace rtf
