// Fuzzes Rotation's checked factories with every bit pattern: whatever they accept is a
// rotation (in SO(3) to 1e-9, det +1), finite, and whatever they refuse they refuse through
// the try_ spelling without throwing. Mode 5 chains products of two accepted rotations (scipy's
// r = r q r): every product stays within 24 eps of SO(3) (rtf/detail/rotation_product.hpp), and
// a composed translation is the first transform applied to the second's origin, bit for bit.
#include <rtf/rtf.hpp>

#include "fuzz_input.hpp"

RTF_FRAME(World);
RTF_FRAME(Body);

namespace {
using R = rtf::Rotation<World, Body>;

using Motion = rtf::Rotation<World, World>;

void check_rotation(const R& r, const char* factory) {
  rtf_fuzz::require(r.matrix().allFinite(), factory);
  rtf_fuzz::require(rtf_fuzz::orthonormality(r.matrix()) <= 1e-9, factory);
  rtf_fuzz::require(r.matrix().determinant() > 0.5, factory);
}

void check_products(rtf_fuzz::Input& in) {
  const double w1 = in.real(), x1 = in.real(), y1 = in.real(), z1 = in.real();
  const double w2 = in.real(), x2 = in.real(), y2 = in.real(), z2 = in.real();
  const auto first = Motion::try_from_wxyz(w1, x1, y1, z1);
  const auto second = Motion::try_from_wxyz(w2, x2, y2, z2);
  if (!first || !second) return;
  const int steps = in.byte() % 64 + 1;
  Motion r = *first;
  for (int step = 0; step < steps; ++step) {
    r = r * *second * r;
    rtf_fuzz::require(r.matrix().allFinite(), "a product of rotations is finite");
    rtf_fuzz::require(rtf_fuzz::orthonormality(r.matrix()) <= 24 * 0x1p-52, "a product stays within 24 eps of SO(3)");
    rtf_fuzz::require(r.matrix().determinant() > 0.5, "a product of rotations has det +1");
  }
  const Eigen::Vector3d d1 = in.matrix<3, 1>(), d2 = in.matrix<3, 1>();
  const rtf::Transform<World, World> a(r, rtf::Vector<World>(d1)), b(*second, rtf::Vector<World>(d2));
  const Eigen::Vector3d composed = (a * b).translation().eigen();
  const Eigen::Vector3d applied = (a * rtf::Point<World>(d2)).eigen();
  if (composed.allFinite() || applied.allFinite()) {
    rtf_fuzz::require(std::memcmp(composed.data(), applied.data(), sizeof(double) * 3) == 0,
                      "a composed translation is the first transform applied to the second's origin");
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  switch (in.byte() % 6) {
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
    case 4: {
      if (const auto r = R::try_from_rotation_vector(Eigen::Vector3d(in.matrix<3, 1>()))) {
        check_rotation(*r, "try_from_rotation_vector returns a rotation");
      }
      break;
    }
    default:
      check_products(in);
      break;
  }
  return 0;
}
