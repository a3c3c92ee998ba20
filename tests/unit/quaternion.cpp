// Tests for rtf/detail/quaternion.hpp through Rotation: Hamilton quaternions, named
// storage orders, the canonical sign and Shepperd's four branches.
#include <rtf/rotation.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>

#include "catch.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using R = rtf::Rotation<World, Body>;

namespace {
// q and -q are the same rotation; compare up to that sign.
double quaternion_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(), (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff());
}
}  // namespace

TEST_CASE("quaternion: named storage orders are never confused") {
  // 90 degrees about z: (w, x, y, z) = (cos 45, 0, 0, sin 45).
  const double h = std::sqrt(0.5);
  const R from_wxyz = R::from_wxyz(h, 0, 0, h);
  const R from_xyzw = R::from_xyzw(0, 0, h, h);
  CHECK(max_abs_diff(from_wxyz.matrix(), lecture_rz(pi / 2)) < 1e-15);
  CHECK(from_wxyz == from_xyzw);
  CHECK(max_abs_diff(R::from_quaternion(Eigen::Quaterniond(h, 0, 0, h)).matrix(), lecture_rz(pi / 2)) < 1e-15);
  const Eigen::Quaterniond q = from_wxyz.to_quaternion();
  CHECK(q.w() == Approx(h));
  CHECK(q.z() == Approx(h));
}

TEST_CASE("quaternion: Hamilton convention, as Eigen's: v' = q v q*") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(random.rotation()).normalized();
    const Eigen::Vector3d v = random.vector();
    CHECK(max_abs_diff(R::from_quaternion(q).matrix() * v, q * v) < 1e-13);
    CHECK(max_abs_diff(R::from_quaternion(q).matrix(), q.toRotationMatrix()) < 1e-15);
  }
}

TEST_CASE("quaternion: to_quaternion is canonical, w >= 0") {
  Random random;
  for (int i = 0; i < 1000; ++i) {
    const R r(random.rotation());
    const Eigen::Quaterniond q = r.to_quaternion();
    CHECK(q.w() >= 0);
    CHECK(std::abs(q.norm() - 1) < 1e-15);
    CHECK(max_abs_diff(R::from_quaternion(q).matrix(), r.matrix()) < 1e-12);
  }
  // -q gives the same rotation and the same canonical quaternion back.
  const Eigen::Quaterniond q(-0.5, 0.5, -0.5, 0.5);
  const Eigen::Quaterniond canonical = R::from_quaternion(q).to_quaternion();
  CHECK(canonical.w() == Approx(0.5));
  CHECK(canonical.x() == Approx(-0.5));
}

TEST_CASE("quaternion: every Shepperd branch is exact, and so are ties") {
  struct Case {
    const char* what;
    Eigen::Matrix3d m;
  };
  Eigen::Matrix3d permutation;  // 120 degrees about (1,1,1): tr = R00 = R11 = R22 = 0
  permutation << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const Case cases[] = {
      {"trace largest", lecture_rx(0.3) * lecture_ry(0.2)},
      {"R00 largest", Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 0.2, 0.1).normalized()).toRotationMatrix()},
      {"R11 largest", Eigen::AngleAxisd(3.0, Eigen::Vector3d(0.1, 1, 0.2).normalized()).toRotationMatrix()},
      {"R22 largest", Eigen::AngleAxisd(3.0, Eigen::Vector3d(0.2, 0.1, 1).normalized()).toRotationMatrix()},
      {"tie of all four (120 degree axis permutation)", permutation},
      {"tie of two diagonals at pi", Eigen::AngleAxisd(pi, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix()},
      {"exactly pi about x", lecture_rx(pi)},
      {"identity", Eigen::Matrix3d::Identity()},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const R r = R::nearest(c.m);
    const Eigen::Quaterniond q = r.to_quaternion();
    CHECK(max_abs_diff(R::from_quaternion(q).matrix(), r.matrix()) < 1e-15);
    CHECK(quaternion_distance(q, Eigen::Quaterniond(r.matrix())) < 1e-15);
    CHECK(q.w() >= 0);
  }
  const Eigen::Quaterniond q = R(permutation).to_quaternion();
  CHECK(q.w() == Approx(0.5));
  CHECK(q.x() == Approx(0.5));
  CHECK(q.y() == Approx(0.5));
  CHECK(q.z() == Approx(0.5));
}

TEST_CASE("quaternion: the sign is scipy's canonical one, the first non-zero of (x, y, z) positive at w = 0") {
  // tests/data/quaternion_sign.csv: half turns about axes with zeros and signs in every
  // position, and rotations given with w < 0, each with Rotation.as_quat(canonical=True).
  const auto rows = read_csv("quaternion_sign.csv");
  REQUIRE(rows.size() == 42);
  int half_turns = 0;
  for (const auto& row : rows) {
    CAPTURE(row[0]);
    const auto number = [&](std::size_t i) { return std::stod(row[i]); };
    const R r = R::from_xyzw(number(1), number(2), number(3), number(4));
    const std::array<double, 4> xyzw = r.to_xyzw();
    const std::array<double, 4> wxyz = r.to_wxyz();
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK(std::abs(xyzw[i] - number(5 + i)) < 1e-15);
      CHECK(wxyz[(i + 1) % 4] == xyzw[i]);
    }
    if (number(4) == 0.0) ++half_turns;
  }
  CHECK(half_turns == 34);
  // The case a largest-component rule gets wrong: x = -0.6 is the first non-zero.
  const std::array<double, 4> q = R::from_xyzw(-0.6, 0.8, 0, 0).to_xyzw();
  CHECK(q[0] == Approx(0.6));
  CHECK(q[1] == Approx(-0.8));
  CHECK(q[3] == 0.0);
}

TEST_CASE("quaternion: round trips near 0 and pi and about special axes") {
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d(1, 1, 1).normalized(), Eigen::Vector3d(1, -2, 3).normalized()};
  for (const Eigen::Vector3d& k : axes) {
    for (double t : {0.0, 1e-12, 1e-9, 1e-6, pi / 2, pi - 1e-6, pi - 1e-9, pi}) {
      CAPTURE(k.transpose(), t);
      const Eigen::Quaterniond expected(std::cos(t / 2), std::sin(t / 2) * k.x(), std::sin(t / 2) * k.y(),
                                        std::sin(t / 2) * k.z());
      const R r = R::from_quaternion(expected);
      const Eigen::Quaterniond q = r.to_quaternion();
      CHECK(quaternion_distance(q, expected) < 1e-10);
      CHECK(max_abs_diff(R::from_quaternion(q).matrix(), r.matrix()) < 1e-12);
    }
  }
}

TEST_CASE("quaternion: reference quaternions (scipy, cross-checked with transforms3d)") {
  for (const auto& ref : reference_rotations()) {
    const R r = R::from_matrix(ref.matrix, 1e-12);
    const Eigen::Quaterniond q = r.to_quaternion();
    const Eigen::Quaterniond expected(ref.xyzw(3), ref.xyzw(0), ref.xyzw(1), ref.xyzw(2));
    CHECK(quaternion_distance(q, expected) < 1e-12);
    CHECK(max_abs_diff(R::from_xyzw(ref.xyzw(0), ref.xyzw(1), ref.xyzw(2), ref.xyzw(3)).matrix(), ref.matrix) < 1e-12);
  }
}

TEMPLATE_TEST_CASE("quaternion: round trips on 10^4 random rotations", "", float, double) {
  using S = TestType;
  const S tol = std::is_same_v<S, float> ? S(1e-5) : S(1e-12);
  Random random;
  for (int i = 0; i < 10000; ++i) {
    const auto r = rtf::Rotation<World, Body, S>(rtf::detail::trusted, random.rotation<S>());
    const Eigen::Quaternion<S> q = r.to_quaternion();
    const auto back = rtf::Rotation<World, Body, S>::from_quaternion(q);
    CHECK(max_abs_diff(back.matrix(), r.matrix()) <= tol);
    CHECK(max_abs_diff(back.to_quaternion().coeffs(), q.coeffs()) <= tol);
  }
}

TEST_CASE("quaternion: non-unit quaternions are normalized, zero and NaN ones rejected") {
  const Eigen::Quaterniond unit = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  CHECK(max_abs_diff(R::from_quaternion(Eigen::Quaterniond(unit.coeffs() * 1e-3)).matrix(), unit.toRotationMatrix()) <
        1e-15);
  CHECK(max_abs_diff(R::from_wxyz(2 * unit.w(), 2 * unit.x(), 2 * unit.y(), 2 * unit.z()).matrix(),
                     unit.toRotationMatrix()) < 1e-15);
  CHECK_THROWS_WITH(R::from_wxyz(0, 0, 0, 0), ContainsSubstring("quaternion is zero or not finite"));
  CHECK_THROWS_AS(R::from_xyzw(0, 0, std::numeric_limits<double>::quiet_NaN(), 1), rtf::InvalidArgument);
  CHECK_THROWS_AS(R::from_xyzw(0, 0, std::numeric_limits<double>::infinity(), 1), rtf::InvalidArgument);
}
