// Fuzzes exp and log of SO(3) near 0, in between and near pi: log(exp(w)) has length in
// [0, pi] and exp of it is exp(w) to 1e-12; SE(3) likewise for twists.
#include <rtf/rtf.hpp>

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
  const R r = R::exp(w);
  rtf_fuzz::require(rtf_fuzz::orthonormality(r.matrix()) <= 1e-14, "exp(w) is a rotation");
  const Eigen::Vector3d back = r.to_rotation_vector();
  rtf_fuzz::require(back.allFinite() && back.norm() <= pi * (1 + 1e-15), "log has length in [0, pi]");
  rtf_fuzz::require((R::exp(back).matrix() - r.matrix()).cwiseAbs().maxCoeff() <= 1e-12, "exp(log(R)) == R");
  // SE(3): the twist (rho, omega) with the same omega.
  Eigen::Matrix<double, 6, 1> xi;
  xi << in.bounded(100), in.bounded(100), in.bounded(100), w;
  using T = rtf::Transform<World, World>;
  const T x = T::exp(xi);
  const T again = T::exp(x.log());
  rtf_fuzz::require(again.is_approx(x, 1e-10), "exp(log(T)) == T");
  return 0;
}
