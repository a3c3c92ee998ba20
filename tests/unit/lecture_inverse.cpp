// Tests for examples/lecture_formulas.hpp: the lecture's closed-form inverse
// solutions, and to_euler compared with them.
#include <rtf/rotation.hpp>
#include "lecture_formulas.hpp"

#include <cmath>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using R = rtf::Rotation<World, Body>;

TEST_CASE("lecture_inverse: z-y-z, both branches, against their closed forms and to_euler") {
  Random random;
  for (int i = 0; i < 1000; ++i) {
    const double phi = random.angle(), theta = random.uniform(0.01, pi - 0.01), psi = random.angle();
    const R r = R::from_euler<rtf::euler_zyz>(phi, theta, psi);
    const auto branches = rtf::lecture::zyz_inverse(r.matrix());
    // First branch (sin theta > 0) gives back the angles; the second is (phi+pi, -theta, psi+pi).
    CHECK(wrapped_difference(branches.positive_sin_theta.phi, phi) < 1e-12);
    CHECK(branches.positive_sin_theta.theta == Approx(theta).epsilon(1e-12));
    CHECK(wrapped_difference(branches.positive_sin_theta.psi, psi) < 1e-12);
    CHECK(wrapped_difference(branches.negative_sin_theta.phi, phi + pi) < 1e-12);
    CHECK(branches.negative_sin_theta.theta == Approx(-theta).epsilon(1e-12));
    CHECK(wrapped_difference(branches.negative_sin_theta.psi, psi + pi) < 1e-12);
    // rtf's general method returns the same two solutions.
    const auto e = r.to_euler<rtf::euler_zyz>();
    CHECK(wrapped_difference(e.angles[0], branches.positive_sin_theta.phi) < 1e-12);
    CHECK(std::abs(e.angles[1] - branches.positive_sin_theta.theta) < 1e-12);
    CHECK(wrapped_difference(e.angles[2], branches.positive_sin_theta.psi) < 1e-12);
    CHECK(wrapped_difference(e.alternate[0], branches.negative_sin_theta.phi) < 1e-12);
    CHECK(std::abs(e.alternate[1] - branches.negative_sin_theta.theta) < 1e-12);
    CHECK(wrapped_difference(e.alternate[2], branches.negative_sin_theta.psi) < 1e-12);
  }
}

TEST_CASE("lecture_inverse: z-y-z at theta = 0 gives phi + psi and at theta = pi gives phi - psi") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const double phi = random.angle(), psi = random.angle();
    const R at_zero = R::from_euler<rtf::euler_zyz>(phi, 0.0, psi);
    CHECK(wrapped_difference(rtf::lecture::zyz_sum_at_theta_zero(at_zero.matrix()), phi + psi) < 1e-12);
    // atan2(r21, r11) = atan2(-r12, r22), as the slide says.
    CHECK(wrapped_difference(std::atan2(-at_zero.matrix()(0, 1), at_zero.matrix()(1, 1)), phi + psi) < 1e-12);
    const auto e0 = at_zero.to_euler<rtf::euler_zyz>();
    CHECK(e0.gimbal_lock);
    CHECK(e0.lock == rtf::EulerLock::sum);
    CHECK(wrapped_difference(e0.angles[0], rtf::lecture::zyz_sum_at_theta_zero(at_zero.matrix())) < 1e-12);

    const R at_pi = R::from_euler<rtf::euler_zyz>(phi, pi, psi);
    CHECK(wrapped_difference(rtf::lecture::zyz_difference_at_theta_pi(at_pi.matrix()), phi - psi) < 1e-12);
    // The slide's second form, atan2(r21, r22), has a sign slip: at theta = pi,
    // r21 = -sin(phi - psi) (its printed matrix shows +sin), so it is atan2(-r21, r22).
    CHECK(wrapped_difference(std::atan2(-at_pi.matrix()(1, 0), at_pi.matrix()(1, 1)), phi - psi) < 1e-12);
    CHECK(std::abs(at_pi.matrix()(1, 0) + std::sin(phi - psi)) < 1e-12);
    const auto epi = at_pi.to_euler<rtf::euler_zyz>();
    CHECK(epi.gimbal_lock);
    CHECK(epi.lock == rtf::EulerLock::difference);
    CHECK(wrapped_difference(epi.angles[0], rtf::lecture::zyz_difference_at_theta_pi(at_pi.matrix())) < 1e-12);
  }
}

TEST_CASE("lecture_inverse: roll-pitch-yaw against the closed form and to_euler") {
  Random random;
  for (int i = 0; i < 1000; ++i) {
    const double x = random.angle(), y = random.uniform(-pi / 2 + 0.01, pi / 2 - 0.01), z = random.angle();
    const R r = R::from_euler<rtf::rpy>(x, y, z);
    const auto lecture = rtf::lecture::rpy_inverse(r.matrix());
    CHECK(wrapped_difference(lecture.psi_about_x, x) < 1e-12);
    CHECK(std::abs(lecture.theta_about_y - y) < 1e-12);
    CHECK(wrapped_difference(lecture.phi_about_z, z) < 1e-12);
    const auto e = r.to_euler<rtf::rpy>();
    CHECK(wrapped_difference(e.angles[0], lecture.psi_about_x) < 1e-12);
    CHECK(std::abs(e.angles[1] - lecture.theta_about_y) < 1e-12);
    CHECK(wrapped_difference(e.angles[2], lecture.phi_about_z) < 1e-12);
  }
}

TEST_CASE("lecture_inverse: near lock the lecture's formulas lose what to_euler keeps") {
  // theta within 1e-10 of 0: the lecture's phi = atan2(r23, r13) comes from entries of
  // size 1e-10 and psi from others; their sum must still reproduce R. to_euler's does
  // to rounding; the closed form's error is that of the tiny entries.
  const double phi = 0.7, theta = 1e-10, psi = -0.4;
  const R r = R::from_euler<rtf::euler_zyz>(phi, theta, psi);
  const auto e = r.to_euler<rtf::euler_zyz>();
  CHECK(max_abs_diff(R::from_euler<rtf::euler_zyz>(e.angles).matrix(), r.matrix()) < 1e-15);
  const auto branch = rtf::lecture::zyz_inverse(r.matrix()).positive_sin_theta;
  CHECK(max_abs_diff(R::from_euler<rtf::euler_zyz>(branch.phi, branch.theta, branch.psi).matrix(), r.matrix()) < 1e-6);
}
