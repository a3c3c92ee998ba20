// rtf/fmt.hpp: fmt::format("{}", x) writes what `os << x` writes, for one value of every
// type of rtf that prints, and fmt's fill, alignment and width apply to the whole text.
#include <rtf/fmt.hpp>

#include <fmt/format.h>

#include <Eigen/Core>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

template <class T>
std::string streamed(const T& x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// fmt's text of x is operator<<'s, and fmt knows the type at compile time.
template <class T>
void check_format(const T& x) {
  static_assert(fmt::is_formattable<T>::value);
  CHECK(fmt::format("{}", x) == streamed(x));
}

}  // namespace

TEST_CASE("fmt: points, vectors and batches print as operator<< prints them") {
  check_format(rtf::Point<Camera>(1, 2, 3));
  check_format(rtf::Vector<World>(0, 0, 1));
  check_format(rtf::Point2<World>(1, 2));
  check_format(rtf::Vector2<World>(3, 4));
  check_format(rtf::Points<Body>(5));
  check_format(rtf::Points<Body>(std::vector<rtf::Point<Body>>{rtf::Point<Body>(1, 2, 3), rtf::Point<Body>(4, 5, 6)}));
  CHECK(fmt::format("{}", rtf::Point<Camera, float>(0.5f, 1, 2)) == "Point<Camera>(0.5, 1, 2)");
}

TEST_CASE("fmt: rotations, transforms, tangents and Jacobians print as operator<< prints them") {
  std::mt19937_64 rng(70);
  const Eigen::Isometry3d pose = random_isometry(rng);
  check_format(rtf::Rotation<World, Body>(pose.linear()));
  check_format(rtf::Rotation<World, Body>(pose.linear()).to_axis_angle());
  check_format(rtf::Rotation<World, Body>(pose.linear()).to_euler<rtf::rpy>());
  check_format(rtf::EulerAngles<double>(rtf::Rotation<World, Body>(pose.linear()).to_euler<rtf::euler_zyz>()));
  check_format(rtf::Rotation2<World, Body>::exp(0.25));
  check_format(rtf::Transform<World, Body>(pose));
  check_format(rtf::trans<World>(2.0, 0.0));
  check_format(rtf::RotationVector<Body>(rtf::Vector<Body>(0.1, 0.2, 0.3)));
  check_format(rtf::Twist<Body>(rtf::Vector<Body>(1, 2, 3), rtf::Vector<Body>(0.1, 0.2, 0.3)));
  check_format(rtf::RotationAngle<Body>(Eigen::Matrix<double, 1, 1>(0.5)));
  check_format(rtf::Twist2<Body>(Eigen::Vector3d(1, 2, 3)));
  check_format(rtf::Jacobian<rtf::Twist<World>, rtf::Twist<World>>::identity());
  check_format(rtf::Jacobian<rtf::Pixel<double>, rtf::Twist<Body>>(Eigen::Matrix<double, 2, 6>::Constant(0.5)));
}

TEST_CASE("fmt: projective maps, homogeneous points and lines print as operator<< prints them") {
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h(3, 0) = 0.5;
  check_format(rtf::Affine<World, Body>(Eigen::Matrix3d::Identity() * 2, Eigen::Vector3d(1, 2, 3)));
  check_format(rtf::Projective<World, Body>(h));
  check_format(rtf::Homogeneous<World>(Eigen::Vector4d(1, 2, 3, 0)));
  check_format(rtf::Line2<World>(1, -1, 0.5));
}

TEST_CASE("fmt: cameras, lens models and pixels print as operator<< prints them") {
  const rtf::Intrinsics<double> k(500, 510, 320, 240);
  check_format(k);
  check_format(rtf::NoDistortion<double>());
  check_format(rtf::RadialTangential<double>{-0.28, 0.07, 0.001, -0.002, 0.01});
  check_format(rtf::Fisheye<double>{0.1, -0.01, 0.001, 0.0001});
  check_format(rtf::Unified<double>(0.9));
  check_format(rtf::ExtendedUnified<double>(0.6, 1.1));
  check_format(rtf::DoubleSphere<double>(-0.2, 0.6));
  check_format(rtf::FieldOfView<double>(0.9));
  check_format(rtf::RationalThinPrism<double>(-0.28, 0.07, 0.001, -0.002, 0.01, 0.1, -0.02, 0.003, 1e-3, 0, 0, 0));
  check_format(rtf::Camera<Camera, World>(k, rtf::Transform<Camera, World>()));
  check_format(rtf::Camera<Camera, World, rtf::Fisheye<double>>(k, rtf::Transform<Camera, World>(),
                                                                rtf::Fisheye<double>{0.1, 0, 0, 0}));
  check_format(rtf::Pixel<double>(12.5, 7));
  check_format(rtf::Pixels<double>(3));
}

TEST_CASE("fmt: fill, alignment and width apply to the whole text") {
  const rtf::Point<Camera> p(1, 2, 3);
  CHECK(fmt::format("[{:>26}]", p) == "[    Point<Camera>(1, 2, 3)]");
  CHECK(fmt::format("[{:*<24}]", p) == "[Point<Camera>(1, 2, 3)**]");
  CHECK(fmt::format("{} and {}", rtf::Pixel<double>(1, 2), rtf::Vector2<World>(3, 4)) ==
        "Pixel(1, 2) and Vector2<World>(3, 4)");
}
