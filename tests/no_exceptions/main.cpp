// rtf built with exceptions disabled (-fno-exceptions): every class template compiles (each
// is explicitly instantiated below, so every member is), the try_ API answers as it does
// with exceptions, and a failed check of the throwing API calls the error handler instead
// of throwing: rtf::print_and_abort unless rtf::set_error_handler installed another.
//
// The program's first argument says what to do:
//   try        run the try_ checks; exit 0 when all pass
//   default    break a check with the default handler installed (must abort, message on stderr)
//   custom     install a handler that prints the message and exits with 42, then break a check
//   returning  install a handler that returns; rtf must abort after it
#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "instantiate_all.hpp"

#if RTF_EXCEPTIONS
#error "tests/no_exceptions must be compiled with exceptions disabled (-fno-exceptions)"
#endif

RTF_FRAME(World);
RTF_FRAME(Body);
RTF_FRAME(Cam);

// One scalar is enough here: whether a member compiles without exceptions does not depend on
// it (tests/property/group_axioms.cpp instantiates both, with exceptions).
RTF_INSTANTIATE_EVERY_CLASS(double, World, Body, Cam)

namespace {

int failures = 0;

void expect(bool condition, const char* what, int line) {
  if (!condition) {
    std::fprintf(stderr, "main.cpp:%d: expected %s\n", line, what);
    ++failures;
  }
}
#define EXPECT(...) expect(static_cast<bool>(__VA_ARGS__), #__VA_ARGS__, __LINE__)

using R = rtf::Rotation<World, Body>;
using R2 = rtf::Rotation2<World, Body>;
using T = rtf::Transform<World, Body>;
using T2 = rtf::Transform2<World, Body>;
using A3 = rtf::Affine<World, Body, double, 3>;
using P3 = rtf::Projective<World, Body, double, 3>;
using H2 = rtf::Homogeneous<World, double, 2>;
using H3 = rtf::Homogeneous<World, double, 3>;
using K = rtf::Intrinsics<double>;
using C = rtf::Camera<Cam, World>;

int check_try_api() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  const Eigen::Matrix4d i4 = Eigen::Matrix4d::Identity();

  // Rotations: every checked factory, valid and invalid input.
  EXPECT(R::try_from_matrix(i3).has_value());
  EXPECT(!R::try_from_matrix(Eigen::Matrix3d(2 * i3)));
  EXPECT(R::try_from_euler<rtf::rpy>(0.1, 0.2, 0.3).has_value());
  EXPECT(!R::try_from_euler<rtf::rpy>(nan, 0.2, 0.3));
  EXPECT(R::try_from_axis_angle(Eigen::Vector3d(0, 0, 2), 0.5).has_value());
  EXPECT(!R::try_from_axis_angle(Eigen::Vector3d::Zero(), 0.5));
  EXPECT(R::try_from_rotation_vector(Eigen::Vector3d(0.1, 0, 0)).has_value());
  EXPECT(!R::try_from_rotation_vector(Eigen::Vector3d(nan, 0, 0)));
  EXPECT(R::try_from_wxyz(1, 0, 0, 0).has_value());
  EXPECT(!R::try_from_wxyz(0, 0, 0, 0));
  EXPECT(!R::try_from_xyzw(0, 0, nan, 1));
  EXPECT(R::try_nearest(Eigen::Matrix3d(1.01 * i3)).has_value());
  EXPECT(!R::try_nearest(Eigen::Matrix3d::Zero()));
  EXPECT(R2::try_from_angle(0.3).has_value());
  EXPECT(!R2::try_from_angle(nan));
  EXPECT(!R2::try_from_matrix(Eigen::Matrix2d(3 * Eigen::Matrix2d::Identity())));
  EXPECT(!R2::try_nearest(Eigen::Matrix2d::Zero()));

  // Transforms.
  EXPECT(T::try_from_matrix(i4).has_value());
  Eigen::Matrix4d bad_row = i4;
  bad_row(3, 0) = 0.5;
  EXPECT(!T::try_from_matrix(bad_row));
  EXPECT(!T2::try_from_matrix(Eigen::Matrix3d(2 * i3)));

  // Affine and projective maps, points at infinity, lines.
  EXPECT(!A3::scaling(0.0).try_inverse());
  EXPECT(A3::scaling(2.0).try_inverse().has_value());
  EXPECT(!A3::scaling(2.0).try_to_transform());
  EXPECT(!P3(Eigen::Matrix4d(Eigen::Vector4d(1, 1, 0, 1).asDiagonal())).try_inverse());  // rank 3
  EXPECT(P3(i4).try_to_affine().has_value());
  EXPECT(!H3::at_infinity(rtf::Vector<World>(1, 0, 0)).try_to_point());
  EXPECT(H3(rtf::Point<World>(1, 2, 3)).try_to_point().has_value());
  EXPECT(!H3::try_at_infinity(rtf::Vector<World>(0, 0, 0)));
  const rtf::Point2<World> p(1, 2);
  EXPECT(!rtf::try_join(p, p));
  EXPECT(rtf::try_join(p, rtf::Point2<World>(3, 4)).has_value());
  const rtf::Line2<World> l(0, 1, -1), parallel(0, 2, 3);
  EXPECT(rtf::try_meet(l, parallel).has_value());  // the point at infinity of both
  EXPECT(!rtf::try_meet(l, l));
  EXPECT(!H2::try_at_infinity(rtf::Vector2<World>(0, 0)));

  // Intrinsics and cameras.
  EXPECT(K::try_from_parameters(500, 500, 320, 240).has_value());
  EXPECT(!K::try_from_parameters(0, 500, 320, 240));
  EXPECT(!K::try_from_focal(nan, 1, 0, 0));
  EXPECT(!K::try_from_matrix(Eigen::Matrix3d::Zero()));
  const K k(500, 500, 320, 240);
  const rtf::Point<World> eye(0, 0, -5), target(0, 0, 0);
  const rtf::Vector<World> up(0, -1, 0);
  EXPECT(C::try_look_at(k, eye, target, up).has_value());
  EXPECT(!C::try_look_at(k, eye, eye, up));
  EXPECT(!C::try_from_projection_matrix(Eigen::Matrix<double, 3, 4>::Zero()));
  const C camera = *C::try_look_at(k, eye, target, up);
  EXPECT(C::try_from_projection_matrix(camera.projection_matrix()).has_value());
  EXPECT(camera.try_project(target).has_value());
  EXPECT(!camera.try_project(rtf::Point<World>(0, 0, -10)));
  return failures;
}

void print_and_exit_42(const char* message) {
  std::printf("custom handler: %s\n", message);
  std::fflush(stdout);
  std::_Exit(42);
}

void print_and_return(const char* message) {
  std::printf("returning handler: %s\n", message);
  std::fflush(stdout);
}

// A check that fails: the throwing factory's message names it.
void break_a_check() { (void)R::from_matrix(Eigen::Matrix3d(2 * Eigen::Matrix3d::Identity())); }

}  // namespace

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "try";
  if (std::strcmp(mode, "try") == 0) {
    EXPECT(rtf::error_handler() == &rtf::print_and_abort);
    const int failed = check_try_api();
    if (failed == 0) std::printf("every try_ check passed\n");
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  if (std::strcmp(mode, "default") == 0) {
    break_a_check();
  } else if (std::strcmp(mode, "custom") == 0) {
    if (rtf::set_error_handler(&print_and_exit_42) != &rtf::print_and_abort) return 3;
    if (rtf::error_handler() != &print_and_exit_42) return 4;
    (void)T::from_matrix(Eigen::Matrix4d::Zero());
  } else if (std::strcmp(mode, "returning") == 0) {
    rtf::set_error_handler(&print_and_return);
    break_a_check();
  } else if (std::strcmp(mode, "reset") == 0) {
    // nullptr puts the default back.
    rtf::set_error_handler(&print_and_return);
    if (rtf::set_error_handler(nullptr) != &print_and_return) return 5;
    return rtf::error_handler() == &rtf::print_and_abort ? EXIT_SUCCESS : 6;
  }
  std::printf("the failed check returned to its caller\n");
  return EXIT_SUCCESS;
}
