// The README's tour, verbatim, so that it cannot rot: it compiles, and its values are
// checked. (Its two compiler errors are tests/compile_fail snippets.)
#include <rtf/rtf.hpp>

#include "catch.hpp"

namespace readme {
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Tool);
}  // namespace readme

TEST_CASE("README tour: the code compiles and gives the values the text implies") {
  using namespace readme;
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
}
