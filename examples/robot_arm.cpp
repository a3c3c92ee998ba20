// robot_arm: a three-link arm posed by composing per-link transforms, the tool point in
// the base frame, checked against the arm's closed-form forward kinematics.
//
// Writing the chain in the wrong order does not compile. For
//     auto wrong = T_link1_link2 * T_base_link1;
// g++ 12 says (rtf/frame.hpp, trimmed to the lines that matter):
//     In instantiation of 'struct rtf::detail::frames_must_chain<Link1, Link2, Base, Link1>':
//       required from here
//     error: static assertion failed: rtf: frame mismatch: the operands chain the other way
//     round; did you mean b * a?
#include <rtf/rtf.hpp>

#include <cmath>
#include <cstdio>

RTF_FRAME(Base);
RTF_FRAME(Link1);
RTF_FRAME(Link2);
RTF_FRAME(Link3);

int main() {
  // Joint 1 turns the arm about the base's vertical z axis (spatial); joints 2 and 3 bend
  // it in its own vertical plane (planar), about the links' y axes.
  const double q1 = 0.6, q2 = -0.4, q3 = 0.9;          // joint angles, rad
  const double h = 0.3, l1 = 0.5, l2 = 0.4, l3 = 0.1;  // column height and link lengths, m

  // Each link's pose in its parent: rotate about the joint, then move along the link. Both
  // are motions about the link's own (current) axes, so they are post-multiplied.
  const rtf::Transform<Base, Link1> T_base_link1 =
      (rtf::trans_z<Base>(h) * rtf::rot_z<Base>(q1)).relabel<Base, Link1>();
  const rtf::Transform<Link1, Link2> T_link1_link2 =
      (rtf::rot_y<Link1>(q2) * rtf::trans_x<Link1>(l1)).relabel<Link1, Link2>();
  const rtf::Transform<Link2, Link3> T_link2_link3 =
      (rtf::rot_y<Link2>(q3) * rtf::trans_x<Link2>(l2)).relabel<Link2, Link3>();

  // The chain: frames cancel left to right.
  const rtf::Transform<Base, Link3> T_base_link3 = T_base_link1 * T_link1_link2 * T_link2_link3;
  const rtf::Point<Link3> tool_in_link3(l3, 0, 0);
  const rtf::Point<Base> tool = T_base_link3 * tool_in_link3;

  // Closed form: in the arm's vertical plane the reach is r and the height z (y-rotations
  // by +q tilt the x axis downwards), then the plane turns by q1 about z.
  const double r = l1 * std::cos(q2) + l2 * std::cos(q2 + q3) + l3 * std::cos(q2 + q3);
  const double z = h - l1 * std::sin(q2) - (l2 + l3) * std::sin(q2 + q3);
  const rtf::Point<Base> expected(r * std::cos(q1), r * std::sin(q1), z);

  std::printf("tool in Base: (%.6f, %.6f, %.6f)\n", tool.x(), tool.y(), tool.z());
  std::printf("closed form:  (%.6f, %.6f, %.6f)\n", expected.x(), expected.y(), expected.z());
  const bool ok = tool.is_approx(expected, 1e-12);
  std::printf("%s\n", ok ? "forward kinematics agree" : "MISMATCH");

  // And back: the tool tip seen from the second link.
  const rtf::Point<Link2> tool_in_link2 = (T_base_link1 * T_link1_link2).inverse() * tool;
  std::printf("tool in Link2: (%.6f, %.6f, %.6f)\n", tool_in_link2.x(), tool_in_link2.y(), tool_in_link2.z());
  return ok ? 0 : 1;
}
