// Tests for the tangents (rtf/tangent.hpp, rtf/tangent2.hpp), the typed exp and log, the
// adjoint action and rplus/rminus/lplus/lminus (rtf/lie/plus_minus.hpp).
#include <rtf/lie/plus_minus.hpp>
#include <rtf/rotation2.hpp>
#include <rtf/tangent.hpp>
#include <rtf/tangent2.hpp>
#include <rtf/transform.hpp>
#include <rtf/transform2.hpp>

#include <cmath>
#include <sstream>
#include <type_traits>

#include "catch.hpp"
#include "matrix_exponential.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

template <class F>
rtf::Twist<F> random_twist(Random& random, double angle) {
  return rtf::Twist<F>(rtf::Vector<F>(random.vector(3.0)), rtf::Vector<F>(random.vector().normalized() * angle));
}
rtf::Transform<World, Body> random_pose(Random& random) {
  return rtf::Transform<World, Body>(rtf::Rotation<World, Body>::from_matrix(random.rotation()),
                                     rtf::Vector<World>(random.vector(5.0)));
}
template <class F>
rtf::Twist2<F> random_twist2(Random& random, double angle) {
  return rtf::Twist2<F>(rtf::Vector2<F>(random.uniform(-3, 3), random.uniform(-3, 3)), angle);
}
rtf::Transform2<World, Body> random_pose2(Random& random) {
  return rtf::Transform2<World, Body>(rtf::Rotation2<World, Body>::from_angle(random.angle()),
                                      rtf::Vector2<World>(random.uniform(-5, 5), random.uniform(-5, 5)));
}

}  // namespace

TEST_CASE("tangent: a twist is ordered (rho, omega) and its parts are vectors of its frame") {
  const rtf::Twist<Body> xi(rtf::Vector<Body>(1, 2, 3), rtf::Vector<Body>(0.1, 0.2, 0.3));
  CHECK(xi.eigen() == (Vec6() << 1, 2, 3, 0.1, 0.2, 0.3).finished());
  CHECK(xi.rho() == rtf::Vector<Body>(1, 2, 3));
  CHECK(xi.omega() == rtf::Vector<Body>(0.1, 0.2, 0.3));
  CHECK(xi.rotation_vector() == rtf::RotationVector<Body>(Eigen::Vector3d(0.1, 0.2, 0.3)));
  CHECK(rtf::Twist<Body>(rtf::RotationVector<Body>(Eigen::Vector3d(4, 5, 6))).eigen() ==
        (Vec6() << 0, 0, 0, 4, 5, 6).finished());
  static_assert(std::is_same_v<decltype(xi.rho()), rtf::Vector<Body>>);
  static_assert(sizeof(rtf::Twist<Body>) == 6 * sizeof(double));
  static_assert(sizeof(rtf::RotationVector<Body, float>) == 3 * sizeof(float));
  static_assert(sizeof(rtf::Twist2<Body>) == 3 * sizeof(double));
  static_assert(!std::is_convertible_v<Vec6, rtf::Twist<Body>>, "construction from Eigen is explicit");

  const rtf::Twist2<Body> xi2(rtf::Vector2<Body>(1, 2), 0.5);
  CHECK(xi2.eigen() == Eigen::Vector3d(1, 2, 0.5));
  CHECK(xi2.rho() == rtf::Vector2<Body>(1, 2));
  CHECK(xi2.omega() == 0.5);

  const rtf::RotationVector<Body> w(rtf::Vector<Body>(0, 0, 2));
  CHECK(w.angle() == 2.0);
  CHECK(w.vector() == rtf::Vector<Body>(0, 0, 2));
}

TEST_CASE("tangent: tangents of one frame form a vector space") {
  const rtf::Twist<Body> a(Vec6(1, 2, 3, 4, 5, 6)), b(Vec6(0.5, 0.5, 0.5, -1, -1, -1));
  CHECK((a + b).eigen() == Vec6(1.5, 2.5, 3.5, 3, 4, 5));
  CHECK((a - b).eigen() == Vec6(0.5, 1.5, 2.5, 5, 6, 7));
  CHECK((2.0 * a).eigen() == Vec6(2, 4, 6, 8, 10, 12));
  CHECK((a * 2.0) == 2.0 * a);
  CHECK((a / 2.0).eigen() == Vec6(0.5, 1, 1.5, 2, 2.5, 3));
  CHECK((-a).eigen() == -a.eigen());
  rtf::Twist<Body> c = a;
  c += b;
  c -= b;
  CHECK(c == a);
  c *= 3.0;
  c /= 3.0;
  CHECK(c.is_approx(a, 1e-15));
  CHECK(rtf::Twist<Body>::zero().eigen() == Vec6::Zero());
  CHECK(rtf::Twist<Body>() == rtf::Twist<Body>::zero());
  CHECK(a != b);
  CHECK(a.norm() == Approx(a.eigen().norm()));
  CHECK(a.squared_norm() == Approx(91.0));
  CHECK(a[3] == 4.0);
  CHECK(a.relabel<World>().eigen() == a.eigen());
  CHECK(a.cast<float>().eigen() == a.eigen().cast<float>());
  CHECK_FALSE(a.is_approx(rtf::Twist<Body>(Vec6(a.eigen() + Vec6::Constant(1e-6))), 1e-9));
  std::ostringstream os;
  os << rtf::Twist2<Body>(Eigen::Vector3d(1, 2, 3));
  CHECK(os.str() == "Twist2<Body>(1, 2, 3)");
}

TEST_CASE("tangent: hat and vee invert each other, and ad is the Lie bracket") {
  Random random;
  for (int i = 0; i < 20; ++i) {
    const rtf::Twist<Body> xi = random_twist<Body>(random, 2.0), eta = random_twist<Body>(random, 1.0);
    CHECK(rtf::Twist<Body>::vee(xi.hat()) == xi);
    const Eigen::Matrix4d bracket = xi.hat() * eta.hat() - eta.hat() * xi.hat();
    CHECK(max_abs_diff(Vec6(xi.ad() * eta.eigen()), rtf::Twist<Body>::vee(bracket).eigen()) < 1e-12);
    const rtf::RotationVector<Body> w = xi.rotation_vector();
    CHECK(rtf::RotationVector<Body>::vee(w.hat()) == w);
    CHECK(max_abs_diff(Eigen::Vector3d(w.hat() * eta.rho().eigen()), w.eigen().cross(eta.rho().eigen())) < 1e-15);
    const rtf::Twist2<Body> a = random_twist2<Body>(random, 2.0), b = random_twist2<Body>(random, 1.0);
    CHECK(rtf::Twist2<Body>::vee(a.hat()) == a);
    const Eigen::Matrix3d bracket2 = a.hat() * b.hat() - b.hat() * a.hat();
    CHECK(max_abs_diff(Eigen::Vector3d(a.ad() * b.eigen()), rtf::Twist2<Body>::vee(bracket2).eigen()) < 1e-12);
  }
}

TEST_CASE("tangent: exp of a tangent of F is a motion of F, the matrix exponential of its hat") {
  Random random;
  for (double angle : {0.0, 1e-9, 1e-4, 0.5, 2.0, pi - 1e-6}) {
    const rtf::Twist<Body> xi = random_twist<Body>(random, angle);
    const rtf::Transform<Body, Body> t = rtf::exp(xi);
    CHECK(max_abs_diff(t.matrix(), rtf_test::expm(xi.hat())) < 1e-12);
    CHECK(rtf::Transform<Body, Body>::exp(xi) == t);
    const rtf::Rotation<Body, Body> r = rtf::exp(xi.rotation_vector());
    CHECK(max_abs_diff(r.matrix(), rtf_test::expm(xi.rotation_vector().hat())) < 1e-12);
    const rtf::Twist2<Body> xi2 = random_twist2<Body>(random, angle);
    const rtf::Transform2<Body, Body> t2 = rtf::exp(xi2);
    CHECK(max_abs_diff(t2.matrix(), rtf_test::expm(xi2.hat())) < 1e-12);
    // The typed exp is the frame-free formula of a pose.
    CHECK(rtf::Transform<World, Body>::from_exp_coordinates(xi.eigen()).matrix() == t.matrix());
  }
}

TEST_CASE("tangent: log inverts exp near 0, in between and near pi, in the plane and in space") {
  Random random;
  for (double angle : {0.0, 1e-300, 1e-12, 1e-6, 1e-3, 0.1, 1.0, 3.0, pi - 1e-6, pi - 1e-12}) {
    for (int i = 0; i < 5; ++i) {
      const rtf::Twist<Body> xi = random_twist<Body>(random, angle);
      CHECK(rtf::log(rtf::exp(xi)).is_approx(xi, 1e-9));
      CHECK(rtf::exp(rtf::log(rtf::exp(xi))).is_approx(rtf::exp(xi), 1e-12));
      const rtf::RotationVector<Body> w = xi.rotation_vector();
      CHECK(rtf::log(rtf::exp(w)).is_approx(w, 1e-9));
      const double planar = i % 2 == 0 ? angle : -angle;
      const rtf::Twist2<Body> xi2 = random_twist2<Body>(random, planar);
      CHECK(rtf::log(rtf::exp(xi2)).is_approx(xi2, 1e-10));
      CHECK(rtf::exp(xi2).log() == rtf::log(rtf::exp(xi2)));
    }
  }
  // Exactly pi in the plane: the angle is +pi either way round, the motion the same.
  const rtf::Twist2<Body> half_turn(rtf::Vector2<Body>(1, 2), pi);
  CHECK(rtf::exp(rtf::log(rtf::exp(half_turn))).is_approx(rtf::exp(half_turn), 1e-12));
  // SE(2) exp by hand: a quarter turn with rho = (1, 0) moves along the arc of radius 2/pi.
  const rtf::Transform2<Body, Body> quarter = rtf::exp(rtf::Twist2<Body>(rtf::Vector2<Body>(1, 0), pi / 2));
  CHECK(quarter.translation().x() == Approx(2 / pi));
  CHECK(quarter.translation().y() == Approx(2 / pi));
}

TEST_CASE("tangent: the adjoint carries a twist of B into A, as T carries a point") {
  Random random;
  for (int i = 0; i < 20; ++i) {
    const rtf::Transform<World, Body> t = random_pose(random);
    const rtf::Twist<Body> xi = random_twist<Body>(random, 1.5);
    const rtf::Twist<World> xi_world = t * xi;
    // T exp(xi_b) T^-1 = exp(T * xi_b): a body perturbation is a world one carried over.
    CHECK((t * rtf::exp(xi) * t.inverse()).is_approx(rtf::exp(xi_world), 1e-12));
    CHECK((t * rtf::exp(xi)).is_approx(rtf::exp(xi_world) * t, 1e-12));
    CHECK(max_abs_diff(Vec6(t.adjoint() * xi.eigen()), xi_world.eigen()) < 1e-12);
    // The rotation part rotates omega like a vector of B.
    CHECK(xi_world.omega().is_approx(t.rotation() * xi.omega(), 1e-14));
    // Ad(T1 T2) = Ad(T1) Ad(T2), Ad(T^-1) = Ad(T)^-1, Ad(exp x) = exp(ad x).
    const rtf::Transform<Body, Link> t2(rtf::Rotation<Body, Link>::from_matrix(random.rotation()),
                                        rtf::Vector<Body>(random.vector(2.0)));
    CHECK(max_abs_diff(Eigen::Matrix<double, 6, 6>((t * t2).adjoint()),
                       Eigen::Matrix<double, 6, 6>(t.adjoint() * t2.adjoint())) < 1e-12);
    CHECK(max_abs_diff(Eigen::Matrix<double, 6, 6>(t.inverse().adjoint() * t.adjoint()),
                       Eigen::Matrix<double, 6, 6>::Identity()) < 1e-12);
    CHECK(max_abs_diff(rtf::exp(xi).adjoint(), rtf_test::expm(xi.ad())) < 1e-11);
    // SO(3): R exp(w_b) R^-1 = exp(R * w_b), and a rotation acts on twists as a transform
    // without translation.
    const rtf::RotationVector<Body> w = xi.rotation_vector();
    CHECK((t.rotation() * rtf::exp(w) * t.rotation().inverse()).is_approx(rtf::exp(t.rotation() * w), 1e-12));
    CHECK((t.rotation() * xi).is_approx(rtf::Transform<World, Body>(t.rotation()) * xi, 1e-15));
    CHECK(t.rotation().adjoint() == t.rotation().matrix());
    CHECK(max_abs_diff(rtf::exp(w).adjoint(), rtf_test::expm(w.ad())) < 1e-13);
    // SE(2) alike.
    const rtf::Transform2<World, Body> p = random_pose2(random);
    const rtf::Twist2<Body> eta = random_twist2<Body>(random, 1.0);
    CHECK((p * rtf::exp(eta) * p.inverse()).is_approx(rtf::exp(p * eta), 1e-12));
    CHECK(max_abs_diff(Eigen::Vector3d(p.adjoint() * eta.eigen()), (p * eta).eigen()) < 1e-12);
    CHECK(max_abs_diff(rtf::exp(eta).adjoint(), rtf_test::expm(eta.ad())) < 1e-11);
  }
}

TEST_CASE("tangent: a rotation angle is so(2), of a frame, and SO(2)'s adjoint is 1") {
  static_assert(sizeof(rtf::RotationAngle<Body>) == sizeof(double));
  static_assert(!std::is_convertible_v<double, rtf::RotationAngle<Body>>, "construction from the angle is explicit");
  static_assert(std::is_same_v<decltype(rtf::exp(rtf::RotationAngle<Body>())), rtf::Rotation2<Body, Body>>);
  static_assert(std::is_same_v<rtf::Rotation2<World, Body>::tangent_type<Body>, rtf::RotationAngle<Body>>);
  const rtf::RotationAngle<Body> a(0.5);
  CHECK(a.angle() == 0.5);
  CHECK(a.eigen() == Eigen::Matrix<double, 1, 1>(0.5));
  // hat, vee, and exp of the hat is the rotation.
  CHECK(a.hat() == (Eigen::Matrix2d() << 0, -0.5, 0.5, 0).finished());
  CHECK(rtf::RotationAngle<Body>::vee(a.hat()) == a);
  CHECK(max_abs_diff(rtf_test::expm(a.hat()), rtf::exp(a).matrix()) < 1e-15);
  CHECK(a.ad() == Eigen::Matrix<double, 1, 1>::Zero());
  CHECK(rtf::exp(a).adjoint() == rtf_test::expm(a.ad()));
  CHECK(rtf::exp(a) == rtf::Rotation2<Body, Body>::exp(0.5));
  std::ostringstream os;
  os << a;
  CHECK(os.str() == "RotationAngle<Body>(0.5)");
  // log inverts exp in (-pi, pi], and wraps outside it.
  for (double angle : {0.0, 1e-9, 0.3, -2.0, pi - 1e-9, pi}) {
    CHECK(rtf::log(rtf::exp(rtf::RotationAngle<Body>(angle))).angle() == Approx(angle).margin(1e-15));
  }
  CHECK(rtf::log(rtf::exp(rtf::RotationAngle<Body>(3 * pi / 2))).angle() == Approx(-pi / 2).margin(1e-15));
  CHECK(std::abs(rtf::log(rtf::exp(rtf::RotationAngle<Body>(-pi))).angle()) == Approx(pi).margin(1e-15));
  // The adjoint action relabels: R exp(a_b) R^-1 = exp(R * a_b), and the angle is unchanged.
  Random random;
  for (int i = 0; i < 10; ++i) {
    const rtf::Rotation2<World, Body> r = rtf::Rotation2<World, Body>::from_angle(random.angle());
    const rtf::RotationAngle<Body> b(random.angle());
    const rtf::RotationAngle<World> carried = r * b;
    CHECK(carried.angle() == b.angle());
    CHECK((r * rtf::exp(b) * r.inverse()).is_approx(rtf::exp(carried), 1e-15));
    CHECK(r.adjoint() == Eigen::Matrix<double, 1, 1>::Identity());
    // rplus and lplus agree in SO(2), and rminus and lminus.
    const rtf::Rotation2<World, Body> q = rtf::Rotation2<World, Body>::from_angle(random.angle());
    CHECK(rtf::rplus(r, rtf::rminus(q, r)).is_approx(q, 1e-15));
    CHECK(rtf::lplus(rtf::lminus(q, r), r).is_approx(q, 1e-15));
    CHECK(rtf::rminus(q, r).angle() == Approx(rtf::lminus(q, r).angle()).margin(1e-15));
  }
}

TEST_CASE("tangent: rplus, rminus, lplus and lminus are typed by the side they perturb") {
  Random random;
  for (int i = 0; i < 20; ++i) {
    const rtf::Transform<World, Body> x = random_pose(random), y = random_pose(random);
    const rtf::Twist<Body> right = rtf::rminus(y, x);
    const rtf::Twist<World> left = rtf::lminus(y, x);
    static_assert(std::is_same_v<decltype(rtf::rplus(x, right)), rtf::Transform<World, Body>>);
    CHECK(rtf::rplus(x, right).is_approx(y, 1e-11));
    CHECK(rtf::lplus(left, x).is_approx(y, 1e-11));
    CHECK(rtf::rplus(x, right) == x * rtf::exp(right));
    CHECK(rtf::lplus(left, x) == rtf::exp(left) * x);
    // The two differences are one motion seen from each side: left = x * right.
    CHECK(rtf::exp(left).is_approx(rtf::exp(x * right), 1e-11));
    CHECK(rtf::rminus(x, x).eigen().norm() < 1e-15);
    const rtf::Rotation<World, Body> r = x.rotation(), q = y.rotation();
    CHECK(rtf::rplus(r, rtf::rminus(q, r)).is_approx(q, 1e-12));
    CHECK(rtf::lplus(rtf::lminus(q, r), r).is_approx(q, 1e-12));
    const rtf::Transform2<World, Body> a = random_pose2(random), b = random_pose2(random);
    CHECK(rtf::rplus(a, rtf::rminus(b, a)).is_approx(b, 1e-12));
    CHECK(rtf::lplus(rtf::lminus(b, a), a).is_approx(b, 1e-12));
  }
}

TEST_CASE("tangent: a pose's exponential coordinates are the same read in either frame") {
  Random random;
  const rtf::Transform<World, Body> t = random_pose(random);
  const Vec6 xi = t.to_exp_coordinates();
  // Ad(T) xi = xi for T = exp(xi): why the frame-free coordinates carry no frame.
  CHECK(max_abs_diff(Vec6(t.adjoint() * xi), xi) < 1e-12);
  CHECK(rtf::Transform<World, Body>::from_exp_coordinates(xi).is_approx(t, 1e-12));
  const rtf::Transform2<World, Body> p = random_pose2(random);
  CHECK(max_abs_diff(Eigen::Vector3d(p.adjoint() * p.to_exp_coordinates()), p.to_exp_coordinates()) < 1e-12);
  CHECK(rtf::Transform2<World, Body>::from_exp_coordinates(p.to_exp_coordinates()).is_approx(p, 1e-12));
}

TEST_CASE("tangent: exp and log of NaN propagate NaN, never a number") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(rtf::exp(rtf::Twist<Body>(Vec6(0, 0, 0, nan, 0, 0))).matrix().hasNaN());
  CHECK(rtf::exp(rtf::Twist2<Body>(Eigen::Vector3d(0, nan, 0))).matrix().hasNaN());
  CHECK(rtf::exp(rtf::RotationVector<Body>(Eigen::Vector3d(nan, 0, 0))).matrix().hasNaN());
  CHECK(rtf::exp(rtf::RotationAngle<Body>(nan)).matrix().hasNaN());
}
