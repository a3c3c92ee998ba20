// FrameTree's concurrency rule, exercised: one thread sets a dynamic edge 1e5 times while two
// threads look it up, and every lookup must be a transform that was set or the interpolation
// of two that were (the edge turns and moves at constant rates, so both are known exactly).
// Built also with ThreadSanitizer (the ci-thread preset), where any data race fails it.
#include <rtf/motion.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "catch.hpp"
#include "dynamic_chain.hpp"

namespace {

RTF_FRAME(World);
RTF_FRAME(Odom);
RTF_FRAME(Base);

using Tree = rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Base>>;

constexpr int updates = 100000;
constexpr std::int64_t step_ns = 1000000;  // stamps 1 ms apart
constexpr double speed = 0.5;              // m/s along x of Odom
constexpr double turn_rate = 0.1;          // rad/s about z of Odom

/// The edge at `ns` nanoseconds: translation speed * t, rotation turn_rate * t about z.
rtf::Transform<Odom, Base> edge_at(std::int64_t ns) {
  const double t = static_cast<double>(ns) * 1e-9;
  return (rtf::trans_x<Odom>(speed * t) * rtf::rot_z<Odom>(turn_rate * t)).relabel<Odom, Base>();
}

struct Reads {
  long found = 0;
  long evicted = 0;  // the stamp left the history before the lookup (a miss the rule allows)
  long wrong = 0;
};

/// Until `done`: looks up To <- From in `tree` `offset_ns` before the latest time its path's
/// edges have, and counts the lookups equal to expected(stamp) to 1e-12, the others, and the
/// stamps the history no longer holds.
template <class To, class From, class FrameTree, class Expected>
void read_until(const FrameTree& tree, const std::atomic<bool>& done, std::int64_t offset_ns, Expected expected,
                Reads& reads) {
  while (!done.load(std::memory_order_relaxed)) {
    const auto latest = tree.template latest_common_time<To, From>();
    if (!latest) continue;
    const std::int64_t stamp = latest->time_since_epoch().count() - offset_ns;
    const auto t = tree.template try_get<To, From>(rtf::TimePoint(std::chrono::nanoseconds(stamp)));
    if (!t) {
      ++reads.evicted;
    } else if (t->is_approx(expected(stamp), 1e-12)) {
      ++reads.found;
    } else {
      ++reads.wrong;
    }
  }
}

/// Two readers of To <- From in `tree` (read_until, `offset_ns[0]` and `offset_ns[1]` before
/// the latest time) while `write` runs on this thread; then checks that no read was wrong and
/// that the readers ran alongside the writer, not after it.
template <class To, class From, class FrameTree, class Expected, class Write>
void read_while_writing(const FrameTree& tree, const std::int64_t (&offset_ns)[2], Expected expected, Write write) {
  std::atomic<bool> done{false};
  Reads first, second;
  std::thread a([&] { read_until<To, From>(tree, done, offset_ns[0], expected, first); });
  std::thread b([&] { read_until<To, From>(tree, done, offset_ns[1], expected, second); });
  write();
  done = true;
  a.join();
  b.join();
  CHECK(first.wrong == 0);
  CHECK(second.wrong == 0);
  CHECK(first.found + second.found > 100);
}

}  // namespace

TEST_CASE("frame tree: readers of a dynamic edge set by another thread see only set or interpolated transforms") {
  Tree tree(rtf::History{512, std::chrono::seconds(10)});
  tree.set((rtf::trans_z<World>(1.0) * rtf::rot_x<World>(0.2)).relabel<World, Odom>());
  tree.set(edge_at(0), rtf::TimePoint(std::chrono::nanoseconds(0)));
  const rtf::Transform<World, Odom> world_odom = tree.get<World, Odom>();

  const auto expected = [&](std::int64_t stamp) { return world_odom * edge_at(stamp); };
  // Half a step before the newest entries (an interpolation between two of them), and further back.
  read_while_writing<World, Base>(tree, {step_ns / 2, 7 * step_ns + step_ns / 4}, expected, [&] {
    for (int i = 1; i <= updates; ++i) {
      const std::int64_t ns = std::int64_t(i) * step_ns;
      // Every tenth update is out of order: the one after it first.
      if (i % 10 == 1 && i < updates) {
        CHECK(tree.set(edge_at(ns + step_ns), rtf::TimePoint(std::chrono::nanoseconds(ns + step_ns))));
      }
      if (i % 10 != 2) CHECK(tree.set(edge_at(ns), rtf::TimePoint(std::chrono::nanoseconds(ns))));
    }
  });
  // After the writer: the last half second, from the tree as it was left.
  const auto last = tree.get<World, Base>(rtf::TimePoint(std::chrono::nanoseconds(updates * step_ns - step_ns / 2)));
  CHECK(last.is_approx(world_odom * edge_at(updates * step_ns - step_ns / 2), 1e-12));
}

namespace {

RTF_FRAME(Arm);
RTF_FRAME(Tool);

using Chain = rtf::FrameTree<rtf::DynamicEdge<World, Odom>, rtf::DynamicEdge<Odom, Base>, rtf::DynamicEdge<Base, Arm>,
                             rtf::Edge<Arm, Tool>>;

/// The three dynamic edges at `ns`, each a screw at its own constant rates (so that the
/// interpolation of two entries is exact), about and along different axes.
rtf::Transform<World, Odom> world_odom_at(std::int64_t ns) {
  const double t = static_cast<double>(ns) * 1e-9;
  return (rtf::trans_y<World>(0.2 * t) * rtf::rot_x<World>(0.3 * t)).relabel<World, Odom>();
}
rtf::Transform<Base, Arm> base_arm_at(std::int64_t ns) {
  const double t = static_cast<double>(ns) * 1e-9;
  return (rtf::trans_z<Base>(-0.1 * t) * rtf::rot_y<Base>(0.7 * t)).relabel<Base, Arm>();
}

}  // namespace

TEST_CASE("frame tree: readers of a chain of dynamic edges set by another thread see only consistent transforms") {
  // A lookup through a chain reads its edges side by side and reads again any edge whose
  // history changed under it: each edge must still come out as set or interpolated.
  Chain chain(rtf::History{512, std::chrono::seconds(10)});
  const rtf::Transform<Arm, Tool> arm_tool = (rtf::trans_x<Arm>(0.3) * rtf::rot_z<Arm>(0.4)).relabel<Arm, Tool>();
  chain.set(arm_tool);
  const rtf::TimePoint zero(std::chrono::nanoseconds(0));
  chain.set(world_odom_at(0), zero);
  chain.set(edge_at(0), zero);
  chain.set(base_arm_at(0), zero);

  const auto expected = [&](std::int64_t stamp) {
    return world_odom_at(stamp) * edge_at(stamp) * base_arm_at(stamp) * arm_tool;
  };
  read_while_writing<World, Tool>(chain, {step_ns / 3, 5 * step_ns + step_ns / 5}, expected, [&] {
    for (int i = 1; i <= updates; ++i) {
      const std::int64_t ns = std::int64_t(i) * step_ns;
      const rtf::TimePoint stamp{std::chrono::nanoseconds(ns)};
      // The edges in turn, so that a reader often finds one of them a step ahead of the others.
      CHECK(chain.set(world_odom_at(ns), stamp));
      CHECK(chain.set(edge_at(ns), stamp));
      CHECK(chain.set(base_arm_at(ns), stamp));
    }
  });
}

namespace {

// A run of seven dynamic edges D0 -> D1 -> ... -> D7 (dynamic_chain.hpp), interpolated in
// eight lanes (read a slot at a time where the build has AVX-512: tests/tree_rows builds this
// file so).
using namespace rtf_test;

using Run = DynamicChain<7>;

/// Edge k (Parent -> Child) at `ns`: a screw at its own constant rates, along x, y or z and
/// about another axis.
template <class Parent, class Child>
rtf::Transform<Parent, Child> screw_at(int k, std::int64_t ns) {
  const double t = static_cast<double>(ns) * 1e-9, v = 0.05 * (k + 1), w = 0.3 - 0.04 * k;
  switch (k % 3) {
    case 0:
      return (rtf::trans_x<Parent>(v * t) * rtf::rot_z<Parent>(w * t)).template relabel<Parent, Child>();
    case 1:
      return (rtf::trans_y<Parent>(v * t) * rtf::rot_x<Parent>(w * t)).template relabel<Parent, Child>();
    default:
      return (rtf::trans_z<Parent>(v * t) * rtf::rot_y<Parent>(w * t)).template relabel<Parent, Child>();
  }
}

}  // namespace

TEST_CASE("frame tree: readers of a run of seven dynamic edges set by another thread see only consistent transforms") {
  Run run(rtf::History{256, std::chrono::seconds(10)});
  const auto set_all = [&](std::int64_t ns) {
    const rtf::TimePoint stamp{std::chrono::nanoseconds(ns)};
    bool kept = run.set(screw_at<D0, D1>(0, ns), stamp);
    kept &= run.set(screw_at<D1, D2>(1, ns), stamp);
    kept &= run.set(screw_at<D2, D3>(2, ns), stamp);
    kept &= run.set(screw_at<D3, D4>(3, ns), stamp);
    kept &= run.set(screw_at<D4, D5>(4, ns), stamp);
    kept &= run.set(screw_at<D5, D6>(5, ns), stamp);
    kept &= run.set(screw_at<D6, D7>(6, ns), stamp);
    return kept;
  };
  set_all(0);
  const auto expected = [](std::int64_t stamp) {
    return screw_at<D0, D1>(0, stamp) * screw_at<D1, D2>(1, stamp) * screw_at<D2, D3>(2, stamp) *
           screw_at<D3, D4>(3, stamp) * screw_at<D4, D5>(4, stamp) * screw_at<D5, D6>(5, stamp) *
           screw_at<D6, D7>(6, stamp);
  };
  // Each edge's entries are set in turn, so that a reader often finds some edges a step ahead.
  read_while_writing<D0, D7>(run, {step_ns / 3, 9 * step_ns + step_ns / 7}, expected, [&] {
    for (int i = 1; i <= updates / 4; ++i) CHECK(set_all(std::int64_t(i) * step_ns));
  });
}
