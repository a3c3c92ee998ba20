// Tests for Transform::exp and Transform::log (SE(3)), twists ordered (rho, omega).
#include <rtf/motion.hpp>
#include <rtf/transform.hpp>

#include <cmath>
#include <vector>

#include "catch.hpp"
#include "dual.hpp"
#include "matrix_exponential.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using T = rtf::Transform<World, Body>;
using Twist = Eigen::Matrix<double, 6, 1>;

namespace {
// The 4x4 matrix of a twist, [[omega]x rho; 0 0], whose matrix exponential is exp(xi).
Eigen::Matrix4d hat(const Twist& xi) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<3, 3>() = rtf::detail::skew(Eigen::Vector3d(xi.tail<3>()));
  m.topRightCorner<3, 1>() = xi.head<3>();
  return m;
}
Twist twist(const Eigen::Vector3d& rho, const Eigen::Vector3d& omega) {
  Twist xi;
  xi << rho, omega;
  return xi;
}
}  // namespace

TEST_CASE("transform exp/log: exp is the matrix exponential of the twist") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const Twist xi = twist(random.vector(5.0), random.vector().normalized() * random.uniform(0, pi));
    CHECK(max_abs_diff(T::from_exp_coordinates(xi).matrix(), rtf_test::expm(hat(xi))) < 1e-12);
  }
}

TEST_CASE("transform exp/log: the twist order is (rho, omega)") {
  const Eigen::Vector3d rho(1, 2, 3);
  CHECK(T::from_exp_coordinates(twist(rho, Eigen::Vector3d::Zero()))
            .is_approx(rtf::trans<World>(rho).relabel<World, Body>(), 0.0));
  const Eigen::Vector3d omega(0, 0, 0.5);
  CHECK(T::from_exp_coordinates(twist(Eigen::Vector3d::Zero(), omega))
            .rotation()
            .is_approx(rtf::rot_z<World>(0.5).relabel<World, Body>(), 1e-15));
  CHECK(T::identity().to_exp_coordinates() == Twist::Zero());
}

TEST_CASE("transform exp/log: log inverts exp near 0, in between and near pi") {
  const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                          Eigen::Vector3d(1, 1, 1).normalized(),
                                          Eigen::Vector3d(1, -2, 3).normalized()};
  for (const Eigen::Vector3d& k : axes) {
    for (double angle : {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 1.0, pi / 2, 3.0, pi - 1e-6, pi - 1e-9}) {
      CAPTURE(k.transpose(), angle);
      const Twist xi = twist(Eigen::Vector3d(0.5, -1.5, 2.0), angle * k);
      const T t = T::from_exp_coordinates(xi);
      CHECK(max_abs_diff(t.to_exp_coordinates(), xi) < 1e-10);
      CHECK(T::from_exp_coordinates(t.to_exp_coordinates()).is_approx(t, 1e-12));
    }
  }
}

TEST_CASE("transform exp/log: exp(log(T)) = T on random transforms and at exactly pi") {
  Random random;
  for (int i = 0; i < 1000; ++i) {
    const T t(rtf::Rotation<World, Body>(random.rotation()), rtf::Vector<World>(random.vector()));
    CHECK(T::from_exp_coordinates(t.to_exp_coordinates()).is_approx(t, 1e-12));
  }
  const Eigen::Vector3d k = Eigen::Vector3d(2, -1, 2) / 3;
  const T half_turn(rtf::Rotation<World, Body>(Eigen::Matrix3d(2 * k * k.transpose() - Eigen::Matrix3d::Identity())),
                    rtf::Vector<World>(1, 2, 3));
  const Twist xi = half_turn.to_exp_coordinates();
  CHECK(xi.tail<3>().norm() == Approx(pi).epsilon(1e-15));
  CHECK(T::from_exp_coordinates(xi).is_approx(half_turn, 1e-12));
}

TEST_CASE("transform exp/log: derivatives through exp stay finite at the zero twist") {
  // d/ds exp(s xi) at s = 0 is the twist itself: the translation's derivative is rho.
  using D = Dual;
  const Eigen::Matrix<D, 6, 1> xi =
      (Eigen::Matrix<D, 6, 1>() << D(0, 1), D(0, 2), D(0, 3), D(0, 0.1), D(0, 0.2), D(0, 0.3)).finished();
  const auto t = rtf::Transform<World, Body, D>::from_exp_coordinates(xi);
  CHECK(t.translation().x().b == Approx(1));
  CHECK(t.translation().z().b == Approx(3));
  CHECK(t.rotation().matrix()(1, 0).b == Approx(0.3));  // [omega]x entry (1, 0) = omega_z
  const auto w =
      rtf::Rotation<World, Body, D>::from_rotation_vector_unchecked(Eigen::Matrix<D, 3, 1>(D(0, 1), D(0), D(0)))
          .to_rotation_vector();
  CHECK(w.x().b == Approx(1));
  CHECK(std::isfinite(w.y().b));
}
