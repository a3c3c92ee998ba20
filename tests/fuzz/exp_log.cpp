// Fuzzes exp and log of SO(3) near 0, in between and near pi: log(exp(w)) has length in
// [0, pi] and exp of it is exp(w) to 1e-12; SE(3) likewise for twists; the right and left
// Jacobians of both are finite and inverted by their closed-form inverses, and related by
// the adjoint (J_l = Ad(exp x) J_r).
#include <rtf/rtf.hpp>

#include <algorithm>
#include <cmath>

#include "fuzz_input.hpp"

RTF_FRAME(World);

namespace {
constexpr double pi = 3.141592653589793238462643383279502884;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  const std::uint8_t mode = in.byte();
  Eigen::Vector3d axis(in.bounded(1), in.bounded(1), in.bounded(1));
  if (!(axis.norm() > 1e-3)) axis = Eigen::Vector3d::UnitZ();
  axis.normalize();
  // The angle: a tiny one (down to 1e-300), one near pi (pi minus down to 1e-300), or any.
  const double t = std::ldexp(std::abs(in.bounded(1)), -int(in.byte()) * 4);
  const double angle = mode % 3 == 0 ? t : mode % 3 == 1 ? pi - t : in.bounded(pi);
  const Eigen::Vector3d w = angle * axis;
  using R = rtf::Rotation<World, World>;
  const R r = rtf::exp(rtf::RotationVector<World>(w));
  rtf_fuzz::require(rtf_fuzz::orthonormality(r.matrix()) <= 1e-14, "exp(w) is a rotation");
  const Eigen::Vector3d back = rtf::log(r).eigen();
  rtf_fuzz::require(back.allFinite() && back.norm() <= pi * (1 + 1e-15), "log has length in [0, pi]");
  rtf_fuzz::require((rtf::exp(rtf::RotationVector<World>(back)).matrix() - r.matrix()).cwiseAbs().maxCoeff() <= 1e-12,
                    "exp(log(R)) == R");
  // SE(3): the twist (rho, omega) with the same omega.
  Eigen::Matrix<double, 6, 1> xi;
  xi << in.bounded(100), in.bounded(100), in.bounded(100), w;
  using T = rtf::Transform<World, World>;
  const T x = rtf::exp(rtf::Twist<World>(xi));
  const T again = rtf::exp(rtf::log(x));
  rtf_fuzz::require(again.is_approx(x, 1e-10), "exp(log(T)) == T");
  // The Jacobians of exp: J J^-1 = I and J_l = Ad(exp x) J_r, for SO(3) and SE(3).
  const rtf::RotationVector<World> w_typed(w);
  const rtf::Twist<World> xi_typed(xi);
  const Eigen::Matrix3d so3 = (rtf::right_jacobian(w_typed) * rtf::right_jacobian_inverse(w_typed)).matrix();
  rtf_fuzz::require((so3 - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9, "SO(3): J_r J_r^-1 == I");
  const Eigen::Matrix<double, 6, 6> se3 =
      (rtf::left_jacobian_inverse(xi_typed) * rtf::left_jacobian(xi_typed)).matrix();
  const double scale = std::max(1.0, rtf::left_jacobian(xi_typed).matrix().cwiseAbs().maxCoeff());
  rtf_fuzz::require((se3 - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff() <= 1e-9 * scale * scale,
                    "SE(3): J_l^-1 J_l == I");
  const Eigen::Matrix<double, 6, 6> via_adjoint = x.adjoint() * rtf::right_jacobian(xi_typed).matrix();
  rtf_fuzz::require((via_adjoint - rtf::left_jacobian(xi_typed).matrix()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
                    "SE(3): J_l == Ad(exp xi) J_r");
  return 0;
}
