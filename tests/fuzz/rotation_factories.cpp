// Fuzzes Rotation's checked factories with every bit pattern: whatever they accept is a
// rotation (in SO(3) to 1e-9, det +1), finite, and whatever they refuse they refuse through
// the try_ spelling without throwing.
#include <rtf/rtf.hpp>

#include "fuzz_input.hpp"

RTF_FRAME(World);
RTF_FRAME(Body);

namespace {
using R = rtf::Rotation<World, Body>;

void check_rotation(const R& r, const char* factory) {
  rtf_fuzz::require(r.matrix().allFinite(), factory);
  rtf_fuzz::require(rtf_fuzz::orthonormality(r.matrix()) <= 1e-9, factory);
  rtf_fuzz::require(r.matrix().determinant() > 0.5, factory);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  switch (in.byte() % 5) {
    case 0: {
      if (const auto r = R::try_from_matrix(in.matrix<3, 3>()))
        check_rotation(*r, "try_from_matrix accepts rotations only");
      break;
    }
    case 1: {
      if (const auto r = R::try_nearest(in.matrix<3, 3>())) check_rotation(*r, "try_nearest returns a rotation");
      break;
    }
    case 2: {
      const double w = in.real(), x = in.real(), y = in.real(), z = in.real();
      if (const auto r = R::try_from_wxyz(w, x, y, z)) check_rotation(*r, "try_from_wxyz returns a rotation");
      break;
    }
    case 3: {
      const Eigen::Vector3d axis = in.matrix<3, 1>();
      if (const auto r = R::try_from_axis_angle(axis, in.real()))
        check_rotation(*r, "try_from_axis_angle returns a rotation");
      break;
    }
    default: {
      if (const auto r = R::try_from_rotation_vector(Eigen::Vector3d(in.matrix<3, 1>()))) {
        check_rotation(*r, "try_from_rotation_vector returns a rotation");
      }
      break;
    }
  }
  return 0;
}
