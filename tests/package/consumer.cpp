// A downstream program: uses rtf through <rtf/rtf.hpp> alone and checks one result.
#include <rtf/rtf.hpp>

#include <cmath>
#include <cstdio>
#include <string>

RTF_FRAME(World);
RTF_FRAME(Camera);

int main() {
  static_assert(rtf::version >= 100, "rtf version macros are visible");
  const double quarter_turn = std::acos(-1.0) / 2;
  const auto T_world_camera = rtf::trans_x<World>(1.0) * rtf::rot_z<World>(quarter_turn).relabel<World, Camera>();
  const rtf::Point<World> p = T_world_camera * rtf::Point<Camera>(1.0, 0.0, 0.0);
  // rot_z(90 deg) takes the camera's x axis to the world's y axis, then x shifts by 1.
  const bool ok = std::abs(p.x() - 1.0) < 1e-12 && std::abs(p.y() - 1.0) < 1e-12 && std::abs(p.z()) < 1e-12;
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", std::string(rtf::frame_name<Camera>()).c_str());
  return ok ? 0 : 1;
}
