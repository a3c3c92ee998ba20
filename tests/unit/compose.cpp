// Tests for rtf/compose.hpp and the composition law: the lecture's current-frame and
// fixed-frame examples, by explicit typed products and by compose().
#include <rtf/compose.hpp>
#include <rtf/motion.hpp>

#include <cmath>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

TEST_CASE("compose: current y then current z is R = Ry,phi Rz,theta") {
  for (double phi : {0.2, -1.0, 2.5}) {
    for (double theta : {0.4, 1.9, -0.3}) {
      const double cp = std::cos(phi), sp = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
      Eigen::Matrix3d expected;
      expected << cp * ct, -cp * st, sp, st, ct, 0, -sp * ct, sp * st, cp;
      // Typed: each current-frame rotation is a Rotation<Body, Body>, post-multiplied.
      const rtf::Rotation<World, Body> start;
      const rtf::Rotation<World, Body> typed = start * rtf::rot_y<Body>(phi) * rtf::rot_z<Body>(theta);
      CHECK(max_abs_diff(typed.matrix(), expected) < 1e-15);
      const auto composed = rtf::compose<World, Body>(rtf::current(rtf::rot_y(phi)), rtf::current(rtf::rot_z(theta)));
      CHECK(max_abs_diff(composed.matrix(), expected) < 1e-15);
    }
  }
}

TEST_CASE("compose: current z then current y is R' = Rz,theta Ry,phi, and R != R'") {
  const double phi = 0.7, theta = -1.2;
  const double cp = std::cos(phi), sp = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  Eigen::Matrix3d expected;
  expected << ct * cp, -st, ct * sp, st * cp, ct, st * sp, -sp, 0, cp;
  const auto r_prime = rtf::compose<World, Body>(rtf::current(rtf::rot_z(theta)), rtf::current(rtf::rot_y(phi)));
  CHECK(max_abs_diff(r_prime.matrix(), expected) < 1e-15);
  const auto r = rtf::compose<World, Body>(rtf::current(rtf::rot_y(phi)), rtf::current(rtf::rot_z(theta)));
  CHECK(max_abs_diff(r.matrix(), r_prime.matrix()) > 0.1);  // rotations do not commute
}

TEST_CASE("compose: phi about y_0, then theta about the fixed z_0, is R = Rz,theta Ry,phi") {
  const double phi = 0.9, theta = 0.35;
  const Eigen::Matrix3d expected = lecture_rz(theta) * lecture_ry(phi);
  // Typed: a fixed-frame rotation is a Rotation<World, World>, pre-multiplied.
  const rtf::Rotation<World, Body> r1 = rtf::rot_y<World>(phi).relabel<World, Body>();
  const rtf::Rotation<World, Body> r2 = rtf::rot_z<World>(theta) * r1;
  CHECK(max_abs_diff(r2.matrix(), expected) < 1e-15);
  // The lecture's derivation: the fixed-z rotation seen from frame 1 is the similarity
  // Ry,-phi Rz,theta Ry,phi, post-multiplied as a current-frame rotation.
  const rtf::Rotation<Body, Body> in_body = rtf::rot_z<World>(theta).expressed_in(r1);
  CHECK(max_abs_diff(in_body.matrix(), lecture_ry(-phi) * lecture_rz(theta) * lecture_ry(phi)) < 1e-15);
  CHECK(max_abs_diff((r1 * in_body).matrix(), expected) < 1e-15);
  const auto composed = rtf::compose<World, Body>(rtf::fixed(rtf::rot_y(phi)), rtf::fixed(rtf::rot_z(theta)));
  CHECK(max_abs_diff(composed.matrix(), expected) < 1e-15);
}

TEST_CASE("compose: the lecture's five-step sequence R = Rx,delta Rz,alpha Rx,theta Rz,phi Ry,beta") {
  const double theta = 0.3, phi = -0.8, alpha = 1.4, beta = 0.6, delta = -2.1;
  const Eigen::Matrix3d expected =
      lecture_rx(delta) * lecture_rz(alpha) * lecture_rx(theta) * lecture_rz(phi) * lecture_ry(beta);
  // 1. theta about current x, 2. phi about current z, 3. alpha about fixed z,
  // 4. beta about current y, 5. delta about fixed x: explicit typed products.
  rtf::Rotation<World, Body> r;
  r = r * rtf::rot_x<Body>(theta);
  r = r * rtf::rot_z<Body>(phi);
  r = rtf::rot_z<World>(alpha) * r;
  r = r * rtf::rot_y<Body>(beta);
  r = rtf::rot_x<World>(delta) * r;
  CHECK(max_abs_diff(r.matrix(), expected) < 1e-15);
  const auto composed = rtf::compose<World, Body>(rtf::current(rtf::rot_x(theta)), rtf::current(rtf::rot_z(phi)),
                                                  rtf::fixed(rtf::rot_z(alpha)), rtf::current(rtf::rot_y(beta)),
                                                  rtf::fixed(rtf::rot_x(delta)));
  STATIC_REQUIRE(std::is_same_v<decltype(composed), const rtf::Rotation<World, Body>>);
  CHECK(max_abs_diff(composed.matrix(), expected) < 1e-15);
}

TEST_CASE("compose: the lecture's reversed listing R = Rz,alpha Rx,delta Ry,beta Rz,phi Rx,theta") {
  // 1. delta about fixed x, 2. beta about current y, 3. alpha about fixed z,
  // 4. phi about current z, 5. theta about current x.
  const double theta = 0.3, phi = -0.8, alpha = 1.4, beta = 0.6, delta = -2.1;
  const Eigen::Matrix3d expected =
      lecture_rz(alpha) * lecture_rx(delta) * lecture_ry(beta) * lecture_rz(phi) * lecture_rx(theta);
  const auto composed = rtf::compose<World, Body>(rtf::fixed(rtf::rot_x(delta)), rtf::current(rtf::rot_y(beta)),
                                                  rtf::fixed(rtf::rot_z(alpha)), rtf::current(rtf::rot_z(phi)),
                                                  rtf::current(rtf::rot_x(theta)));
  CHECK(max_abs_diff(composed.matrix(), expected) < 1e-15);
}

TEST_CASE("compose: steps already tagged with Body or World go to their own side") {
  const double a = 0.5, b = -0.25;
  const auto tagged = rtf::compose<World, Body>(rtf::rot_x<Body>(a), rtf::rot_z<World>(b));
  CHECK(max_abs_diff(tagged.matrix(), lecture_rz(b) * lecture_rx(a)) < 1e-15);
  const auto wrapped = rtf::compose<World, Body>(rtf::current(rtf::rot_x<Body>(a)), rtf::fixed(rtf::rot_z<World>(b)));
  CHECK(wrapped == tagged);
}

TEST_CASE("compose: a sequence with a translation gives a Transform (lecture's H example)") {
  const double alpha = 0.4, b = 1.5, d = -0.75, theta = 0.9;
  const auto h = rtf::compose<World, Body>(rtf::current(rtf::rot_x(alpha)), rtf::current(rtf::trans_x(b)),
                                           rtf::current(rtf::trans_z(d)), rtf::current(rtf::rot_z(theta)));
  STATIC_REQUIRE(std::is_same_v<decltype(h), const rtf::Transform<World, Body>>);
  const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta), st = std::sin(theta);
  Eigen::Matrix4d expected;
  expected << ct, -st, 0, b, ca * st, ca * ct, -sa, -d * sa, sa * st, sa * ct, ca, d * ca, 0, 0, 0, 1;
  CHECK(max_abs_diff(h.matrix(), expected) < 1e-15);
  // Fixed-frame translations pre-multiply: H_2^0 = H H_1^0.
  const auto fixed_shift = rtf::compose<World, Body>(rtf::current(rtf::rot_z(theta)), rtf::fixed(rtf::trans_x(b)));
  CHECK(max_abs_diff(
            fixed_shift.matrix(),
            rtf::trans_x<World>(b).matrix() * rtf::Transform<World, World>(rtf::rot_z<World>(theta)).matrix()) < 1e-15);
}

TEST_CASE("compose: float sequences stay in float") {
  const auto r = rtf::compose<World, Body>(rtf::current(rtf::rot_x(0.5f)), rtf::fixed(rtf::rot_y(0.25f)));
  STATIC_REQUIRE(std::is_same_v<decltype(r), const rtf::Rotation<World, Body, float>>);
  CHECK(max_abs_diff(r.matrix(), (lecture_ry(0.25) * lecture_rx(0.5)).cast<float>()) < 1e-6f);
}
