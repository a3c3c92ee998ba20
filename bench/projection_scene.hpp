// bench/projection_scene.hpp: what the projection benchmarks project: one camera (with either
// of OpenCV's lenses, coefficients of typical lenses), N random points in interleaved and
// structure-of-arrays buffers, and the per-point counters.
#pragma once

#include <benchmark/benchmark.h>

#include <rtf/rtf.hpp>

#include <cstddef>
#include <random>
#include <type_traits>
#include <vector>

namespace rtf_bench {

RTF_FRAME(World);
RTF_FRAME(Cam);

/// OpenCV's radial-tangential model with the coefficients of a typical wide lens (barrel
/// distortion; those of OpenCV's calibration sample camera are of this size), the same lens in
/// OpenCV's full model with small rational and thin-prism terms, its equidistant fisheye model
/// with the small corrections of a calibrated fisheye, or no lens.
template <class Lens>
Lens typical() {
  using S = typename Lens::scalar_type;
  if constexpr (std::is_same_v<Lens, rtf::RadialTangential<S>>) {
    return {S(-0.28), S(0.07), S(1e-3), S(-5e-4), S(0.01)};
  } else if constexpr (std::is_same_v<Lens, rtf::RationalThinPrism<S>>) {
    return {S(-0.28), S(0.07), S(1e-3), S(-5e-4), S(0.01),  S(0.05),
            S(-0.01), S(2e-3), S(1e-3), S(-2e-4), S(-8e-4), S(1e-4)};
  } else if constexpr (std::is_same_v<Lens, rtf::Fisheye<S>>) {
    return {S(-0.013), S(0.02), S(-0.01), S(0.002)};
  } else if constexpr (std::is_same_v<Lens, rtf::Unified<S>>) {
    return Lens(S(0.9));
  } else if constexpr (std::is_same_v<Lens, rtf::ExtendedUnified<S>>) {
    return Lens(S(0.6), S(1.1));
  } else if constexpr (std::is_same_v<Lens, rtf::DoubleSphere<S>>) {
    return Lens(S(-0.2), S(0.6));
  } else if constexpr (std::is_same_v<Lens, rtf::FieldOfView<S>>) {
    return Lens(S(0.93));
  } else {
    return Lens();
  }
}

/// The benchmarks' camera: 800 x 780 px focal lengths, 4 m from the origin, slightly turned.
template <class S, class Lens = rtf::NoDistortion<S>>
rtf::Camera<Cam, World, rtf::camera_model_t<Lens>> typical_camera() {
  return rtf::Camera<Cam, World, rtf::camera_model_t<Lens>>(
      rtf::Intrinsics<S>(S(800), S(780), S(320), S(240)),
      rtf::Transform<Cam, World>(rtf::Rotation<Cam, World>::from_euler<rtf::rpy>(0.1, -0.2, 0.3),
                                 rtf::Vector<Cam>(0.1, -0.2, 4.0))
          .template cast<S>(),
      typical<Lens>());
}

/// N points uniform in [-2, 2]^3 times `scale` (min() / 4 makes them all subnormal), the same
/// in both layouts.
template <class S>
struct Points {
  std::vector<S> xyz, x, y, z;
  explicit Points(std::size_t n, S scale = S(1)) : xyz(3 * n), x(n), y(n), z(n) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    for (std::size_t i = 0; i < n; ++i) {
      xyz[3 * i] = x[i] = scale * S(d(rng));
      xyz[3 * i + 1] = y[i] = scale * S(d(rng));
      xyz[3 * i + 2] = z[i] = scale * S(d(rng));
    }
  }
};

/// Points per second, the bytes a point reads and writes (`scalars` of S), and the time per
/// point (printed with an SI prefix, e.g. "1.2ns").
template <class S>
void set_counters(benchmark::State& state, std::size_t n, std::size_t scalars) {
  const auto points = static_cast<benchmark::IterationCount>(n);
  state.SetItemsProcessed(state.iterations() * points);
  state.SetBytesProcessed(state.iterations() * points * static_cast<benchmark::IterationCount>(scalars * sizeof(S)));
  state.counters["per_point"] = benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace rtf_bench
