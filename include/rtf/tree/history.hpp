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
#include <memory>
#include <type_traits>

#include "rtf/detail/quaternion.hpp"

namespace rtf {

/// The stamp of a transform: nanoseconds of the system clock since its epoch, the type of
/// tf2::TimePoint (ROS 2) and the resolution of ROS's time stamps.
using TimePoint = std::chrono::time_point<std::chrono::system_clock, std::chrono::nanoseconds>;

/// What a dynamic edge keeps: at most `capacity` transforms, and none stamped more than
/// `duration` before its newest one (tf2 keeps 10 s by default; a zero or negative duration
/// keeps by capacity alone). The capacity is allocated once, when the tree is built.
struct History {
  std::size_t capacity = 1024;
  std::chrono::nanoseconds duration = std::chrono::seconds(10);
};

namespace detail {

/// A stamped rigid motion as a history stores it: the unit quaternion (w, x, y, z) of the
/// rotation and the translation.
template <class Scalar>
struct StampedPose {
  std::int64_t stamp = 0;  // nanoseconds since the epoch
  Scalar q[4] = {Scalar(1), Scalar(0), Scalar(0), Scalar(0)};
  Scalar d[3] = {Scalar(0), Scalar(0), Scalar(0)};
};

/// The pose at a stamp, or why there is none: the history is empty, or the stamp is before
/// its oldest entry or after its newest (whose stamps are then given).
template <class Scalar>
struct HistoryLookup {
  enum class Miss { none, empty, before, after };
  Miss miss = Miss::none;
  StampedPose<Scalar> pose;
  std::int64_t oldest = 0;
  std::int64_t newest = 0;
};

/// The weight of the far end in a spherical linear interpolation, sin(t theta) / sin(theta),
/// from y = cos(theta) - 1 by Eberly's series (A Fast and Accurate Algorithm for Computing
/// SLERP, Journal of Graphics, GPU, and Game Tools 15(3), 2011): the sum of a_i y^i with
/// a_0 = t and a_i = a_(i-1) (t^2 - i^2) / (i (2 i + 1)). For theta <= 0.59 (y >= -0.17),
/// fourteen terms are within a few ulp of the sines (tests/unit/frame_tree.cpp checks them
/// against long double), at a fraction of their cost.
inline constexpr double slerp_series_limit = -0.17;
template <class Scalar>
Scalar slerp_weight_series(Scalar t, Scalar y) noexcept {
  // 1 / (i (2 i + 1)) for i = 1..14, rounded once (a multiplication instead of a division per term).
  constexpr double reciprocal[14] = {1.0 / 3,   1.0 / 10,  1.0 / 21,  1.0 / 36,  1.0 / 55,  1.0 / 78,  1.0 / 105,
                                     1.0 / 136, 1.0 / 171, 1.0 / 210, 1.0 / 253, 1.0 / 300, 1.0 / 351, 1.0 / 406};
  const Scalar t2 = t * t;
  Scalar a = t, power = Scalar(1), sum = t;
  for (int i = 1; i <= 14; ++i) {
    a *= (t2 - Scalar(i * i)) * Scalar(reciprocal[i - 1]);
    power *= y;
    sum += a * power;
  }
  return sum;
}

/// Spherical linear interpolation of unit quaternions along the shorter arc, and linear
/// interpolation of the translations, at fraction t of the way from a to b. The angle theta
/// between the quaternions comes from |a - b|^2 = 2 - 2 cos(theta) (accurate also where acos
/// of their dot product is not: nearly equal rotations, the usual case between consecutive
/// stamps); up to 0.59 the weights are the series above, beyond it the sines.
template <class Scalar>
StampedPose<Scalar> interpolate_poses(const StampedPose<Scalar>& a, const StampedPose<Scalar>& b, double t,
                                      std::int64_t stamp) noexcept {
  using std::atan2;
  using std::sin;
  using std::sqrt;
  Scalar qb[4] = {b.q[0], b.q[1], b.q[2], b.q[3]};
  if (a.q[0] * qb[0] + a.q[1] * qb[1] + a.q[2] * qb[2] + a.q[3] * qb[3] < Scalar(0)) {
    for (Scalar& c : qb) c = -c;
  }
  Scalar difference = 0;
  for (int i = 0; i < 4; ++i) difference += (a.q[i] - qb[i]) * (a.q[i] - qb[i]);
  const Scalar y = -difference / Scalar(2);  // cos(theta) - 1
  const Scalar ts = static_cast<Scalar>(t);
  Scalar wa, wb;
  if (y >= Scalar(slerp_series_limit)) {
    wa = slerp_weight_series(Scalar(1) - ts, y);
    wb = slerp_weight_series(ts, y);
  } else {
    Scalar sum = 0;
    for (int i = 0; i < 4; ++i) sum += (a.q[i] + qb[i]) * (a.q[i] + qb[i]);
    const Scalar theta = Scalar(2) * atan2(sqrt(difference), sqrt(sum));
    const Scalar s = sin(theta);
    wa = sin((Scalar(1) - ts) * theta) / s;
    wb = sin(ts * theta) / s;
  }
  StampedPose<Scalar> out;
  out.stamp = stamp;
  Scalar norm = 0;
  for (int i = 0; i < 4; ++i) {
    out.q[i] = wa * a.q[i] + wb * qb[i];
    norm += out.q[i] * out.q[i];
  }
  const Scalar inverse_norm = Scalar(1) / sqrt(norm);
  for (Scalar& c : out.q) c *= inverse_norm;
  for (int i = 0; i < 3; ++i) out.d[i] = a.d[i] + ts * (b.d[i] - a.d[i]);
  return out;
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
  explicit TransformHistory(History history) : state_(new State(history)) {}

  /// Inserts p in stamp order (out-of-order inserts allowed); an entry of the same stamp is
  /// replaced. Entries older than duration before the newest, and the oldest beyond
  /// capacity, are dropped. Returns false, and changes nothing, when p itself would be
  /// dropped at once (older than the history keeps).
  bool insert(const StampedPose<Scalar>& p) noexcept {
    const std::size_t size = state_->size.load(std::memory_order_relaxed);
    const std::size_t begin = state_->begin.load(std::memory_order_relaxed);
    if (size > 0) {
      const std::int64_t newest = state_->slots[index(begin, size - 1)].stamp.load(std::memory_order_relaxed);
      const std::int64_t oldest = state_->slots[begin].stamp.load(std::memory_order_relaxed);
      if (p.stamp < newest && newest - p.stamp > state_->duration) return false;
      if (size == state_->capacity && p.stamp < oldest) return false;
    }
    begin_write();
    // Position of p: after every entry stamped at or before it, scanning from the newest.
    std::size_t position = size;
    while (position > 0 && state_->slots[index(begin, position - 1)].stamp.load(std::memory_order_relaxed) > p.stamp) {
      --position;
    }
    if (position > 0 && state_->slots[index(begin, position - 1)].stamp.load(std::memory_order_relaxed) == p.stamp) {
      store(state_->slots[index(begin, position - 1)], p);
      end_write();
      return true;
    }
    std::size_t first = begin, count = size;
    if (count == state_->capacity) {  // drop the oldest (p is not older: checked above)
      first = index(first, 1);
      --count;
      --position;
    }
    for (std::size_t i = count; i > position; --i)
      copy(state_->slots[index(first, i - 1)], state_->slots[index(first, i)]);
    store(state_->slots[index(first, position)], p);
    ++count;
    // Drop what is now more than duration older than the newest.
    const std::int64_t newest = state_->slots[index(first, count - 1)].stamp.load(std::memory_order_relaxed);
    while (count > 1 && newest - state_->slots[first].stamp.load(std::memory_order_relaxed) > state_->duration) {
      first = index(first, 1);
      --count;
    }
    state_->begin.store(first, std::memory_order_release);
    state_->size.store(count, std::memory_order_release);
    end_write();
    return true;
  }

  /// The pose at `stamp`: an entry of that stamp, the interpolation between the two entries
  /// around it, or the reason there is none.
  HistoryLookup<Scalar> at(std::int64_t stamp) const noexcept {
    HistoryLookup<Scalar> result;
    StampedPose<Scalar> before, after;
    bool exact = false;
    read_consistently([&] {
      const std::size_t size = state_->size.load(std::memory_order_acquire);
      const std::size_t begin = state_->begin.load(std::memory_order_acquire);
      result.miss = HistoryLookup<Scalar>::Miss::none;
      if (!valid_range(begin, size)) {
        result.miss = HistoryLookup<Scalar>::Miss::empty;
        return;
      }
      result.oldest = stamp_of(begin, 0);
      result.newest = stamp_of(begin, size - 1);
      if (stamp < result.oldest) {
        result.miss = HistoryLookup<Scalar>::Miss::before;
      } else if (stamp > result.newest) {
        result.miss = HistoryLookup<Scalar>::Miss::after;
      } else {
        const std::size_t i = last_at_or_before(begin, size, stamp);
        before = load(state_->slots[index(begin, i)]);
        exact = before.stamp == stamp || i + 1 == size;
        if (!exact) after = load(state_->slots[index(begin, i + 1)]);
      }
    });
    if (result.miss == HistoryLookup<Scalar>::Miss::none) {
      if (exact || after.stamp <= before.stamp) {
        result.pose = before;
      } else {
        const double t = static_cast<double>(stamp - before.stamp) / static_cast<double>(after.stamp - before.stamp);
        result.pose = interpolate_poses(before, after, t, stamp);
      }
    }
    return result;
  }

  /// The newest stamp, if any entry.
  bool newest(std::int64_t& stamp) const noexcept {
    bool any = false;
    read_consistently([&] {
      const std::size_t size = state_->size.load(std::memory_order_acquire);
      const std::size_t begin = state_->begin.load(std::memory_order_acquire);
      any = valid_range(begin, size);
      if (any) stamp = stamp_of(begin, size - 1);
    });
    return any;
  }

 private:
  /// The reader's side of the seqlock: runs `read` (loads only) until it ran while no write
  /// was in progress and none began.
  template <class Read>
  void read_consistently(Read&& read) const noexcept {
    for (;;) {
      const std::uint64_t sequence = state_->sequence.load(std::memory_order_acquire);
      if ((sequence & 1) != 0) continue;
      read();
      if (state_->sequence.load(std::memory_order_relaxed) == sequence) return;
    }
  }

  /// Whether (begin, size), read while a write may have been under way, describe entries.
  bool valid_range(std::size_t begin, std::size_t size) const noexcept {
    return size > 0 && size <= state_->capacity && begin < state_->capacity;
  }

  /// The stamp of the entry `offset` after the oldest, as a reader loads it.
  std::int64_t stamp_of(std::size_t begin, std::size_t offset) const noexcept {
    return state_->slots[index(begin, offset)].stamp.load(std::memory_order_acquire);
  }

  /// The offset of the last entry stamped at or before `stamp` (stamp_of(begin, 0) <= stamp):
  /// the newest two first, where most lookups fall, else by bisection.
  std::size_t last_at_or_before(std::size_t begin, std::size_t size, std::int64_t stamp) const noexcept {
    std::size_t high = size - 1;
    if (stamp_of(begin, high) <= stamp) return high;
    std::size_t low =
        high > 0 && stamp_of(begin, high - 1) <= stamp ? high - 1 : 0;  // stamp(low) <= stamp < stamp(high)
    while (high - low > 1) {
      const std::size_t middle = low + (high - low) / 2;
      (stamp_of(begin, middle) <= stamp ? low : high) = middle;
    }
    return low;
  }

  struct Slot {
    std::atomic<std::int64_t> stamp{0};
    std::atomic<Scalar> value[7] = {};
  };

  /// The slot `offset` entries after slot `first` (both below the capacity), without a division.
  std::size_t index(std::size_t first, std::size_t offset) const noexcept {
    const std::size_t i = first + offset;
    return i >= state_->capacity ? i - state_->capacity : i;
  }

  void begin_write() noexcept {
    state_->sequence.store(state_->sequence.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  void end_write() noexcept {
    state_->sequence.store(state_->sequence.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

  static void store(Slot& slot, const StampedPose<Scalar>& p) noexcept {
    slot.stamp.store(p.stamp, std::memory_order_release);
    for (int i = 0; i < 4; ++i) slot.value[i].store(p.q[i], std::memory_order_release);
    for (int i = 0; i < 3; ++i) slot.value[4 + i].store(p.d[i], std::memory_order_release);
  }
  static StampedPose<Scalar> load(const Slot& slot) noexcept {
    StampedPose<Scalar> p;
    p.stamp = slot.stamp.load(std::memory_order_acquire);
    for (int i = 0; i < 4; ++i) p.q[i] = slot.value[i].load(std::memory_order_acquire);
    for (int i = 0; i < 3; ++i) p.d[i] = slot.value[4 + i].load(std::memory_order_acquire);
    return p;
  }
  static void copy(const Slot& from, Slot& to) noexcept { store(to, load(from)); }

  /// Everything a history holds, behind one pointer, so that the history (and a FrameTree
  /// holding it) can be moved (not while other threads use it).
  struct State {
    explicit State(History history)
        : capacity(history.capacity > 0 ? history.capacity : 1),
          duration(history.duration.count() > 0 ? history.duration.count() : std::numeric_limits<std::int64_t>::max()),
          slots(new Slot[capacity]) {}
    std::size_t capacity;
    std::int64_t duration;  // in nanoseconds; a zero or negative History::duration keeps by capacity alone
    std::unique_ptr<Slot[]> slots;
    std::atomic<std::size_t> begin{0};
    std::atomic<std::size_t> size{0};
    std::atomic<std::uint64_t> sequence{0};
  };
  std::unique_ptr<State> state_;
};

/// A rotation matrix and translation as a stamped pose, and back.
template <class Scalar>
StampedPose<Scalar> to_stamped_pose(const Eigen::Matrix<Scalar, 3, 3>& r, const Eigen::Matrix<Scalar, 3, 1>& d,
                                    std::int64_t stamp) {
  const Eigen::Quaternion<Scalar> q = quaternion_from_matrix(r);
  StampedPose<Scalar> p;
  p.stamp = stamp;
  p.q[0] = q.w();
  p.q[1] = q.x();
  p.q[2] = q.y();
  p.q[3] = q.z();
  for (int i = 0; i < 3; ++i) p.d[i] = d(i);
  return p;
}

}  // namespace detail
}  // namespace rtf
