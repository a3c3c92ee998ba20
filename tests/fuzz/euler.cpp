// Fuzzes the Euler-angle conversions: for any finite angles and each of the 24 sequences,
// to_euler of the rotation gives two solutions, and from_euler of either is the rotation
// again to 1e-12 (at gimbal lock too, where the solver reports which combination is fixed).
#include <rtf/rtf.hpp>

#include <array>
#include <cmath>

#include "fuzz_input.hpp"

RTF_FRAME(World);
RTF_FRAME(Body);

namespace {
using R = rtf::Rotation<World, Body>;
using rtf::Axis;

template <class Seq>
void round_trip(const std::array<double, 3>& a) {
  const auto r = R::try_from_euler<Seq>(a);
  rtf_fuzz::require(r.has_value(), "try_from_euler accepts finite angles");
  const rtf::EulerAngles<double> e = r->template to_euler<Seq>();
  for (const auto& solution : {e.angles, e.alternate}) {
    for (const double x : solution) rtf_fuzz::require(std::isfinite(x), "to_euler gives finite angles");
    const auto back = R::from_euler<Seq>(solution);
    rtf_fuzz::require((back.matrix() - r->matrix()).cwiseAbs().maxCoeff() <= 1e-12,
                      "from_euler(to_euler(R)) == R to 1e-12, both solutions");
  }
}

template <Axis A, Axis B, Axis C>
void both(const std::array<double, 3>& a, bool intrinsic) {
  if (intrinsic) {
    round_trip<rtf::intrinsic<A, B, C>>(a);
  } else {
    round_trip<rtf::extrinsic<A, B, C>>(a);
  }
}

using Check = void (*)(const std::array<double, 3>&, bool);
constexpr std::array<Check, 12> sequences = {
    both<Axis::x, Axis::y, Axis::z>, both<Axis::x, Axis::z, Axis::y>, both<Axis::y, Axis::x, Axis::z>,
    both<Axis::y, Axis::z, Axis::x>, both<Axis::z, Axis::x, Axis::y>, both<Axis::z, Axis::y, Axis::x>,
    both<Axis::x, Axis::y, Axis::x>, both<Axis::x, Axis::z, Axis::x>, both<Axis::y, Axis::x, Axis::y>,
    both<Axis::y, Axis::z, Axis::y>, both<Axis::z, Axis::x, Axis::z>, both<Axis::z, Axis::y, Axis::z>};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  const std::uint8_t which = in.byte();
  // Angles anywhere in [-8, 8] rad, and exactly at the middle angle's lock when asked.
  std::array<double, 3> a = {in.bounded(8), in.bounded(8), in.bounded(8)};
  const bool proper = which % 12 >= 6;
  if (which & 0x80) a[1] = proper ? 0.0 : 1.5707963267948966;
  sequences[which % 12](a, (which / 12) % 2 == 0);
  return 0;
}
