// Tests for the try_ twin of every throwing factory (rtf/error.hpp's Verdict): on valid input
// it returns exactly what the throwing spelling returns, on invalid input std::nullopt where
// the throwing spelling throws rtf::InvalidArgument.
#include <rtf/rtf.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <optional>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using R = rtf::Rotation<World, Body>;
using R2 = rtf::Rotation2<World, Body>;
using K = rtf::Intrinsics<double>;
using T = rtf::Transform<World, Body>;
using T2 = rtf::Transform2<World, Body>;

namespace {
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// Checks one factory: `good` and `bad` are nullary calls of the throwing spelling,
/// `try_good` and `try_bad` of the try_ spelling, on the same valid and invalid inputs.
template <class Good, class TryGood, class Bad, class TryBad>
void check_twins(Good good, TryGood try_good, Bad bad, TryBad try_bad) {
  const auto value = good();
  const auto maybe = try_good();
  REQUIRE(maybe.has_value());
  CHECK(*maybe == value);
  CHECK_THROWS_AS(bad(), rtf::InvalidArgument);
  CHECK_FALSE(try_bad().has_value());
}
}  // namespace

TEST_CASE("checked factories: Rotation's parameterizations have try_ twins") {
  const Eigen::Vector3d axis(1, 2, 3);
  check_twins([&] { return R::from_axis_angle(axis, 0.4); }, [&] { return R::try_from_axis_angle(axis, 0.4); },
              [&] { return R::from_axis_angle(Eigen::Vector3d::Zero(), 0.4); },
              [&] { return R::try_from_axis_angle(Eigen::Vector3d::Zero(), 0.4); });
  check_twins(
      [&] {
        return R::from_axis_angle(rtf::AxisAngle<double>{axis, 0.4});
      },
      [&] {
        return R::try_from_axis_angle(rtf::AxisAngle<double>{axis, 0.4});
      },
      [&] { return R::from_axis_angle(axis, not_a_number); },
      [&] { return R::try_from_axis_angle(axis, not_a_number); });
  check_twins([&] { return R::from_rotation_vector(Eigen::Vector3d(0.1, 0.2, 0.3)); },
              [&] { return R::try_from_rotation_vector(Eigen::Vector3d(0.1, 0.2, 0.3)); },
              [&] { return R::from_rotation_vector(Eigen::Vector3d(0, not_a_number, 0)); },
              [&] { return R::try_from_rotation_vector(Eigen::Vector3d(0, not_a_number, 0)); });
  check_twins([&] { return R::from_quaternion(Eigen::Quaterniond(1, 2, 3, 4)); },
              [&] { return R::try_from_quaternion(Eigen::Quaterniond(1, 2, 3, 4)); },
              [&] { return R::from_quaternion(Eigen::Quaterniond(0, 0, 0, 0)); },
              [&] { return R::try_from_quaternion(Eigen::Quaterniond(0, 0, 0, 0)); });
  check_twins([&] { return R::from_wxyz(1, 2, 3, 4); }, [&] { return R::try_from_wxyz(1, 2, 3, 4); },
              [&] { return R::from_wxyz(not_a_number, 0, 0, 1); },
              [&] { return R::try_from_wxyz(not_a_number, 0, 0, 1); });
  check_twins([&] { return R::from_xyzw(1, 2, 3, 4); }, [&] { return R::try_from_xyzw(1, 2, 3, 4); },
              [&] { return R::from_xyzw(0, 0, 0, 0); }, [&] { return R::try_from_xyzw(0, 0, 0, 0); });
  check_twins([&] { return R::template from_euler<rtf::rpy>(0.1, 0.2, 0.3); },
              [&] { return R::template try_from_euler<rtf::rpy>(0.1, 0.2, 0.3); },
              [&] { return R::template from_euler<rtf::euler_zyz>(0.1, not_a_number, 0.3); },
              [&] { return R::template try_from_euler<rtf::euler_zyz>(0.1, not_a_number, 0.3); });
  Eigen::Matrix3d rank_one = Eigen::Matrix3d::Zero();
  rank_one(0, 0) = 1;
  const Eigen::Matrix3d skewed = Eigen::Matrix3d::Identity() + 0.1 * Eigen::Matrix3d::Ones();
  check_twins([&] { return R::nearest(skewed); }, [&] { return R::try_nearest(skewed); },
              [&] { return R::nearest(rank_one); }, [&] { return R::try_nearest(rank_one); });
  check_twins([&] { return R::from_matrix(Eigen::Matrix3d::Identity()); },
              [&] { return R::try_from_matrix(Eigen::Matrix3d::Identity()); }, [&] { return R::from_matrix(skewed); },
              [&] { return R::try_from_matrix(skewed); });
}

TEST_CASE("checked factories: Rotation2, Transform and Transform2 have try_ twins") {
  check_twins([] { return R2::from_angle(0.3); }, [] { return R2::try_from_angle(0.3); },
              [] { return R2::from_angle(not_a_number); }, [] { return R2::try_from_angle(not_a_number); });
  const Eigen::Matrix2d scaled = 2.0 * R2::from_angle(0.3).matrix();
  check_twins([&] { return R2::nearest(scaled); }, [&] { return R2::try_nearest(scaled); },
              [] { return R2::nearest(Eigen::Matrix2d::Zero()); },
              [] { return R2::try_nearest(Eigen::Matrix2d::Zero()); });
  check_twins([&] { return R2::from_matrix(R2::from_angle(0.3).matrix()); },
              [&] { return R2::try_from_matrix(R2::from_angle(0.3).matrix()); },
              [&] { return R2::from_matrix(scaled); }, [&] { return R2::try_from_matrix(scaled); });
  Eigen::Matrix4d not_rigid = Eigen::Matrix4d::Identity();
  not_rigid(3, 0) = 0.5;
  check_twins([] { return T::from_matrix(Eigen::Matrix4d::Identity()); },
              [] { return T::try_from_matrix(Eigen::Matrix4d::Identity()); }, [&] { return T::from_matrix(not_rigid); },
              [&] { return T::try_from_matrix(not_rigid); });
  check_twins([] { return T2::from_matrix(Eigen::Matrix3d::Identity()); },
              [] { return T2::try_from_matrix(Eigen::Matrix3d::Identity()); },
              [] { return T2::from_matrix(Eigen::Matrix3d::Zero()); },
              [] { return T2::try_from_matrix(Eigen::Matrix3d::Zero()); });
}

TEST_CASE("checked factories: the projective types have try_ twins") {
  using A = rtf::Affine<World, World, double, 3>;
  const A scaling = A::scaling(2.0);
  const A flat = A::scaling(Eigen::Vector3d(1, 1, 0));
  check_twins([&] { return scaling.inverse(); }, [&] { return scaling.try_inverse(); }, [&] { return flat.inverse(); },
              [&] { return flat.try_inverse(); });
  const rtf::Point<World> p(1, 2, 3);
  check_twins([&] { return A::reflection(p, rtf::Vector<World>(0, 0, 1)); },
              [&] { return A::try_reflection(p, rtf::Vector<World>(0, 0, 1)); },
              [&] { return A::reflection(p, rtf::Vector<World>()); },
              [&] { return A::try_reflection(p, rtf::Vector<World>()); });
  using P = rtf::Projective<World, World, double, 2>;
  Eigen::Matrix3d singular = Eigen::Matrix3d::Ones();
  const P h(Eigen::Matrix3d(Eigen::Matrix3d::Identity() + 0.2 * Eigen::Matrix3d::Ones()));
  check_twins([&] { return h.inverse(); }, [&] { return h.try_inverse(); }, [&] { return P(singular).inverse(); },
              [&] { return P(singular).try_inverse(); });
  using H = rtf::Homogeneous<World, double, 2>;
  check_twins([] { return H::at_infinity(rtf::Vector2<World>(1, 2)); },
              [] { return H::try_at_infinity(rtf::Vector2<World>(1, 2)); },
              [] { return H::at_infinity(rtf::Vector2<World>()); },
              [] { return H::try_at_infinity(rtf::Vector2<World>()); });
  const rtf::Point2<World> a(0, 0), b(1, 1);
  check_twins([&] { return rtf::join(a, b); }, [&] { return rtf::try_join(a, b); }, [&] { return rtf::join(a, a); },
              [&] { return rtf::try_join(a, a); });
  const rtf::Line2<World> l(1, 0, 0), m(0, 1, -1);
  check_twins([&] { return rtf::meet(l, m); }, [&] { return rtf::try_meet(l, m); }, [&] { return rtf::meet(l, l); },
              [&] { return rtf::try_meet(l, l); });
}

TEST_CASE("checked factories: Intrinsics and Camera have try_ twins") {
  check_twins([] { return K(500, 510, 320, 240, 0.5); }, [] { return K::try_from_parameters(500, 510, 320, 240, 0.5); },
              [] { return K(500, -1, 320, 240); }, [] { return K::try_from_parameters(500, -1, 320, 240); });
  check_twins([] { return K::from_focal(5, 100, 320, 240); }, [] { return K::try_from_focal(5, 100, 320, 240); },
              [] { return K::from_focal(0, 100, 320, 240); }, [] { return K::try_from_focal(0, 100, 320, 240); });
  Eigen::Matrix3d lower = K(500, 500, 320, 240).matrix();
  lower(1, 0) = 3;
  check_twins([] { return K::from_matrix(K(500, 510, 320, 240).matrix()); },
              [] { return K::try_from_matrix(K(500, 510, 320, 240).matrix()); }, [&] { return K::from_matrix(lower); },
              [&] { return K::try_from_matrix(lower); });
  using C = rtf::Camera<Camera, World>;
  const K k(500, 500, 320, 240);
  const rtf::Point<World> eye(1, 2, 3), target(0, 0, 0);
  const rtf::Vector<World> up(0, 0, 1);
  check_twins([&] { return C::look_at(k, eye, target, up); }, [&] { return C::try_look_at(k, eye, target, up); },
              [&] { return C::look_at(k, eye, eye, up); }, [&] { return C::try_look_at(k, eye, eye, up); });
  const Eigen::Matrix<double, 3, 4> p = C::look_at(k, eye, target, up).projection_matrix();
  Eigen::Matrix<double, 3, 4> rank_deficient = p;
  rank_deficient.row(2) = rank_deficient.row(1);
  check_twins([&] { return C::from_projection_matrix(p); }, [&] { return C::try_from_projection_matrix(p); },
              [&] { return C::from_projection_matrix(rank_deficient); },
              [&] { return C::try_from_projection_matrix(rank_deficient); });
}
