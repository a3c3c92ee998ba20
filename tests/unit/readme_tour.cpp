// The README's tour, verbatim, so that it cannot rot: it compiles, and its values are
// checked. (Its two compiler errors are tests/compile_fail snippets.)
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <type_traits>

#include "catch.hpp"

namespace readme {
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Tool);
RTF_FRAME(Link1);
RTF_FRAME(Camera);
RTF_FRAME(Odom);

// Inside the frames' namespace, so that they are the ones the tour's unqualified names find.
TEST_CASE("README tour: the code compiles and gives the values the text implies") {
  // --- begin README tour ---
  rtf::Transform<World, Base> T_world_base(rtf::Rotation<World, Base>::from_euler<rtf::rpy>(0, 0, 0.3),
                                           rtf::Vector<World>(1, 0, 0));
  rtf::Transform<Base, Tool> T_base_tool(rtf::Rotation<Base, Tool>::identity(), rtf::Vector<Base>(0, 0, 0.5));

  rtf::Transform<World, Tool> T_world_tool = T_world_base * T_base_tool;  // frames cancel: World <- Base <- Tool
  rtf::Point<World> tip = T_world_tool * rtf::Point<Tool>(0, 0, 0.1);     // a Point<Tool> in, a Point<World> out

  auto turned = rtf::rot_z<World>(0.5) * T_world_tool;    // about the fixed World z axis: pre-multiplied
  auto stepped = T_world_tool * rtf::trans_x<Tool>(0.2);  // along the tool's own x axis: post-multiplied

  rtf::Camera<Tool, World> camera(rtf::Intrinsics<double>(600, 600, 320, 240), T_world_tool.inverse());
  rtf::Pixel<double> px = camera.project(rtf::Point<World>(1, 0, 2));  // NaN if behind the camera
  // --- end README tour ---

  CHECK(tip.is_approx(rtf::Point<World>(1, 0, 0.6), 1e-15));
  // Turning about World z moves the tool's origin (1, 0, 0.5) on a circle about the z axis.
  CHECK(turned.origin().is_approx(rtf::Point<World>(std::cos(0.5), std::sin(0.5), 0.5), 1e-15));
  // Stepping along the tool's x, which is World's x turned by 0.3 about z.
  CHECK(stepped.origin().is_approx(rtf::Point<World>(1 + 0.2 * std::cos(0.3), 0.2 * std::sin(0.3), 0.5), 1e-15));
  // (1, 0, 2) is 1.5 m straight ahead of the tool camera, on its optical axis.
  CHECK(px.is_valid());
  CHECK(px.u() == Approx(320).margin(1e-9));
  CHECK(px.v() == Approx(240).margin(1e-9));
  CHECK_FALSE(camera.project(rtf::Point<World>(1, 0, 0)).is_valid());

  // --- begin README lens ---
  rtf::Intrinsics<double> K(820, 810, 330, 250);
  rtf::RadialTangential<double> lens(-0.28, 0.07, 1e-3, -2e-4, 0.01);  // OpenCV's k1 k2 p1 p2 k3
  rtf::Camera<Tool, World, rtf::RadialTangential<double>> wide(K, T_world_tool.inverse(), lens);  // lens in the type

  rtf::Pixel<double> seen = wide.project(rtf::Point<World>(1, 0.5, 2));  // K distort(x/z, y/z), as cv::projectPoints
  rtf::Undistorted<double> back = wide.undistort(seen);  // the normalized point again: back.point, back.converged
  rtf::Ray<World> sight = wide.ray(seen);                // from the centre, through the point

  rtf::Fisheye<double> equidistant(0.05, -0.01, 0, 0);          // cv::fisheye's k1..k4
  rtf::Camera fisheye(K, T_world_tool.inverse(), equidistant);  // deduced: Camera<Tool, World, Fisheye<double>>
  // --- end README lens ---

  STATIC_REQUIRE(std::is_same_v<decltype(fisheye), rtf::Camera<Tool, World, rtf::Fisheye<double>>>);
  {
    // The formula of the radial-tangential model by hand, on the point in the tool's frame.
    const rtf::Point<Tool> q = T_world_tool.inverse() * rtf::Point<World>(1, 0.5, 2);
    const double x = q.x() / q.z(), y = q.y() / q.z(), r2 = x * x + y * y;
    const double radial = 1 - 0.28 * r2 + 0.07 * r2 * r2 + 0.01 * r2 * r2 * r2;
    const double xd = x * radial + 2 * 1e-3 * x * y + -2e-4 * (r2 + 2 * x * x);
    const double yd = y * radial + 1e-3 * (r2 + 2 * y * y) + 2 * -2e-4 * x * y;
    CHECK(seen.u() == Approx(820 * xd + 330).margin(1e-9));
    CHECK(seen.v() == Approx(810 * yd + 250).margin(1e-9));
    CHECK(back.converged);
    CHECK(back.point.isApprox(Eigen::Vector2d(x, y), 1e-12));
    const rtf::Vector<World> to_point = rtf::Point<World>(1, 0.5, 2) - T_world_tool.origin();
    CHECK(sight.origin.is_approx(T_world_tool.origin(), 1e-15));
    CHECK(sight.direction.is_approx(to_point.normalized(), 1e-12));
  }

  // --- begin README perturbations ---
  rtf::Twist<Tool> xi_tool(rtf::Vector<Tool>(0.1, 0, 0), rtf::Vector<Tool>(0, 0, 0.05));  // (rho, omega)
  rtf::Twist<World> xi_world = T_world_tool * xi_tool;  // the adjoint: the same motion, seen from World

  auto right = T_world_tool * rtf::exp(xi_tool);  // perturbs on the right: a Twist<Tool>
  auto left = rtf::exp(xi_world) * T_world_tool;  // on the left: a Twist<World>; right == left
  // T_world_tool * rtf::exp(xi_world) does not compile: a Twist<World> belongs on the left.
  rtf::Twist<Tool> step = rtf::rminus(right, T_world_tool);  // log(T0^-1 T1): a tangent of Tool

  // Jacobians name their rows and columns: J_inverse_x(x) for x : Transform<World, Tool> is a
  // Jacobian<Twist<World>, Twist<Tool>>; the chain rule is checked by the compiler.
  rtf::Jacobian<rtf::Twist<World>, rtf::Twist<Base>> J =
      rtf::J_inverse_x(T_world_base * T_base_tool) * rtf::J_compose_x(T_world_base, T_base_tool);
  auto J_pixel_pose = camera.project_with_jacobians(rtf::Point<World>(1, 0, 2)).J_pixel_pose;  // Pixel by Twist<Tool>
  // --- end README perturbations ---

  // The two perturbations are one motion, and rminus recovers the body one.
  static_assert(std::is_same_v<decltype(right), rtf::Transform<World, Tool>>);
  CHECK(right.is_approx(left, 1e-15));
  CHECK(step.is_approx(xi_tool, 1e-15));
  // The tool's x axis is World's turned by 0.3 about z: rho = 0.1 along it, omega along z.
  CHECK(xi_world.omega().is_approx(rtf::Vector<World>(0, 0, 0.05), 1e-15));
  // d (x y)^-1 / d x = -Ad(x y) Ad(y^-1) = -Ad(x), for x = T_world_base.
  CHECK(J.is_approx(-rtf::adjoint_jacobian(T_world_base), 1e-14));
  // J_pixel_pose is for exp(xi_tool) * extrinsics (a Twist<Tool>, the camera's frame): one
  // column against central differences.
  static_assert(std::is_same_v<decltype(J_pixel_pose), rtf::Jacobian<rtf::Pixel<double>, rtf::Twist<Tool>>>);
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();
    e(k) = 1e-6;
    const auto moved = [&](double sign) {
      const rtf::Camera<Tool, World> c(
          camera.intrinsics(), rtf::exp(rtf::Twist<Tool>(Eigen::Matrix<double, 6, 1>(sign * e))) * camera.extrinsics());
      return c.project(rtf::Point<World>(1, 0, 2)).eigen();
    };
    const Eigen::Vector2d column = (moved(1) - moved(-1)) / 2e-6;
    CHECK((J_pixel_pose.matrix().col(k) - column).cwiseAbs().maxCoeff() < 1e-5);
  }

  // --- begin README frame tree ---
  using Robot =
      rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Link1>, rtf::Edge<Link1, Tool>, rtf::Edge<Base, Camera>>;
  Robot robot;  // every edge the identity until set
  robot.set(T_world_base);
  robot.set(rtf::dh<Base, Link1>(0.4, 0.089159, 0.0, 1.5707963267948966));  // theta, d, a, alpha (Spong)
  robot.set(rtf::modified_dh<Link1, Tool>(0.0, -0.425, -0.2, 0.0));         // alpha, a, theta, d (Craig)
  robot.set(rtf::Transform<Camera, Base>(rtf::Rotation<Camera, Base>::identity(), rtf::Vector<Camera>(0, 0, -0.1)));

  rtf::Transform<Camera, Tool> T_camera_tool = robot.get<Camera, Tool>();  // Tool -> Link1 -> Base -> Camera
  // robot.get<Camera, Lidar>() does not compile: the error names Lidar and lists the tree's frames.
  // --- end README frame tree ---

  // The lookup is the chain composed by hand, the camera edge inverted.
  const rtf::Transform<Camera, Tool> by_hand = robot.get<Base, Camera>().inverse() *
                                               rtf::dh<Base, Link1>(0.4, 0.089159, 0.0, 1.5707963267948966) *
                                               rtf::modified_dh<Link1, Tool>(0.0, -0.425, -0.2, 0.0);
  CHECK(T_camera_tool.is_approx(by_hand, 1e-15));
  CHECK(robot.get<Base, Camera>().translation().is_approx(rtf::Vector<Base>(0, 0, 0.1), 1e-15));
  CHECK(robot.get<World, Base>() == T_world_base);

  // --- begin README tree over time ---
  using Vehicle = rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Base>, rtf::Edge<Base, Camera>>;
  Vehicle vehicle;
  const rtf::TimePoint t0(std::chrono::seconds(100));
  vehicle.set(rtf::Transform<Odom, Base>(rtf::Rotation<Odom, Base>::identity(), rtf::Vector<Odom>(0, 0, 0)), t0);
  vehicle.set(rtf::Transform<Odom, Base>(rtf::Rotation<Odom, Base>::identity(), rtf::Vector<Odom>(1, 0, 0)),
              t0 + std::chrono::milliseconds(100));  // inserts may come in any order

  auto T_world_camera = vehicle.get<World, Camera>(t0 + std::chrono::milliseconds(25));  // Base a quarter of the way
  auto latest = vehicle.get<World, Camera>();  // at the latest time every dynamic edge of the path has (tf2's time 0)
  std::optional<rtf::Transform<World, Camera>> none = vehicle.try_get<World, Camera>(t0 - std::chrono::seconds(1));
  // --- end README tree over time ---

  CHECK(T_world_camera.translation().is_approx(rtf::Vector<World>(0.25, 0, 0), 1e-15));
  CHECK(latest.translation().is_approx(rtf::Vector<World>(1, 0, 0), 1e-15));
  CHECK_FALSE(none);
  bool named = false;
  try {
    (void)vehicle.get<World, Camera>(t0 - std::chrono::seconds(1));
  } catch (const rtf::LookupError& e) {
    named = std::string(e.what()) ==
            "rtf::FrameTree::get: no transform World <- Camera at 99.000000000 s: the edge Odom -> Base holds "
            "100.000000000 s to 100.100000000 s";
  }
  CHECK(named);
}

}  // namespace readme
