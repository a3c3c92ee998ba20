// Tests for rtf/interpolation.hpp: slerp and screw interpolation.
#include <rtf/interpolation.hpp>
#include <rtf/motion.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using R = rtf::Rotation<World, Body>;
using T = rtf::Transform<World, Body>;

TEST_CASE("interpolation: slerp hits its endpoints and agrees with Eigen's quaternion slerp") {
  Random random;
  for (int i = 0; i < 500; ++i) {
    const R r0(random.rotation()), r1(random.rotation());
    CHECK(rtf::slerp(r0, r1, 0.0).is_approx(r0, 1e-14));
    CHECK(rtf::slerp(r0, r1, 1.0).is_approx(r1, 1e-12));
    const double t = random.uniform(0, 1);
    const Eigen::Quaterniond q = r0.to_quaternion().slerp(t, r1.to_quaternion());
    CHECK(max_abs_diff(rtf::slerp(r0, r1, t).matrix(), q.toRotationMatrix()) < 1e-12);
  }
}

TEST_CASE("interpolation: slerp moves at constant angular speed along the shortest path") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const R r0(random.rotation()), r1(random.rotation());
    const double total = (r0.inverse() * r1).angle();
    CHECK(total <= pi);
    for (double t : {0.1, 0.25, 0.5, 0.9}) {
      const R rt = rtf::slerp(r0, r1, t);
      CHECK((r0.inverse() * rt).angle() == Approx(t * total).margin(1e-12));
      CHECK((rt.inverse() * r1).angle() == Approx((1 - t) * total).margin(1e-12));
    }
  }
}

TEST_CASE("interpolation: slerp of identical and of antipodal rotations") {
  Random random;
  const R r(random.rotation());
  for (double t : {0.0, 0.3, 1.0}) CHECK(rtf::slerp(r, r, t).is_approx(r, 1e-15));
  // Half a turn apart: the midpoint is a quarter turn from each end.
  const R r1 = r * R::from_axis_angle(Eigen::Vector3d(1, 2, 2), pi).relabel<Body, Body>();
  const R mid = rtf::slerp(r, r1, 0.5);
  CHECK((r.inverse() * mid).angle() == Approx(pi / 2).epsilon(1e-12));
  CHECK((mid.inverse() * r1).angle() == Approx(pi / 2).epsilon(1e-12));
  CHECK(rtf::slerp(r, r1, 1.0).is_approx(r1, 1e-12));
}

TEST_CASE("interpolation: screw interpolation follows the screw motion") {
  // A screw: rotation by theta about the line through p along k, with advance h along k.
  const Eigen::Vector3d p(1, -2, 0.5), k = Eigen::Vector3d(1, 1, 2).normalized();
  const double theta = 2.5, h = 3.0;
  const auto screw = [&](double t) {
    return rtf::trans<World>(Eigen::Vector3d(t * h * k)) * rtf::rot_about_line<World>(p, k, t * theta);
  };
  Random random;
  const T t0(R(random.rotation()), rtf::Vector<World>(random.vector()));
  const T t1 = screw(1.0).relabel<World, World>() * t0;
  for (double t : {0.0, 0.2, 0.5, 0.75, 1.0}) {
    CAPTURE(t);
    CHECK(rtf::interpolate(t0, t1, t).is_approx(screw(t) * t0, 1e-12));
  }
}

TEST_CASE("interpolation: screw interpolation of pure translations is linear") {
  const T t0 = rtf::trans<World>(Eigen::Vector3d(1, 2, 3)).relabel<World, Body>();
  const T t1 = rtf::trans<World>(Eigen::Vector3d(-3, 0, 7)).relabel<World, Body>();
  const T mid = rtf::interpolate(t0, t1, 0.25);
  CHECK(mid.rotation().is_approx(R(), 1e-15));
  CHECK(max_abs_diff(mid.translation().eigen(), Eigen::Vector3d(0, 1.5, 4)) < 1e-14);
}

TEST_CASE("interpolation: a NaN or Inf parameter is rejected") {
  const R r;
  CHECK_THROWS_AS(rtf::slerp(r, r, std::numeric_limits<double>::quiet_NaN()), rtf::InvalidArgument);
  const T t;
  CHECK_THROWS_AS(rtf::interpolate(t, t, std::numeric_limits<double>::infinity()), rtf::InvalidArgument);
}
