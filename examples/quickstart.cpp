// quickstart: frames as types. Build a pose, move it about its own and the world's axes,
// and express a point in another frame; the wrong order would not compile.
#include <rtf/rtf.hpp>

#include <cmath>
#include <iostream>

RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Tool);

int main() {
  const double quarter_turn = std::acos(-1.0) / 2;

  // The base stands 1 m above the world origin, turned 90 degrees about the world's z.
  const rtf::Transform<World, Base> T_world_base =
      rtf::trans_z<World>(1.0) * rtf::rot_z<World>(quarter_turn).relabel<World, Base>();

  // The tool sits 0.5 m along the base's x axis. Moving along the base's own (current)
  // axes is a Transform<Base, Base> and goes on the right of the pose.
  const rtf::Transform<Base, Tool> T_base_tool = rtf::trans_x<Base>(0.5).relabel<Base, Tool>();
  const rtf::Transform<World, Tool> T_world_tool = T_world_base * T_base_tool;

  // A shift along the world's fixed x axis is a Transform<World, World>: it goes on the left.
  const auto shifted = rtf::trans_x<World>(1.5) * T_world_tool;
  // shifted * rtf::trans_x<World>(1.5) would not compile:
  //   "rtf: frame mismatch: the right operand is a motion about the fixed frame ..."

  const rtf::Point<World> tip = shifted * rtf::Point<Tool>(0.0, 0.0, 0.0);
  std::cout << T_world_tool << "\n";
  std::cout << "tool tip in World: " << tip << "\n";
  std::cout << "and back in Tool: " << shifted.inverse() * tip << "\n";
  return 0;
}
