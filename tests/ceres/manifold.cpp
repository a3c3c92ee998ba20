// Tests of rtf/ceres.hpp with Ceres' own manifold test helpers (ceres/manifold_test_utils.h:
// Plus(x, 0) = x, Minus(x, x) = 0, Minus(Plus(x, d), x) = d, Plus(x, Minus(y, x)) = y, and
// PlusJacobian, MinusJacobian and RightMultiplyByPlusJacobian against numeric derivatives) for
// Rotation and Transform blocks, both sides; and that each side's step is the tangent its type
// names.
#include <rtf/ceres.hpp>

#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>

namespace {

RTF_FRAME(World);
RTF_FRAME(Body);

using ceres::Vector;  // the name manifold_test_utils.h's macros expect
using Rotation = rtf::Rotation<World, Body>;
using Transform = rtf::Transform<World, Body>;

std::mt19937_64 rng(20261220);

Eigen::Vector3d random_vector(double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}
Rotation random_rotation() {
  std::uniform_real_distribution<double> angle(0.0, 3.1);
  return Rotation::from_axis_angle(random_vector(1.0), angle(rng));
}
Transform random_transform() { return Transform(random_rotation(), rtf::Vector<World>(random_vector(5.0))); }

template <class Value>
Vector block_of(const Value& v) {
  Vector b(rtf::ceres_block_size<Value>);
  rtf::to_ceres_block(v, b.data());
  return b;
}

template <class Manifold, class Sample>
void check_invariants(const Manifold& manifold, Sample sample, double step) {
  using namespace ceres;  // the matchers of EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD
  for (int trial = 0; trial < 20; ++trial) {
    const Vector x = block_of(sample());
    const Vector y = block_of(sample());
    const Vector delta = Vector::Random(manifold.TangentSize()) * step;
    constexpr double kTolerance = 1e-9;
    EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, kTolerance);
  }
}

}  // namespace

TEST(CeresManifold, RotationRightHoldsCeresInvariants) {
  check_invariants(rtf::CeresManifold<Rotation>(), random_rotation, 1.0);
}
TEST(CeresManifold, RotationLeftHoldsCeresInvariants) {
  check_invariants(rtf::CeresManifold<Rotation, rtf::Left>(), random_rotation, 1.0);
}
TEST(CeresManifold, TransformRightHoldsCeresInvariants) {
  check_invariants(rtf::CeresManifold<Transform>(), random_transform, 1.0);
}
TEST(CeresManifold, TransformLeftHoldsCeresInvariants) {
  check_invariants(rtf::CeresManifold<Transform, rtf::Left>(), random_transform, 1.0);
}

TEST(CeresManifold, StepsAreTheTangentsTheirSideNames) {
  static_assert(std::is_same_v<rtf::CeresManifold<Transform>::tangent_type, rtf::Twist<Body>>);
  static_assert(std::is_same_v<rtf::CeresManifold<Transform, rtf::Left>::tangent_type, rtf::Twist<World>>);
  static_assert(std::is_same_v<rtf::CeresManifold<Rotation>::tangent_type, rtf::RotationVector<Body>>);
  static_assert(rtf::ceres_block_size<Transform> == 12 && rtf::ceres_block_size<Rotation> == 9);
  const Transform x = random_transform();
  const rtf::Twist<Body> delta(rtf::Vector<Body>(random_vector(1.0)), rtf::Vector<Body>(random_vector(0.5)));
  Vector moved(12);
  const Vector bx = block_of(x);
  rtf::CeresManifold<Transform>().Plus(bx.data(), delta.eigen().data(), moved.data());
  EXPECT_TRUE(rtf::from_ceres_block<Transform>(moved.data()).is_approx(x * rtf::exp(delta), 1e-14));
  const rtf::Twist<World> delta_world = x * delta;
  rtf::CeresManifold<Transform, rtf::Left>().Plus(bx.data(), delta_world.eigen().data(), moved.data());
  EXPECT_TRUE(rtf::from_ceres_block<Transform>(moved.data()).is_approx(x * rtf::exp(delta), 1e-12));
  // The block is the value's storage: the round trip is exact.
  EXPECT_EQ(rtf::from_ceres_block<Transform>(bx.data()), x);
}
