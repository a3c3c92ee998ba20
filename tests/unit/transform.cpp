// Tests for rtf/transform.hpp: SE(3) composition, inverse, application, the 4x4 form,
// validity checks and conversions, against the lecture's homogeneous transformations.
#include <rtf/motion.hpp>
#include <rtf/transform.hpp>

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
using T_wb = rtf::Transform<World, Body>;

namespace {

Eigen::Matrix4d homogeneous(const Eigen::Matrix3d& r, const Eigen::Vector3d& d) {
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h.topLeftCorner<3, 3>() = r;
  h.topRightCorner<3, 1>() = d;
  return h;
}

template <class To, class From>
rtf::Transform<To, From> random_transform(Random& random) {
  return rtf::Transform<To, From>(rtf::Rotation<To, From>(random.rotation()), rtf::Vector<To>(random.vector()));
}
}  // namespace

TEST_CASE("transform: default construction is the identity") {
  CHECK(T_wb().matrix() == Eigen::Matrix4d::Identity());
  CHECK(T_wb::identity().matrix() == Eigen::Matrix4d::Identity());
}

TEST_CASE("transform: matrix() is the homogeneous R d 0 0 0 1 and matrix3x4() its top rows") {
  Random random;
  const Eigen::Matrix3d r = random.rotation();
  const Eigen::Vector3d d = random.vector();
  const T_wb t{rtf::Rotation<World, Body>(r), rtf::Vector<World>(d)};
  CHECK(t.matrix() == homogeneous(r, d));
  CHECK(t.matrix3x4() == homogeneous(r, d).topRows<3>());
  CHECK(t.rotation().matrix() == r);
  CHECK(t.translation().eigen() == d);
  CHECK(t.origin() == rtf::Point<World>(d));
}

TEST_CASE("transform: the columns of H are n, s, a and d") {
  // Lecture: n, s, a are the directions of x_1, y_1, z_1 in frame 0, d the origin o_1.
  Random random;
  const T_wb t = random_transform<World, Body>(random);
  const Eigen::Matrix4d h = t.matrix();
  CHECK(t.x_axis().eigen() == h.block<3, 1>(0, 0));
  CHECK(t.y_axis().eigen() == h.block<3, 1>(0, 1));
  CHECK(t.z_axis().eigen() == h.block<3, 1>(0, 2));
  CHECK(t.translation().eigen() == h.block<3, 1>(0, 3));
  // n, s, a are the images of the unit vectors of frame 1; d is the image of its origin.
  CHECK(t * rtf::Vector<Body>::unit_x() == t.x_axis());
  CHECK(t * rtf::Point<Body>::origin() == t.origin());
}

TEST_CASE("transform: composition is the product of the 4x4 matrices, H_2^0 = H_1^0 H_2^1") {
  Random random;
  for (int i = 0; i < 50; ++i) {
    const auto h01 = random_transform<World, Body>(random);
    const auto h12 = random_transform<Body, Camera>(random);
    const rtf::Transform<World, Camera> h02 = h01 * h12;
    CHECK(max_abs_diff(h02.matrix(), h01.matrix() * h12.matrix()) < 1e-13);
    // Lecture, "Two Rigid Motions": p^0 = R_1^0 R_2^1 p^2 + R_1^0 d_2^1 + d_1^0.
    const Eigen::Vector3d p2 = random.vector();
    const Eigen::Vector3d p0 = h01.rotation().matrix() * h12.rotation().matrix() * p2 +
                               h01.rotation().matrix() * h12.translation().eigen() + h01.translation().eigen();
    CHECK(max_abs_diff((h02 * rtf::Point<Camera>(p2)).eigen(), p0) < 1e-13);
    CHECK(max_abs_diff((h01 * (h12 * rtf::Point<Camera>(p2))).eigen(), p0) < 1e-13);
  }
}

TEST_CASE("transform: the inverse is R^T, -R^T d") {
  Random random;
  for (int i = 0; i < 50; ++i) {
    const auto h = random_transform<World, Body>(random);
    const rtf::Transform<Body, World> inv = h.inverse();
    const Eigen::Matrix3d rt = h.rotation().matrix().transpose();
    CHECK(inv.rotation().matrix() == rt);
    CHECK(inv.translation().eigen() == -row_sums(rt, h.translation().eigen()));
    CHECK(max_abs_diff(inv.translation().eigen(), -rt * h.translation().eigen()) <= 1e-14);
    CHECK(max_abs_diff(inv.matrix(), h.matrix().inverse()) < 1e-13);
    CHECK((h * inv).is_approx(rtf::Transform<World, World>::identity(), 1e-13));
  }
}

TEST_CASE("transform: points move under translation, free vectors do not") {
  const auto shift = rtf::trans<World>(rtf::Vector<World>(1, 2, 3));
  CHECK(shift * rtf::Point<World>(1, 1, 1) == rtf::Point<World>(2, 3, 4));
  CHECK(shift * rtf::Vector<World>(1, 1, 1) == rtf::Vector<World>(1, 1, 1));
  Random random;
  const auto h = random_transform<World, Body>(random);
  const rtf::Vector<Body> v(random.vector());
  CHECK((h * v).eigen() == row_sums(h.rotation().matrix(), v.eigen()));
  const rtf::Point<Body> p(random.vector());
  CHECK((h * p).eigen() == row_sums(h.rotation().matrix(), p.eigen()) + h.translation().eigen());
}

TEST_CASE("transform: a batch is transformed like each of its points") {
  Random random;
  const auto h = random_transform<World, Body>(random);
  const Eigen::Matrix3Xd cloud = Eigen::Matrix3Xd::Random(3, 101) * 20;
  const rtf::Points<Body> batch(cloud);
  const rtf::Points<World> moved = h * batch;
  REQUIRE(moved.size() == batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    CHECK(max_abs_diff(moved[i].eigen(), (h * batch[i]).eigen()) < 1e-13);
  }
  CHECK((h * rtf::Points<Body>()).empty());
}

TEST_CASE("transform: mixed products with rotations") {
  Random random;
  const auto h = random_transform<World, Body>(random);
  const rtf::Rotation<Body, Camera> r(random.rotation());
  const rtf::Transform<World, Camera> hr = h * r;
  CHECK(max_abs_diff(hr.matrix(), h.matrix() * homogeneous(r.matrix(), Eigen::Vector3d::Zero())) < 1e-14);
  const rtf::Rotation<Link, World> r2(random.rotation());
  const rtf::Transform<Link, Body> rh = r2 * h;
  CHECK(max_abs_diff(rh.matrix(), homogeneous(r2.matrix(), Eigen::Vector3d::Zero()) * h.matrix()) < 1e-13);
}

TEST_CASE("transform: the lecture's H = Rot_x,alpha Trans_x,b Trans_z,d Rot_z,theta") {
  for (double alpha : {0.0, 0.4, -1.3}) {
    for (double theta : {0.0, 0.9, 2.8}) {
      const double b = 1.5, d = -0.75;
      const rtf::Transform<World, World> h =
          rtf::rot_x<World>(alpha) * rtf::trans_x<World>(b) * rtf::trans_z<World>(d) * rtf::rot_z<World>(theta);
      const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta), st = std::sin(theta);
      Eigen::Matrix4d expected;
      // clang-format off: one matrix row per line
      expected << ct, -st, 0, b, ca * st, ca * ct, -sa, -d * sa, sa * st, sa * ct, ca, d * ca, 0, 0, 0, 1;
      // clang-format on
      CHECK(max_abs_diff(h.matrix(), expected) < 1e-15);
    }
  }
}

TEST_CASE("transform: from_matrix accepts SE(3) and rejects a bad last row, rotation or NaN") {
  Random random;
  const Eigen::Matrix4d good = homogeneous(random.rotation(), random.vector());
  CHECK(T_wb::from_matrix(good).matrix() == good);
  CHECK(T_wb(good).matrix() == good);
  CHECK(T_wb::from_matrix_unchecked(good).matrix() == good);

  Eigen::Matrix4d bad_row = good;
  bad_row(3, 0) = 0.25;
  std::string what = message_of([&] { (void)T_wb::from_matrix(bad_row); });
  CHECK_THAT(what, ContainsSubstring("last row"));
  CHECK_THAT(what, ContainsSubstring("0.25"));
  CHECK_FALSE(T_wb::try_from_matrix(bad_row).has_value());

  Eigen::Matrix4d scaled_w = good;
  scaled_w(3, 3) = 2;
  CHECK_THAT(message_of([&] { (void)T_wb::from_matrix(scaled_w); }), ContainsSubstring("last row"));

  Eigen::Matrix4d sheared = good;
  sheared(0, 1) += 0.01;
  what = message_of([&] { (void)T_wb::from_matrix(sheared); });
  CHECK_THAT(what, ContainsSubstring("rotation block"));
  CHECK_THAT(what, ContainsSubstring("not orthonormal"));

  Eigen::Matrix4d reflected = good;
  reflected.col(0) *= -1;
  CHECK_THAT(message_of([&] { (void)T_wb::from_matrix(reflected); }), ContainsSubstring("reflection"));

  Eigen::Matrix4d with_nan = good;
  with_nan(1, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(message_of([&] { (void)T_wb::from_matrix(with_nan); }), ContainsSubstring("NaN or Inf"));
  Eigen::Matrix4d with_inf = good;
  with_inf(0, 0) = std::numeric_limits<double>::infinity();
  CHECK_FALSE(T_wb::try_from_matrix(with_inf).has_value());
}

TEST_CASE("transform: conversions to and from Eigen::Isometry3d") {
  Random random;
  const auto h = random_transform<World, Body>(random);
  const Eigen::Isometry3d iso = h.to_isometry();
  CHECK(iso.matrix() == h.matrix());
  CHECK(static_cast<Eigen::Isometry3d>(h).matrix() == h.matrix());
  const Eigen::Vector3d p = random.vector();
  CHECK(max_abs_diff(iso * p, (h * rtf::Point<Body>(p)).eigen()) < 1e-14);
  CHECK(T_wb(iso) == h);
  Eigen::Isometry3d not_rigid = iso;
  not_rigid.linear() *= 1.01;
  CHECK_THROWS_AS(T_wb(not_rigid), rtf::InvalidArgument);
  STATIC_REQUIRE(!std::is_convertible_v<Eigen::Isometry3d, T_wb>);
  STATIC_REQUIRE(!std::is_convertible_v<T_wb, Eigen::Isometry3d>);
}

TEST_CASE("transform: expressed_in is the similarity H01^-1 A H01") {
  Random random;
  const auto h01 = random_transform<World, Body>(random);
  const auto a = rtf::rot_about_line<World>(rtf::Point<World>(1, 2, 3), rtf::Vector<World>(0, 1, 1), 0.6);
  const rtf::Transform<Body, Body> b = a.expressed_in(h01);
  CHECK(max_abs_diff(b.matrix(), h01.matrix().inverse() * a.matrix() * h01.matrix()) < 1e-12);
  // The same motion: applying b in Body coordinates equals applying a in World coordinates.
  const rtf::Point<Body> p(random.vector());
  CHECK(max_abs_diff((h01 * (b * p)).eigen(), (a * (h01 * p)).eigen()) < 1e-12);
}

TEST_CASE("transform: relabel, cast, normalized and is_approx") {
  Random random;
  const auto h = random_transform<World, Body>(random);
  CHECK(h.relabel<Camera, Link>().matrix() == h.matrix());
  const rtf::Transform<World, Body, float> f = h.cast<float>();
  CHECK(max_abs_diff(f.matrix().cast<double>(), h.matrix()) < 1e-5);
  CHECK(h.normalized().is_approx(h, 1e-14));
  const T_wb moved(h.rotation(), h.translation() + rtf::Vector<World>(1e-9, 0, 0));
  CHECK(h.is_approx(moved, 1e-9));
  CHECK_FALSE(h.is_approx(moved, 1e-12));
  CHECK(h == h);
  CHECK(h != moved);
}

TEST_CASE("transform: printing names both frames and shows the 4x4 matrix") {
  std::ostringstream os;
  os << rtf::trans_x<World>(2.0).relabel<World, Camera>();
  CHECK_THAT(os.str(), ContainsSubstring("Transform<World, Camera>"));
  CHECK_THAT(os.str(), ContainsSubstring("[1, 0, 0, 2]"));
  CHECK_THAT(os.str(), ContainsSubstring("[0, 0, 0, 1]"));
}

TEST_CASE("transform: the frame tags cost no storage") {
  STATIC_REQUIRE(sizeof(rtf::Transform<World, Body, double>) == sizeof(Eigen::Matrix3d) + sizeof(Eigen::Vector3d));
  STATIC_REQUIRE(sizeof(rtf::Transform<World, Body, float>) == sizeof(Eigen::Matrix3f) + sizeof(Eigen::Vector3f));
}
