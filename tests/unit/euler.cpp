// Tests for rtf/euler.hpp and rtf/detail/euler.hpp through Rotation: all 12 axis sequences, intrinsic
// and extrinsic, both solutions, canonical ranges, gimbal lock and its neighbourhood.
#include <rtf/compose.hpp>
#include <rtf/motion.hpp>
#include <rtf/rotation.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using rtf::Axis;
using R = rtf::Rotation<World, Body>;

namespace {

Eigen::Matrix3d basic(char axis, double angle) {
  return axis == 'x' ? lecture_rx(angle) : axis == 'y' ? lecture_ry(angle) : lecture_rz(angle);
}

// One entry per sequence, with the generic functions instantiated for it.
struct Sequence {
  std::string name;  // "intrinsic_zyz", ...
  bool intrinsic;
  std::array<char, 3> axes;
  std::function<R(double, double, double)> from_euler;
  std::function<rtf::EulerAngles<double>(const R&)> to_euler;
  std::function<rtf::EulerAngles<float>(const rtf::Rotation<World, Body, float>&)> to_euler_float;
  bool proper() const { return axes[0] == axes[2]; }
  // R for these angles, from the lecture's basic matrices in the documented order.
  Eigen::Matrix3d expected(double a1, double a2, double a3) const {
    return intrinsic ? basic(axes[0], a1) * basic(axes[1], a2) * basic(axes[2], a3)
                     : basic(axes[2], a3) * basic(axes[1], a2) * basic(axes[0], a1);
  }
};

constexpr char name_of(Axis a) { return a == Axis::x ? 'x' : a == Axis::y ? 'y' : 'z'; }

template <class Seq>
Sequence make_sequence() {
  Sequence s;
  s.axes = {name_of(Seq::axes[0]), name_of(Seq::axes[1]), name_of(Seq::axes[2])};
  s.intrinsic = Seq::is_intrinsic;
  s.name = std::string(s.intrinsic ? "intrinsic_" : "extrinsic_") + s.axes[0] + s.axes[1] + s.axes[2];
  s.from_euler = [](double a, double b, double c) { return R::from_euler<Seq>(a, b, c); };
  s.to_euler = [](const R& r) { return r.to_euler<Seq>(); };
  s.to_euler_float = [](const rtf::Rotation<World, Body, float>& r) { return r.template to_euler<Seq>(); };
  return s;
}

template <Axis A, Axis B, Axis C>
void add_both(std::vector<Sequence>& out) {
  out.push_back(make_sequence<rtf::intrinsic<A, B, C>>());
  out.push_back(make_sequence<rtf::extrinsic<A, B, C>>());
}

const std::vector<Sequence>& all_sequences() {
  static const std::vector<Sequence> all = [] {
    std::vector<Sequence> s;
    add_both<Axis::x, Axis::y, Axis::z>(s);
    add_both<Axis::x, Axis::z, Axis::y>(s);
    add_both<Axis::y, Axis::x, Axis::z>(s);
    add_both<Axis::y, Axis::z, Axis::x>(s);
    add_both<Axis::z, Axis::x, Axis::y>(s);
    add_both<Axis::z, Axis::y, Axis::x>(s);
    add_both<Axis::x, Axis::y, Axis::x>(s);
    add_both<Axis::x, Axis::z, Axis::x>(s);
    add_both<Axis::y, Axis::x, Axis::y>(s);
    add_both<Axis::y, Axis::z, Axis::y>(s);
    add_both<Axis::z, Axis::x, Axis::z>(s);
    add_both<Axis::z, Axis::y, Axis::z>(s);
    return s;
  }();
  return all;
}

bool in_canonical_range(const Sequence& s, const std::array<double, 3>& a) {
  const bool outer = a[0] > -pi && a[0] <= pi && a[2] > -pi && a[2] <= pi;
  const bool middle = s.proper() ? (a[1] >= 0 && a[1] <= pi) : (a[1] >= -pi / 2 && a[1] <= pi / 2);
  return outer && middle;
}

}  // namespace

TEST_CASE("euler: the 24 sequences are 24 different conventions") {
  // For generic angles every sequence type gives its own rotation: two sequences that rtf
  // mapped to the same product (an intrinsic read as the extrinsic, two axes swapped) would
  // give the same matrix here.
  const double a = 0.3, b = 0.7, c = 1.1;
  const auto& all = all_sequences();
  REQUIRE(all.size() == 24);
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      CAPTURE(all[i].name, all[j].name);
      CHECK(max_abs_diff(all[i].from_euler(a, b, c).matrix(), all[j].from_euler(a, b, c).matrix()) > 1e-3);
    }
  }
}

TEST_CASE("euler: from_euler applies the angles in the documented order") {
  Random random;
  for (const Sequence& s : all_sequences()) {
    CAPTURE(s.name);
    for (int i = 0; i < 20; ++i) {
      const double a = random.angle(), b = random.angle(), c = random.angle();
      CHECK(max_abs_diff(s.from_euler(a, b, c).matrix(), s.expected(a, b, c)) < 1e-15);
    }
  }
}

TEST_CASE("euler: the aliases are the lecture's Euler angles and roll-pitch-yaw") {
  const double phi = 0.4, theta = 1.1, psi = -2.3;
  // euler_zyz: R = Rz(phi) Ry(theta) Rz(psi), about current axes.
  const R zyz = R::from_euler<rtf::euler_zyz>(phi, theta, psi);
  CHECK(max_abs_diff(zyz.matrix(), lecture_rz(phi) * lecture_ry(theta) * lecture_rz(psi)) < 1e-15);
  // The lecture's printed closed form of that product.
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta), cp = std::cos(psi),
               sp = std::sin(psi);
  Eigen::Matrix3d closed;
  // clang-format off: one matrix row per line
  closed << cf * ct * cp - sf * sp, -cf * ct * sp - sf * cp, cf * st, sf * ct * cp + cf * sp, -sf * ct * sp + cf * cp,
      sf * st, -st * cp, st * sp, ct;
  // clang-format on
  CHECK(max_abs_diff(zyz.matrix(), closed) < 1e-15);
  // rpy (x angle psi, y angle theta, z angle phi): R = Rz(phi) Ry(theta) Rx(psi).
  const R xyz = R::from_euler<rtf::rpy>(psi, theta, phi);
  Eigen::Matrix3d closed_rpy;
  // clang-format off: one matrix row per line
  closed_rpy << cf * ct, -sf * cp + cf * st * sp, sf * sp + cf * st * cp, sf * ct, cf * cp + sf * st * sp,
      -cf * sp + sf * st * cp, -st, ct * sp, ct * cp;
  // clang-format on
  CHECK(max_abs_diff(xyz.matrix(), closed_rpy) < 1e-15);
  // Yaw-pitch-roll about fixed axes equals roll-pitch-yaw about current axes, reversed.
  CHECK(max_abs_diff(xyz.matrix(), R::from_euler<rtf::intrinsic<Axis::z, Axis::y, Axis::x>>(phi, theta, psi).matrix()) <
        1e-15);
  // ... and equals the same steps composed about fixed axes.
  const auto composed = rtf::compose<World, Body>(rtf::fixed(rtf::rot_x(psi)), rtf::fixed(rtf::rot_y(theta)),
                                                  rtf::fixed(rtf::rot_z(phi)));
  CHECK(max_abs_diff(xyz.matrix(), composed.matrix()) < 1e-15);
}

TEST_CASE("euler: reference angles for all 24 sequences (scipy, cross-checked with transforms3d)") {
  const auto rotations = reference_rotations();
  const auto triples = reference_euler();
  REQUIRE(triples.size() > 7000);
  std::size_t matched = 0;
  for (const Sequence& s : all_sequences()) {
    for (const auto& ref : triples) {
      if (ref.sequence != s.name) continue;
      ++matched;
      const Eigen::Matrix3d& m = rotations[ref.rotation].matrix;
      const auto e = s.to_euler(R::from_matrix(m, 1e-12));
      CAPTURE(s.name, ref.rotation);
      CHECK_FALSE(e.gimbal_lock);
      for (std::size_t k = 0; k < 3; ++k) CHECK(wrapped_difference(e.angles[k], ref.angles[k]) < 1e-10);
      CHECK(max_abs_diff(s.from_euler(ref.angles[0], ref.angles[1], ref.angles[2]).matrix(), m) < 1e-12);
    }
  }
  CHECK(matched == triples.size());
}

TEMPLATE_TEST_CASE("euler: round trips on 2000 random rotations for every sequence", "", float, double) {
  using S = TestType;
  const double matrix_tol = std::is_same_v<S, float> ? 1e-5 : 1e-12;
  const double angle_tol = std::is_same_v<S, float> ? 1e-5 : 1e-10;
  Random random;
  // 48,000 cases per scalar type; the fuzz harness (tests/fuzz/euler.cpp) draws further ones.
  const int samples = 2000;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Matrix3d m = random.rotation();
    for (const Sequence& s : all_sequences()) {
      std::array<double, 3> got{}, alt{};
      bool lock = false;
      if constexpr (std::is_same_v<S, float>) {
        const auto e = s.to_euler_float(rtf::Rotation<World, Body, float>(rtf::detail::trusted, m.cast<float>()));
        for (std::size_t k = 0; k < 3; ++k) got[k] = e.angles[k], alt[k] = e.alternate[k];
        lock = e.gimbal_lock;
      } else {
        const auto e = s.to_euler(R(rtf::detail::trusted, m));
        got = e.angles, alt = e.alternate, lock = e.gimbal_lock;
      }
      CAPTURE(s.name, i);
      CHECK(in_canonical_range(s, got));
      // R -> angles -> R, for both solutions.
      CHECK(max_abs_diff(s.expected(got[0], got[1], got[2]), m) <= matrix_tol);
      CHECK(max_abs_diff(s.expected(alt[0], alt[1], alt[2]), m) <= matrix_tol);
      // angles -> R -> angles (away from lock, where the angles are unique in range).
      const double distance = s.proper() ? std::sin(got[1]) : std::cos(got[1]);
      if (!lock && distance > 1e-3) {
        const auto r2 = s.to_euler(s.from_euler(got[0], got[1], got[2]));
        for (std::size_t k = 0; k < 3; ++k) CHECK(wrapped_difference(r2.angles[k], got[k]) <= angle_tol);
      }
    }
  }
}

TEST_CASE("euler: at and near gimbal lock, exact solutions and the determined combination") {
  Random random;
  const std::vector<double> offsets{0.0, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
  for (const Sequence& s : all_sequences()) {
    const std::vector<double> singular =
        s.proper() ? std::vector<double>{0.0, pi} : std::vector<double>{-pi / 2, pi / 2};
    for (double lock_value : singular) {
      for (double offset : offsets) {
        for (double side : {1.0, -1.0}) {
          const double middle = lock_value + side * offset;
          if (s.proper() ? (middle < 0 || middle > pi) : (middle < -pi / 2 || middle > pi / 2)) continue;
          const double a1 = random.angle(), a3 = random.angle();
          CAPTURE(s.name, lock_value, offset, side, a1, a3);
          const R r = s.from_euler(a1, middle, a3);
          const auto e = s.to_euler(r);
          // R is reproduced exactly, by both solutions.
          CHECK(max_abs_diff(s.from_euler(e.angles[0], e.angles[1], e.angles[2]).matrix(), r.matrix()) < 1e-12);
          CHECK(max_abs_diff(s.from_euler(e.alternate[0], e.alternate[1], e.alternate[2]).matrix(), r.matrix()) <
                1e-12);
          CHECK(std::abs(e.angles[1] - middle) < 1e-10);
          CHECK(in_canonical_range(s, e.angles));
          // The combination R determines: from the exact-lock classification at this value.
          const auto at_lock = s.to_euler(s.from_euler(0.3, lock_value, 0.2));
          REQUIRE(at_lock.gimbal_lock);
          const double sign = at_lock.lock == rtf::EulerLock::sum ? 1.0 : -1.0;
          CHECK(wrapped_difference(e.angles[0] + sign * e.angles[2], a1 + sign * a3) < 1e-10);
          if (offset == 0.0) {
            CHECK(e.gimbal_lock);
            CHECK(e.angles[2] == 0.0);
            CHECK(e.alternate == e.angles);
            CHECK(e.lock != rtf::EulerLock::none);
          } else {
            CHECK_FALSE(e.gimbal_lock);
            CHECK(e.lock == rtf::EulerLock::none);
          }
        }
      }
    }
  }
}

TEST_CASE("euler: which combination is determined in lock, by hand") {
  // z-y-z at theta = 0: Rz(phi + psi) (the lecture: phi + psi); at theta = pi: phi - psi.
  CHECK(R::from_euler<rtf::euler_zyz>(0.5, 0.0, 0.25).to_euler<rtf::euler_zyz>().lock == rtf::EulerLock::sum);
  const auto at_pi = R::from_euler<rtf::euler_zyz>(0.5, pi, 0.25).to_euler<rtf::euler_zyz>();
  CHECK(at_pi.lock == rtf::EulerLock::difference);
  CHECK(at_pi.angles[0] == Approx(0.25));  // phi - psi = 0.25 with psi = 0
  // rpy, Rz(c) Ry(+pi/2) Rx(a) = Rz(c - a) Ry(pi/2): the difference; at -pi/2 the sum.
  const auto up = R::from_euler<rtf::rpy>(0.5, pi / 2, 0.25).to_euler<rtf::rpy>();
  CHECK(up.lock == rtf::EulerLock::difference);
  CHECK(up.angles[2] == 0.0);
  CHECK(up.angles[0] == Approx(0.25));  // a1 - a3 = 0.5 - 0.25, a3 set to 0
  const auto down = R::from_euler<rtf::rpy>(0.5, -pi / 2, 0.25).to_euler<rtf::rpy>();
  CHECK(down.lock == rtf::EulerLock::sum);
  CHECK(down.angles[0] == Approx(0.75));
}

TEST_CASE("euler: the alternate solution is the documented other branch") {
  const auto e = R::from_euler<rtf::euler_zyz>(0.4, 1.1, -2.3).to_euler<rtf::euler_zyz>();
  CHECK(e.angles[0] == Approx(0.4));
  CHECK(e.angles[1] == Approx(1.1));
  CHECK(e.angles[2] == Approx(-2.3));
  CHECK(e.alternate[0] == Approx(0.4 - pi));
  CHECK(e.alternate[1] == Approx(-1.1));
  CHECK(e.alternate[2] == Approx(-2.3 + pi));
  const auto t = R::from_euler<rtf::rpy>(0.4, 1.1, -2.3).to_euler<rtf::rpy>();
  CHECK(t.alternate[0] == Approx(0.4 - pi));
  CHECK(t.alternate[1] == Approx(pi - 1.1));
  CHECK(t.alternate[2] == Approx(-2.3 + pi));
}

TEST_CASE("euler: NaN or Inf angles are rejected") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(R::from_euler<rtf::rpy>(nan, 0, 0), rtf::InvalidArgument);
  CHECK_THROWS_AS(R::from_euler<rtf::euler_zyz>(0, std::numeric_limits<double>::infinity(), 0), rtf::InvalidArgument);
  CHECK_THROWS_AS(R::from_euler<rtf::rpy>(std::array<double, 3>{0, 0, nan}), rtf::InvalidArgument);
}

TEST_CASE("euler: the angles print in their order, with the lock when there is one") {
  std::ostringstream os;
  os << R::from_euler<rtf::rpy>(0.1, 0.2, 0.3).to_euler<rtf::rpy>();
  CHECK(os.str() == "EulerAngles(0.1, 0.2, 0.3 rad)");
  // Pitch at +pi/2: roll and yaw turn about the same axis, only roll - yaw is determined
  // (the lock says which).
  const auto locked = R::from_euler<rtf::rpy>(0.5, pi / 2, 0.0).to_euler<rtf::rpy>();
  REQUIRE(locked.gimbal_lock);
  std::ostringstream lock_text;
  lock_text << locked;
  CHECK(lock_text.str().find(locked.lock == rtf::EulerLock::difference
                                 ? "only a1 - a3 determined"
                                 : "only a1 + a3 determined") != std::string::npos);
}

TEST_CASE("euler: roll, pitch and yaw by name, for rpy and its intrinsic twin z-y-x") {
  // REP 103: roll about x, pitch about y, yaw about z; R = Rz(yaw) Ry(pitch) Rx(roll) either way.
  const double roll = 0.3, pitch = -0.4, yaw = 2.5;
  const R r = rtf::rot_z<World>(yaw) * rtf::rot_y<World>(pitch) * rtf::rot_x<World>(roll) * R::identity();
  const auto fixed = r.to_euler<rtf::rpy>();
  STATIC_REQUIRE(std::is_same_v<decltype(fixed)::sequence, rtf::rpy>);
  CHECK(fixed.roll() == Approx(roll).margin(1e-15));
  CHECK(fixed.pitch() == Approx(pitch).margin(1e-15));
  CHECK(fixed.yaw() == Approx(yaw).margin(1e-15));
  const auto current = r.to_euler<rtf::intrinsic<Axis::z, Axis::y, Axis::x>>();
  CHECK(current.angles[0] == Approx(yaw).margin(1e-15));  // in the order of application
  CHECK(current.roll() == fixed.roll());
  CHECK(current.pitch() == fixed.pitch());
  CHECK(current.yaw() == fixed.yaw());
  // The named result is an EulerAngles<Scalar>, and prints as one.
  const rtf::EulerAngles<double> plain = fixed;
  CHECK(plain.angles == fixed.angles);
  std::ostringstream os;
  os << fixed;
  CHECK(os.str() == "EulerAngles(0.3, -0.4, 2.5 rad)");
}
