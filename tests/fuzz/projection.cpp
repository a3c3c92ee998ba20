// Fuzzes projection: for any camera the fuzzer builds (any translation bits, any lens model
// with bounded coefficients) and any points (every bit pattern), the single-point project,
// try_project, project_with_jacobians and the three batched calls give the same bits and the
// same validity, a pixel is finite or (NaN, NaN), and the batched calls count the valid ones.
#include <rtf/camera/batched.hpp>
#include <rtf/camera/camera.hpp>
#include <rtf/camera/wide_angle.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz_input.hpp"

RTF_FRAME(World);
RTF_FRAME(Cam);

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const rtf::Pixel<double>& a, const rtf::Pixel<double>& b) {
  return same_bits(a.u(), b.u()) && same_bits(a.v(), b.v());
}

template <class Distortion>
void every_call_agrees(rtf_fuzz::Input& in, const rtf::Intrinsics<double>& k,
                       const rtf::Transform<Cam, World>& extrinsics, const Distortion& distortion) {
  const rtf::Camera<Cam, World, rtf::camera_model_t<Distortion>> camera(k, extrinsics, distortion);
  const std::size_t n = 1 + in.byte() % 40;  // past one tile and into the padded tail
  std::vector<double> xyz(3 * n), x(n), y(n), z(n), uv(2 * n), u(n), v(n);
  Eigen::Matrix<double, 3, Eigen::Dynamic> matrix(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    // Mostly ordinary coordinates (so that pixels exist), any bit pattern otherwise.
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint8_t kind = in.byte();
      xyz[3 * i + c] = kind < 128 ? in.bounded(50) : kind < 160 ? 1 + in.bounded(50) : in.real();
      matrix(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(i)) = xyz[3 * i + c];
    }
    x[i] = xyz[3 * i];
    y[i] = xyz[3 * i + 1];
    z[i] = xyz[3 * i + 2];
  }
  const std::size_t interleaved_valid = camera.project(xyz.data(), n, uv.data());
  const std::size_t soa_valid = camera.project(x.data(), y.data(), z.data(), n, u.data(), v.data());
  const rtf::Pixels<double> pixels = camera.project(rtf::Points<World>(matrix));
  std::size_t valid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const rtf::Point<World> p(x[i], y[i], z[i]);
    const rtf::Pixel<double> single = camera.project(p);
    const bool ok = single.is_valid();
    valid += ok ? 1 : 0;
    rtf_fuzz::require(ok || (std::isnan(single.u()) && std::isnan(single.v())), "a pixel is finite or (NaN, NaN)");
    rtf_fuzz::require(ok || same_bits(single, rtf::Pixel<double>::invalid()), "every invalid pixel has the same bits");
    const auto tried = camera.try_project(p);
    rtf_fuzz::require(tried.has_value() == ok && (!ok || same_bits(*tried, single)), "try_project agrees with project");
    rtf_fuzz::require(same_bits(camera.project_with_jacobians(p).pixel, single),
                      "project_with_jacobians' pixel is project's, bit for bit");
    rtf_fuzz::require(same_bits(pixels[i], single), "project(Points) is project of each point, bit for bit");
    rtf_fuzz::require(same_bits(rtf::Pixel<double>(uv[2 * i], uv[2 * i + 1]), single),
                      "the interleaved batch is project of each point, bit for bit");
    rtf_fuzz::require(same_bits(rtf::Pixel<double>(u[i], v[i]), single),
                      "the structure-of-arrays batch is project of each point, bit for bit");
  }
  rtf_fuzz::require(interleaved_valid == valid && soa_valid == valid, "the batched calls count the valid pixels");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  const std::uint8_t model = in.byte();
  const auto k = rtf::Intrinsics<double>::try_from_parameters(std::abs(in.bounded(5000)), std::abs(in.bounded(5000)),
                                                              in.bounded(2000), in.bounded(2000), in.bounded(10));
  if (!k) return 0;
  const Eigen::Vector3d rvec(in.bounded(4), in.bounded(4), in.bounded(4));
  // The translation takes any bits (huge, subnormal, NaN) when the model byte's high bit is set.
  const Eigen::Vector3d t = (model & 0x80) ? Eigen::Vector3d(in.real(), in.real(), in.real())
                                           : Eigen::Vector3d(in.bounded(20), in.bounded(20), in.bounded(20));
  const rtf::Transform<Cam, World> extrinsics(rtf::Rotation<Cam, World>::from_rotation_vector_unchecked(rvec),
                                              rtf::Vector<Cam>(t));
  // The wide-angle models' parameters, from [-4, 4]: those outside a model's range are refused
  // by try_from_coefficients, and the input ends there.
  const auto wide_angle_parameter = [&] { return in.bounded(4); };
  switch (model % 8) {
    case 0:
      every_call_agrees(in, *k, extrinsics, rtf::NoDistortion<double>());
      break;
    case 1:
      every_call_agrees(
          in, *k, extrinsics,
          rtf::RadialTangential<double>{in.bounded(1), in.bounded(1), in.bounded(0.1), in.bounded(0.1), in.bounded(1)});
      break;
    case 2:
      every_call_agrees(
          in, *k, extrinsics,
          rtf::RationalThinPrism<double>{in.bounded(1), in.bounded(1), in.bounded(0.1), in.bounded(0.1), in.bounded(1),
                                         in.bounded(1), in.bounded(1), in.bounded(1), in.bounded(0.1), in.bounded(0.1),
                                         in.bounded(0.1), in.bounded(0.1)});
      break;
    case 3:
      every_call_agrees(in, *k, extrinsics,
                        rtf::Fisheye<double>{in.bounded(1), in.bounded(1), in.bounded(1), in.bounded(1)});
      break;
    case 4:
      if (const auto lens = rtf::Unified<double>::try_from_coefficients(wide_angle_parameter())) {
        every_call_agrees(in, *k, extrinsics, *lens);
      }
      break;
    case 5: {
      const double alpha = wide_angle_parameter(), beta = wide_angle_parameter();
      if (const auto lens = rtf::ExtendedUnified<double>::try_from_coefficients(alpha, beta)) {
        every_call_agrees(in, *k, extrinsics, *lens);
      }
      break;
    }
    case 6: {
      const double xi = wide_angle_parameter(), alpha = wide_angle_parameter();
      if (const auto lens = rtf::DoubleSphere<double>::try_from_coefficients(xi, alpha)) {
        every_call_agrees(in, *k, extrinsics, *lens);
      }
      break;
    }
    default:
      if (const auto lens = rtf::FieldOfView<double>::try_from_coefficients(wide_angle_parameter())) {
        every_call_agrees(in, *k, extrinsics, *lens);
      }
      break;
  }
  return 0;
}
