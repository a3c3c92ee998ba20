// Scalar genericity: rtf's math goes through ADL, so autodiff scalars flow through it.
// The derivative of a composed transform's output must match central finite differences,
// with ceres::Jet (when Ceres is installed) and with the tests' own dual number.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <cmath>
#include <functional>

#include "catch.hpp"
#include "dual.hpp"
#include "rtf_test.hpp"

#if RTF_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

using namespace rtf_test;

namespace {

// p_world(a, b, c, d) = (rot_z(a) trans_x(b) rot(k, c) trans(d (1, -2, 0.5))) p, with the
// pose built by compose() from current- and fixed-frame steps and applied to a point.
template <class S>
rtf::Point<World, S> composed_output(const S& a, const S& b, const S& c, const S& d) {
  const auto h = rtf::compose<World, Body>(
      rtf::current(rtf::rot(Eigen::Matrix<S, 3, 1>(S(1), S(2), S(-2)), c)), rtf::fixed(rtf::rot_z(a)),
      rtf::current(rtf::trans(Eigen::Matrix<S, 3, 1>(d * S(1), d * S(-2), d * S(0.5)))), rtf::fixed(rtf::trans_x(b)));
  const auto tool = rtf::rot_about_line<Body>(Eigen::Matrix<S, 3, 1>(S(0.5), S(0), S(1)),
                                              Eigen::Matrix<S, 3, 1>(S(0), S(1), S(1)), c * S(0.5));
  const auto t = (h * tool).inverse().inverse();  // also differentiates inverse()
  return t * rtf::Point<Body, S>(S(0.3), S(-1.1), S(2.0));
}

// Central differences of composed_output in double, d/d(parameter i).
Eigen::Vector3d finite_difference(const double (&x)[4], int i) {
  const double h = 1e-6;
  double lo[4] = {x[0], x[1], x[2], x[3]}, hi[4] = {x[0], x[1], x[2], x[3]};
  lo[i] -= h;
  hi[i] += h;
  const auto f_hi = composed_output(hi[0], hi[1], hi[2], hi[3]).eigen();
  const auto f_lo = composed_output(lo[0], lo[1], lo[2], lo[3]).eigen();
  return (f_hi - f_lo) / (2 * h);
}

const double parameters[][4] = {{0.3, 1.5, -0.7, 0.25}, {-2.0, 0.0, 1.9, -1.0}, {3.0, -4.0, 0.01, 2.0}};

// The tool point of a three-link arm at joint angles q, its links set in a FrameTree: the DH
// links, the tree's precomposed lookup and the point's application, in scalar S.
RTF_FRAME(Shoulder);
RTF_FRAME(Elbow);
RTF_FRAME(Wrist);
template <class S>
rtf::Point<Base, S> arm_tool(const S& q0, const S& q1, const S& q2) {
  using Arm = rtf::FrameTree<rtf::Edge<Base, Shoulder, S>, rtf::Edge<Shoulder, Elbow, S>, rtf::Edge<Elbow, Wrist, S>>;
  const rtf::DhLink<Base, Shoulder, S> shoulder(S(0.089), S(0.0), S(1.5707963267948966));
  const rtf::DhLink<Shoulder, Elbow, S> elbow(S(0.0), S(-0.425), S(0.0), S(0.1));
  Arm arm;
  arm.set(shoulder(q0), elbow(q1), rtf::dh<Elbow, Wrist>(q2, S(0.109), S(-0.392), S(-1.5707963267948966)));
  return arm.template get<Base, Wrist>() * rtf::Point<Wrist, S>(S(0.05), S(0.0), S(0.1));
}

}  // namespace

TEST_CASE("autodiff: a dual number flows through composition, inverse and application") {
  for (const auto& x : parameters) {
    for (int i = 0; i < 4; ++i) {
      Dual in[4] = {Dual(x[0]), Dual(x[1]), Dual(x[2]), Dual(x[3])};
      in[i].b = 1;
      const auto out = composed_output(in[0], in[1], in[2], in[3]);
      const Eigen::Vector3d derivative(out.x().b, out.y().b, out.z().b);
      const Eigen::Vector3d value(out.x().a, out.y().a, out.z().a);
      CHECK(max_abs_diff(value, composed_output(x[0], x[1], x[2], x[3]).eigen()) < 1e-14);
      CHECK(max_abs_diff(derivative, finite_difference(x, i)) < 1e-7);
      CHECK(derivative.norm() > 0);  // the parameter matters, so the check is not vacuous
    }
  }
}

TEST_CASE("autodiff: checked factories accept autodiff scalars") {
  const Dual angle(0.4, 1.0);
  const auto r = rtf::rot_x<World>(angle);
  const auto checked = rtf::Rotation<World, World, Dual>::from_matrix(r.matrix());
  CHECK(checked.matrix()(1, 1).b == Approx(-std::sin(0.4)));
  CHECK(r.normalized().matrix()(2, 1).b == Approx(std::cos(0.4)));
}

TEST_CASE("autodiff: a DH chain in a frame tree differentiates through its joint angles") {
  for (const auto& x : parameters) {
    for (int i = 0; i < 3; ++i) {
      Dual q[3] = {Dual(x[0]), Dual(x[1]), Dual(x[2])};
      q[i].b = 1;
      const auto out = arm_tool(q[0], q[1], q[2]);
      const double h = 1e-6;
      double hi[3] = {x[0], x[1], x[2]}, lo[3] = {x[0], x[1], x[2]};
      hi[i] += h;
      lo[i] -= h;
      const Eigen::Vector3d expected =
          (arm_tool(hi[0], hi[1], hi[2]).eigen() - arm_tool(lo[0], lo[1], lo[2]).eigen()) / (2 * h);
      CHECK(max_abs_diff(Eigen::Vector3d(out.x().b, out.y().b, out.z().b), expected) < 1e-8);
      CHECK(out.x().a == Approx(arm_tool(x[0], x[1], x[2]).x()).epsilon(1e-14));
    }
  }
}

#if RTF_HAVE_CERES_JET
TEST_CASE("autodiff: ceres::Jet flows through composition, inverse and application") {
  using Jet = ceres::Jet<double, 4>;
  for (const auto& x : parameters) {
    const Jet in[4] = {Jet(x[0], 0), Jet(x[1], 1), Jet(x[2], 2), Jet(x[3], 3)};
    const auto out = composed_output(in[0], in[1], in[2], in[3]);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d derivative(out.x().v[i], out.y().v[i], out.z().v[i]);
      CHECK(max_abs_diff(derivative, finite_difference(x, i)) < 1e-7);
    }
    CHECK(out.x().a == Approx(composed_output(x[0], x[1], x[2], x[3]).x()).epsilon(1e-14));
  }
}

TEST_CASE("autodiff: ceres::Jet differentiates a DH chain in a frame tree") {
  using Jet = ceres::Jet<double, 3>;
  for (const auto& x : parameters) {
    const auto out = arm_tool(Jet(x[0], 0), Jet(x[1], 1), Jet(x[2], 2));
    const auto dual = [&](int i) {
      Dual q[3] = {Dual(x[0]), Dual(x[1]), Dual(x[2])};
      q[i].b = 1;
      const auto p = arm_tool(q[0], q[1], q[2]);
      return Eigen::Vector3d(p.x().b, p.y().b, p.z().b);
    };
    for (int i = 0; i < 3; ++i) {
      CHECK(max_abs_diff(Eigen::Vector3d(out.x().v[i], out.y().v[i], out.z().v[i]), dual(i)) < 1e-13);
    }
  }
}
#endif
