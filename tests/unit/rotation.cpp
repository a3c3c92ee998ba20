// Tests for rtf/rotation.hpp: construction, validity checks, repair, inverse, application,
// similarity, conversions and printing.
#include <rtf/lie/so3.hpp>
#include <rtf/motion.hpp>
#include <rtf/rotation.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using R_wb = rtf::Rotation<World, Body>;

TEST_CASE("rotation: default construction is the identity") {
  CHECK(R_wb().matrix() == Eigen::Matrix3d::Identity());
  CHECK(R_wb::identity().matrix() == Eigen::Matrix3d::Identity());
}

TEST_CASE("rotation: from_matrix keeps a valid matrix exactly") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d m = random.rotation();
    CHECK(R_wb::from_matrix(m).matrix() == m);
    CHECK(R_wb(m).matrix() == m);
    CHECK(R_wb::try_from_matrix(m).has_value());
    CHECK(R_wb::from_matrix_unchecked(m).matrix() == m);
  }
}

TEST_CASE("rotation: a non-orthonormal matrix is rejected with its defect and size") {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(0, 1) = 1e-3;
  const std::string what = message_of([&] { (void)R_wb::from_matrix(m); });
  CHECK_THAT(what, ContainsSubstring("rtf::Rotation::from_matrix"));
  CHECK_THAT(what, ContainsSubstring("not orthonormal"));
  CHECK_THAT(what, ContainsSubstring("0.001"));
  CHECK_FALSE(R_wb::try_from_matrix(m).has_value());
  CHECK_THROWS_AS(R_wb(m), rtf::InvalidArgument);
  // The same matrix passes with a tolerance the caller chose.
  CHECK(R_wb::try_from_matrix(m, 1e-2).has_value());
}

TEST_CASE("rotation: a reflection (det -1) is rejected as a reflection") {
  const Eigen::Matrix3d m = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const std::string what = message_of([&] { (void)R_wb::from_matrix(m); });
  CHECK_THAT(what, ContainsSubstring("reflection"));
  CHECK_THAT(what, ContainsSubstring("det = -1"));
  CHECK_FALSE(R_wb::try_from_matrix(m).has_value());
}

TEST_CASE("rotation: NaN and Inf entries are rejected") {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    m(2, 1) = bad;
    CHECK_THAT(message_of([&] { (void)R_wb::from_matrix(m); }), ContainsSubstring("NaN or Inf"));
    CHECK_FALSE(R_wb::try_from_matrix(m).has_value());
    CHECK_THROWS_AS(R_wb::nearest(m), rtf::InvalidArgument);
  }
}

TEST_CASE("rotation: the default tolerance scales with the scalar's epsilon") {
  CHECK(rtf::default_tolerance<double>() == 1000 * std::numeric_limits<double>::epsilon());
  CHECK(rtf::default_tolerance<float>() == 1000 * std::numeric_limits<float>::epsilon());
  // A rotation rounded to float passes the float check but not the double one.
  Random random;
  const Eigen::Matrix3d m = random.rotation();
  const Eigen::Matrix3d rounded = m.cast<float>().cast<double>();
  CHECK(rtf::Rotation<World, Body, float>::try_from_matrix(m.cast<float>()).has_value());
  CHECK_FALSE(R_wb::try_from_matrix(rounded).has_value());
}

TEST_CASE("rotation: nearest() repairs a perturbed matrix to SO(3)") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix3d m = random.rotation();
    const Eigen::Matrix3d noisy = m + 1e-3 * Eigen::Matrix3d::Random();
    const R_wb r = R_wb::nearest(noisy);
    CHECK(max_abs_diff(r.matrix().transpose() * r.matrix(), Eigen::Matrix3d::Identity()) < 1e-12);
    CHECK(std::abs(r.matrix().determinant() - 1) < 1e-12);
    CHECK(max_abs_diff(r.matrix(), m) < 1e-2);
    // The repaired matrix passes the strict check.
    CHECK(R_wb::try_from_matrix(r.matrix()).has_value());
  }
}

TEST_CASE("rotation: nearest() of a rotation is itself and of a reflection is a rotation") {
  Random random;
  const Eigen::Matrix3d m = random.rotation();
  CHECK(max_abs_diff(R_wb::nearest(m).matrix(), m) < 1e-14);
  const Eigen::Matrix3d flipped = -m;
  CHECK(R_wb::nearest(flipped).matrix().determinant() == Approx(1.0));
  CHECK_THAT(message_of([] { (void)R_wb::nearest(Eigen::Matrix3d::Zero()); }), ContainsSubstring("rank < 2"));
}

TEST_CASE("rotation: normalized() removes the drift of a long chain of products") {
  // Each product picks up an error of 1e-12 per entry, as a sloppy integrator would.
  const auto step = rtf::rot<World>(Eigen::Vector3d(1, -2, 3), 1e-3);
  Eigen::Matrix3d drifted = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 1000; ++i) drifted = drifted * (step.matrix() + Eigen::Matrix3d::Constant(1e-12));
  const auto repaired = rtf::Rotation<World, World>(rtf::detail::trusted, drifted).normalized();
  CHECK(max_abs_diff(drifted.transpose() * drifted, Eigen::Matrix3d::Identity()) > 1e-10);
  CHECK(max_abs_diff(repaired.matrix().transpose() * repaired.matrix(), Eigen::Matrix3d::Identity()) < 1e-15);
  // The repair is the nearest rotation: it agrees with the SVD projection.
  CHECK(max_abs_diff(repaired.matrix(), rtf::Rotation<World, World>::nearest(drifted).matrix()) < 1e-14);
}

TEST_CASE("rotation: inverse is the transpose, with the frames swapped") {
  Random random;
  const R_wb r(random.rotation());
  const rtf::Rotation<Body, World> inv = r.inverse();
  CHECK(inv.matrix() == r.matrix().transpose());
  CHECK(max_abs_diff((r * inv).matrix(), Eigen::Matrix3d::Identity()) < 1e-15);
  CHECK(max_abs_diff((inv * r).matrix(), Eigen::Matrix3d::Identity()) < 1e-15);
}

TEST_CASE("rotation: composition multiplies the matrices in the order written") {
  Random random;
  const Eigen::Matrix3d a = random.rotation(), b = random.rotation();
  const rtf::Rotation<World, Camera> r = R_wb(a) * rtf::Rotation<Body, Camera>(b);
  // a b to rounding (its last column is the cross product of the first two, which keeps it
  // in SO(3)), and not b a.
  CHECK(max_abs_diff(r.matrix(), a * b) <= 8 * std::numeric_limits<double>::epsilon());
  CHECK(max_abs_diff(r.matrix(), b * a) > 1e-3);
}

TEST_CASE("rotation: application to vectors, points and batches") {
  Random random;
  const Eigen::Matrix3d m = random.rotation();
  const R_wb r(m);
  const Eigen::Vector3d x(1, -2, 0.5);
  CHECK((r * rtf::Vector<Body>(x)).eigen() == row_sums(m, x));
  CHECK((r * rtf::Point<Body>(x)).eigen() == row_sums(m, x));
  CHECK(max_abs_diff((r * rtf::Point<Body>(x)).eigen(), m * x) <= 4 * std::numeric_limits<double>::epsilon());
  Eigen::Matrix3Xd cloud = Eigen::Matrix3Xd::Random(3, 17);
  const rtf::Points<World> moved = r * rtf::Points<Body>(cloud);
  CHECK(max_abs_diff(moved.eigen(), m * cloud) == 0.0);
}

TEST_CASE("rotation: the columns are the From axes written in To") {
  Random random;
  const R_wb r(random.rotation());
  CHECK(r.x_axis() == r * rtf::Vector<Body>::unit_x());
  CHECK(r.y_axis() == r * rtf::Vector<Body>::unit_y());
  CHECK(r.z_axis() == r * rtf::Vector<Body>::unit_z());
}

TEST_CASE("rotation: the lecture's similarity example, B = (R_1^0)^-1 A R_1^0") {
  // R_1^0 = [[0,0,1],[0,1,0],[-1,0,0]], A = Rz,theta in frame 0.
  Eigen::Matrix3d m01;
  m01 << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const rtf::Rotation<World, Body> r01(m01);
  for (double theta : {0.0, 0.3, 1.2, -2.5, pi}) {
    const rtf::Rotation<Body, Body> b = rtf::rot_z<World>(theta).expressed_in(r01);
    Eigen::Matrix3d expected;
    expected << 1, 0, 0, 0, std::cos(theta), std::sin(theta), 0, -std::sin(theta), std::cos(theta);
    CHECK(max_abs_diff(b.matrix(), expected) < 1e-15);
    // B is the same rotation (about z_0) seen from frame 1: R_1^0 B = A R_1^0.
    CHECK(max_abs_diff((r01 * b).matrix(), (rtf::rot_z<World>(theta) * r01).matrix()) < 1e-15);
  }
}

TEST_CASE("rotation: relabel and cast are explicit") {
  Random random;
  const R_wb r(random.rotation());
  const rtf::Rotation<Camera, Link> relabelled = r.relabel<Camera, Link>();
  CHECK(relabelled.matrix() == r.matrix());
  const rtf::Rotation<World, Body, float> f = r.cast<float>();
  CHECK(max_abs_diff(f.matrix().cast<double>(), r.matrix()) < 1e-7);
}

TEST_CASE("rotation: conversions to and from Eigen's quaternion and angle-axis") {
  const Eigen::AngleAxisd aa(0.7, Eigen::Vector3d(1, 2, -2) / 3);
  const R_wb from_aa(aa);
  CHECK(max_abs_diff(from_aa.matrix(), aa.toRotationMatrix()) < 1e-15);
  const Eigen::Quaterniond q(aa);
  const R_wb from_q(q);
  CHECK(max_abs_diff(from_q.matrix(), aa.toRotationMatrix()) < 1e-15);
  const auto back_q = static_cast<Eigen::Quaterniond>(from_q);
  CHECK(back_q.angularDistance(q) < 1e-15);
  const auto back_aa = static_cast<Eigen::AngleAxisd>(from_aa);
  CHECK(back_aa.angle() == Approx(0.7));
  CHECK(max_abs_diff(back_aa.axis(), aa.axis()) < 1e-14);
  STATIC_REQUIRE(!std::is_convertible_v<Eigen::Quaterniond, R_wb>);
  STATIC_REQUIRE(!std::is_convertible_v<R_wb, Eigen::Quaterniond>);
}

TEST_CASE("rotation: a non-unit quaternion is normalized and a zero or NaN one is an error") {
  const Eigen::Quaterniond unit(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond scaled(unit.coeffs() * 3.5);
  CHECK(max_abs_diff(R_wb(scaled).matrix(), unit.toRotationMatrix()) < 1e-15);
  CHECK_THAT(message_of([] { (void)R_wb(Eigen::Quaterniond(0, 0, 0, 0)); }), ContainsSubstring("quaternion is zero"));
  CHECK_THROWS_AS(R_wb(Eigen::Quaterniond(std::nan(""), 0, 0, 1)), rtf::InvalidArgument);
}

TEST_CASE("rotation: an angle-axis with a zero axis or NaN angle is an error") {
  CHECK_THAT(message_of([] { (void)R_wb(Eigen::AngleAxisd(0.5, Eigen::Vector3d::Zero())); }),
             ContainsSubstring("axis is zero"));
  CHECK_THROWS_AS(R_wb(Eigen::AngleAxisd(std::nan(""), Eigen::Vector3d::UnitX())), rtf::InvalidArgument);
  // A non-unit axis is normalized rather than producing a non-rotation.
  CHECK(max_abs_diff(R_wb(Eigen::AngleAxisd(0.5, Eigen::Vector3d(0, 0, 4))).matrix(), lecture_rz(0.5)) < 1e-15);
}

TEST_CASE("rotation: is_approx compares entrywise within the tolerance") {
  const R_wb a(lecture_rz(0.3));
  const R_wb b(lecture_rz(0.3 + 1e-9));
  CHECK(a.is_approx(b, 1e-8));
  CHECK_FALSE(a.is_approx(b, 1e-10));
  CHECK(a.is_approx(a));
  CHECK(a == a);
  CHECK(a != b);
}

TEST_CASE("rotation: printing names both frames") {
  std::ostringstream os;
  os << R_wb();
  CHECK_THAT(os.str(), ContainsSubstring("Rotation<World, Body>"));
  CHECK_THAT(os.str(), ContainsSubstring("[1, 0, 0]"));
}

TEST_CASE("rotation: the frame tags cost no storage") {
  STATIC_REQUIRE(sizeof(rtf::Rotation<World, Body, double>) == sizeof(Eigen::Matrix3d));
  STATIC_REQUIRE(sizeof(rtf::Rotation<World, Body, float>) == sizeof(Eigen::Matrix3f));
}

TEST_CASE("rotation: so3_left_jacobian is d exp(w + d) exp(w)^-1 / d d, and the typed left_jacobian") {
  // Eigen's AngleAxis as the independent exp and log.
  const auto exp_of = [](const Eigen::Vector3d& v) -> Eigen::Matrix3d {
    const double t = v.norm();
    return Eigen::AngleAxisd(t, v / t).toRotationMatrix();
  };
  const auto log_of = [](const Eigen::Matrix3d& r) -> Eigen::Vector3d {
    const Eigen::AngleAxisd aa(r);
    return aa.angle() * aa.axis();
  };
  for (const Eigen::Vector3d& w :
       {Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(1e-4, 2e-4, -1e-4), Eigen::Vector3d(2.0, 1.0, -1.5)}) {
    const Eigen::Matrix3d j = rtf::so3_left_jacobian(w);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * h;
      const Eigen::Matrix3d back = exp_of(w).transpose();
      const Eigen::Vector3d column = (log_of(exp_of(w + e) * back) - log_of(exp_of(w - e) * back)) / (2 * h);
      CHECK(max_abs_diff(j.col(i), column) < 1e-8);
    }
    CHECK(max_abs_diff(j * w, w) < 1e-15);  // [w]x w = 0
    CHECK(j == rtf::left_jacobian(rtf::RotationVector<World>(w)).matrix());
  }
  CHECK(rtf::so3_left_jacobian(Eigen::Vector3d::Zero().eval()) == Eigen::Matrix3d::Identity());
}
