// bench/projection.cpp: batched projection over N points, pinhole and through OpenCV's
// radial-tangential lens, rtf's layouts against the per-point Eigen Isometry3 loop, Eigen's
// batched one-liner, cv::projectPoints (when OpenCV is found; with the same lens for the
// distorted ones), the single-point project in a loop, and two floors measured in the same
// run: a streaming copy of the same bytes (memory) and a loop of one division per point
// (arithmetic). With OpenMP, rtf's parallel
// split is measured against the same copy on every thread (the all-core memory floor),
// and a denormal-input run shows whether subnormal coordinates slow the kernel down.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif
#if RTF_BENCH_HAVE_OPENCV
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#endif

#include "projection_scene.hpp"
#include "ratio_reporter.hpp"

namespace {

using rtf_bench::Cam;
using rtf_bench::World;

template <class S, class Lens = rtf::NoDistortion<S>>
struct Scene : rtf_bench::Points<S> {
  rtf::Camera<Cam, World, rtf::camera_model_t<Lens>> camera = rtf_bench::typical_camera<S, Lens>();
  std::vector<S> uv, u, v;
  explicit Scene(std::size_t n, S scale = S(1)) : rtf_bench::Points<S>(n, scale), uv(2 * n), u(n), v(n) {}
};

// 3 scalars read and 2 written per point.
template <class S>
void set_counters(benchmark::State& state, std::size_t n) {
  rtf_bench::set_counters<S>(state, n, 5);
}

template <class S, class Lens = rtf::NoDistortion<S>>
void rtf_soa(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.camera.project(s.x.data(), s.y.data(), s.z.data(), n, s.u.data(), s.v.data()));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// u and v in one buffer, v right after u: for most n their cache lines start at different
// points (v = u + n), the case the kernel's shifted streaming exists for.
template <class S>
void rtf_soa_one_output_buffer(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  std::vector<S> out(2 * n + 1);
  S* u = out.data();
  S* v = out.data() + n + 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.camera.project(s.x.data(), s.y.data(), s.z.data(), n, u, v));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

template <class S, class Lens = rtf::NoDistortion<S>>
void rtf_interleaved(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.camera.project(s.xyz.data(), n, s.uv.data()));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// Through the radial-tangential lens (rtf_bench::typical), the batched calls and what a caller
// without them writes: the single-point project in a loop.
template <class S>
void rtf_soa_radial_tangential(benchmark::State& state) {
  rtf_soa<S, rtf::RadialTangential<S>>(state);
}
template <class S>
void rtf_interleaved_radial_tangential(benchmark::State& state) {
  rtf_interleaved<S, rtf::RadialTangential<S>>(state);
}
template <class S, class Lens>
void per_point_through_lens(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const rtf::Pixel<S> px = s.camera.project(rtf::Point<World, S>(s.x[i], s.y[i], s.z[i]));
      s.u[i] = px.u();
      s.v[i] = px.v();
    }
    benchmark::DoNotOptimize(s.u.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}
template <class S>
void per_point_radial_tangential(benchmark::State& state) {
  per_point_through_lens<S, rtf::RadialTangential<S>>(state);
}

// Through OpenCV's full model with all twelve coefficients (rational and thin prism,
// rtf_bench::typical), the SoA call and the single-point loop.
template <class S>
void rtf_soa_rational_thin_prism(benchmark::State& state) {
  rtf_soa<S, rtf::RationalThinPrism<S>>(state);
}
template <class S>
void per_point_rational_thin_prism(benchmark::State& state) {
  per_point_through_lens<S, rtf::RationalThinPrism<S>>(state);
}

// Through the wide-angle models (rtf_bench::typical: parameters of calibrated fisheye lenses),
// the SoA call and the single-point loop; no peer in the bench has these models.
template <class S>
void rtf_soa_unified(benchmark::State& state) {
  rtf_soa<S, rtf::Unified<S>>(state);
}
template <class S>
void per_point_unified(benchmark::State& state) {
  per_point_through_lens<S, rtf::Unified<S>>(state);
}
template <class S>
void rtf_soa_extended_unified(benchmark::State& state) {
  rtf_soa<S, rtf::ExtendedUnified<S>>(state);
}
template <class S>
void per_point_extended_unified(benchmark::State& state) {
  per_point_through_lens<S, rtf::ExtendedUnified<S>>(state);
}
template <class S>
void rtf_soa_double_sphere(benchmark::State& state) {
  rtf_soa<S, rtf::DoubleSphere<S>>(state);
}
template <class S>
void per_point_double_sphere(benchmark::State& state) {
  per_point_through_lens<S, rtf::DoubleSphere<S>>(state);
}
template <class S>
void rtf_soa_field_of_view(benchmark::State& state) {
  rtf_soa<S, rtf::FieldOfView<S>>(state);
}
template <class S>
void per_point_field_of_view(benchmark::State& state) {
  per_point_through_lens<S, rtf::FieldOfView<S>>(state);
}

// Through the fisheye lens (rtf_bench::typical), the same three.
template <class S>
void rtf_soa_fisheye(benchmark::State& state) {
  rtf_soa<S, rtf::Fisheye<S>>(state);
}
template <class S>
void rtf_interleaved_fisheye(benchmark::State& state) {
  rtf_interleaved<S, rtf::Fisheye<S>>(state);
}
template <class S>
void per_point_fisheye(benchmark::State& state) {
  per_point_through_lens<S, rtf::Fisheye<S>>(state);
}

// The same kernel split across the OpenMP threads (Camera::project does this when rtf is
// built with RTF_ENABLE_OPENMP; called here through the kernel so that one binary measures
// both). Wall-clock time.
template <class S>
rtf::detail::PinholeRows<S> rows_of(const rtf::Camera<Cam, World, S>& camera) {
  return rtf::detail::pinhole_rows(camera.intrinsics(), camera.extrinsics());
}
const rtf::detail::ProjectionPolicy parallel_policy{RTF_PROJECTION_STREAM_BYTES, 0};

template <class S>
void rtf_soa_parallel(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rtf::detail::project_soa(rows_of(s.camera), s.x.data(), s.y.data(), s.z.data(), n,
                                                      s.u.data(), s.v.data(), parallel_policy));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

template <class S>
void rtf_interleaved_parallel(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        rtf::detail::project_interleaved(rows_of(s.camera), s.xyz.data(), n, s.uv.data(), parallel_policy));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// rtf_soa on subnormal coordinates (x, y, z all below numeric_limits<S>::min()).
template <class S>
void rtf_soa_denormal(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n, std::numeric_limits<S>::min() / S(4));
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.camera.project(s.x.data(), s.y.data(), s.z.data(), n, s.u.data(), s.v.data()));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// What users write today: an Isometry3 and K applied to each point.
template <class S>
void naive_isometry_loop(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  const Eigen::Transform<S, 3, Eigen::Isometry> iso = s.camera.extrinsics().to_isometry();
  const Eigen::Matrix<S, 3, 3> k = s.camera.intrinsics().matrix();
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Matrix<S, 3, 1> pc = iso * Eigen::Matrix<S, 3, 1>(s.xyz[3 * i], s.xyz[3 * i + 1], s.xyz[3 * i + 2]);
      const Eigen::Matrix<S, 3, 1> q = k * pc;
      s.uv[2 * i] = q.x() / q.z();
      s.uv[2 * i + 1] = q.y() / q.z();
    }
    benchmark::DoNotOptimize(s.uv.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// Eigen's batched one-liner: (P * X.colwise().homogeneous()).colwise().hnormalized().
template <class S>
void eigen_one_liner(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  const Eigen::Map<const Eigen::Matrix<S, 3, Eigen::Dynamic>> points(s.xyz.data(), 3, static_cast<Eigen::Index>(n));
  const Eigen::Matrix<S, 3, 4> p = s.camera.projection_matrix();
  for (auto _ : state) {
    Eigen::Matrix<S, 2, Eigen::Dynamic> pixels = (p * points.colwise().homogeneous()).colwise().hnormalized();
    benchmark::DoNotOptimize(pixels.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

#if RTF_BENCH_HAVE_OPENCV
// The scene's camera as OpenCV takes it: rvec, tvec, K and the lens' distCoeffs (empty
// without a lens, as cv::noArray()).
struct OpenCvCamera {
  cv::Mat rvec, tvec, k, distortion;
};
template <class Model>
OpenCvCamera opencv_camera(const rtf::Camera<Cam, World, Model>& camera) {
  using S = typename rtf::Camera<Cam, World, Model>::scalar_type;
  using Lens = typename rtf::Camera<Cam, World, Model>::distortion_type;
  const Eigen::Matrix<double, 3, 1> r = camera.extrinsics().rotation().template cast<double>().to_rotation_vector();
  const Eigen::Matrix<double, 3, 1> t = camera.extrinsics().translation().eigen().template cast<double>();
  const Eigen::Matrix3d k = camera.intrinsics().matrix().template cast<double>();
  OpenCvCamera cv_camera{(cv::Mat_<double>(3, 1) << r.x(), r.y(), r.z()),
                         (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z()), cv::Mat(3, 3, CV_64F), cv::Mat()};
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 3; ++c) cv_camera.k.at<double>(row, c) = k(row, c);
  const Lens& d = camera.distortion();
  if constexpr (std::is_same_v<Lens, rtf::RadialTangential<S>>) {
    cv_camera.distortion = (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
  } else if constexpr (std::is_same_v<Lens, rtf::RationalThinPrism<S>>) {
    cv_camera.distortion = cv::Mat(1, 12, CV_64F);
    for (int i = 0; i < 12; ++i) cv_camera.distortion.at<double>(0, i) = double(d.coefficients()[std::size_t(i)]);
  } else if constexpr (std::is_same_v<Lens, rtf::Fisheye<S>>) {
    cv_camera.distortion = (cv::Mat_<double>(1, 4) << d.k1, d.k2, d.k3, d.k4);
  }
  return cv_camera;
}

// cv::projectPoints, or cv::fisheye::projectPoints for the fisheye lens, of the scene.
template <class S, class Lens = rtf::NoDistortion<S>>
void opencv_project_points(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  constexpr int type = sizeof(S) == 8 ? CV_64FC3 : CV_32FC3;
  const cv::Mat points(static_cast<int>(n), 1, type, s.xyz.data());
  const OpenCvCamera c = opencv_camera(s.camera);
  cv::Mat out;
  for (auto _ : state) {
    if constexpr (std::is_same_v<Lens, rtf::Fisheye<S>>) {
      cv::fisheye::projectPoints(points, out, c.rvec, c.tvec, c.k, c.distortion);
    } else {
      cv::projectPoints(points, c.rvec, c.tvec, c.k, c.distortion, out);
    }
    benchmark::DoNotOptimize(out.data);
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}
// With the same radial-tangential coefficients as rtf's distorted benchmarks.
template <class S>
void opencv_project_points_radial_tangential(benchmark::State& state) {
  opencv_project_points<S, rtf::RadialTangential<S>>(state);
}
// With the same twelve coefficients as rtf's rational thin-prism benchmarks.
template <class S>
void opencv_project_points_rational_thin_prism(benchmark::State& state) {
  opencv_project_points<S, rtf::RationalThinPrism<S>>(state);
}
// cv::fisheye::projectPoints with the same fisheye coefficients (rtf_bench::typical).
template <class S>
void opencv_fisheye_project_points(benchmark::State& state) {
  opencv_project_points<S, rtf::Fisheye<S>>(state);
}
#endif

// The memory floor's copy (bench/streaming_copy.hpp), on the same instruction set as the
// kernel it is compared with.
namespace scalar_copy {
using rtf::detail::simd::scalar::vec;
#include "streaming_copy.hpp"
}  // namespace scalar_copy
#if defined(RTF_SIMD_X86)
namespace sse2_copy {
using rtf::detail::simd::sse2::vec;
#include "streaming_copy.hpp"
}  // namespace sse2_copy
#endif
#if defined(RTF_SIMD_HAVE_AVX)
RTF_SIMD_BEGIN_AVX
namespace avx_copy {
using rtf::detail::simd::avx::vec;
#include "streaming_copy.hpp"
}  // namespace avx_copy
RTF_SIMD_END
#endif
#if defined(RTF_SIMD_HAVE_AVX512)
RTF_SIMD_BEGIN_AVX512
namespace avx512_copy {
using rtf::detail::simd::avx512::vec;
#include "streaming_copy.hpp"
}  // namespace avx512_copy
RTF_SIMD_END
#endif

template <class S>
void streaming_copy(const S* in, std::size_t n, S* out) {
  switch (rtf::detail::simd::best_isa()) {
#if defined(RTF_SIMD_HAVE_AVX512)
    case rtf::detail::simd::Isa::avx512:
      return avx512_copy::streaming_copy(in, n, out);
#endif
#if defined(RTF_SIMD_HAVE_AVX)
    case rtf::detail::simd::Isa::avx:
      return avx_copy::streaming_copy(in, n, out);
#endif
#if defined(RTF_SIMD_X86)
    case rtf::detail::simd::Isa::sse2:
      return sse2_copy::streaming_copy(in, n, out);
#endif
    default:
      return scalar_copy::streaming_copy(in, n, out);
  }
}

template <class S>
void floor_memory_copy(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  for (auto _ : state) {
    streaming_copy(s.xyz.data(), n, s.uv.data());
    benchmark::DoNotOptimize(s.uv.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

#if defined(_OPENMP)
// The all-core memory floor: the same copy, one contiguous chunk per OpenMP thread.
template <class S>
void floor_memory_copy_parallel(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  for (auto _ : state) {
#pragma omp parallel
    {
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      const auto thread = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t chunk = (n + threads - 1) / threads / 16 * 16 + 16;
      const std::size_t begin = std::min(n, thread * chunk), end = std::min(n, begin + chunk);
      streaming_copy(s.xyz.data() + 3 * begin, end - begin, s.uv.data() + 2 * begin);
    }
    benchmark::DoNotOptimize(s.uv.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}
#endif

// The arithmetic floor: one division per point (u = z / (z + 1)), nothing else.
template <class S>
void floor_divide(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S> s(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) s.u[i] = s.z[i] / (s.z[i] + S(4));
    benchmark::DoNotOptimize(s.u.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// The memory floor paired with a call: each iteration times the floor's copy, then the call,
// back to back, and `per_floor` is the median over the iterations of call / copy (the row's
// time is the call's alone). On a shared machine the floor's own row moves by a fifth to a
// third between runs of rtf_bench as other tenants' memory traffic comes and goes, and a
// ratio of two rows measured seconds apart moves with it; two calls milliseconds apart meet
// the same machine.
template <class S, class Lens, bool Interleaved>
void paired_with_memory_floor(benchmark::State& state) {
  using clock = std::chrono::steady_clock;
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  std::vector<double> ratios;
  for (auto _ : state) {
    const auto start = clock::now();
    streaming_copy(s.xyz.data(), n, s.uv.data());
    benchmark::ClobberMemory();
    const auto copied = clock::now();
    if constexpr (Interleaved) {
      benchmark::DoNotOptimize(s.camera.project(s.xyz.data(), n, s.uv.data()));
    } else {
      benchmark::DoNotOptimize(s.camera.project(s.x.data(), s.y.data(), s.z.data(), n, s.u.data(), s.v.data()));
    }
    benchmark::ClobberMemory();
    const auto projected = clock::now();
    const std::chrono::duration<double> copy = copied - start, call = projected - copied;
    state.SetIterationTime(call.count());
    ratios.push_back(call / copy);
  }
  std::sort(ratios.begin(), ratios.end());
  if (!ratios.empty()) state.counters["per_floor"] = ratios[ratios.size() / 2];
  set_counters<S>(state, n);
}
template <class S>
void rtf_soa_paired_with_floor(benchmark::State& state) {
  paired_with_memory_floor<S, rtf::NoDistortion<S>, false>(state);
}
template <class S>
void rtf_interleaved_paired_with_floor(benchmark::State& state) {
  paired_with_memory_floor<S, rtf::NoDistortion<S>, true>(state);
}
template <class S>
void rtf_soa_radial_tangential_paired_with_floor(benchmark::State& state) {
  paired_with_memory_floor<S, rtf::RadialTangential<S>, false>(state);
}
template <class S>
void rtf_interleaved_radial_tangential_paired_with_floor(benchmark::State& state) {
  paired_with_memory_floor<S, rtf::RadialTangential<S>, true>(state);
}
template <class S>
void rtf_soa_fisheye_paired_with_floor(benchmark::State& state) {
  paired_with_memory_floor<S, rtf::Fisheye<S>, false>(state);
}
template <class S>
void rtf_interleaved_fisheye_paired_with_floor(benchmark::State& state) {
  paired_with_memory_floor<S, rtf::Fisheye<S>, true>(state);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {100L, 1'000L, 10'000L, 100'000L, 1'000'000L, 10'000'000L}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}
// The paired rows' size: 10^7 points, far past the caches, where memory bounds every call.
void paired_sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10'000'000)->Unit(benchmark::kMicrosecond)->UseManualTime();
}
// The wide-angle models' sizes: in cache, past the caches, at the memory floor.
void wide_angle_sizes(benchmark::internal::Benchmark* b) {
  for (const int n : {1'000, 100'000, 10'000'000}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK_TEMPLATE(rtf_soa, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_one_output_buffer, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_interleaved, double)->Apply(sizes);
BENCHMARK_TEMPLATE(naive_isometry_loop, double)->Apply(sizes);
BENCHMARK_TEMPLATE(eigen_one_liner, double)->Apply(sizes);
BENCHMARK_TEMPLATE(floor_memory_copy, double)->Apply(sizes);
BENCHMARK_TEMPLATE(floor_divide, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa, float)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_one_output_buffer, float)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_interleaved, float)->Apply(sizes);
BENCHMARK_TEMPLATE(naive_isometry_loop, float)->Apply(sizes);
BENCHMARK_TEMPLATE(eigen_one_liner, float)->Apply(sizes);
BENCHMARK_TEMPLATE(floor_memory_copy, float)->Apply(sizes);
BENCHMARK_TEMPLATE(floor_divide, float)->Apply(sizes);
#if RTF_BENCH_HAVE_OPENCV
BENCHMARK_TEMPLATE(opencv_project_points, double)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_project_points, float)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_project_points_radial_tangential, double)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_project_points_radial_tangential, float)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_project_points_rational_thin_prism, double)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_project_points_rational_thin_prism, float)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_fisheye_project_points, double)->Apply(sizes);
BENCHMARK_TEMPLATE(opencv_fisheye_project_points, float)->Apply(sizes);
#endif
BENCHMARK_TEMPLATE(rtf_soa_radial_tangential, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_radial_tangential, double)->Apply(sizes);
BENCHMARK_TEMPLATE(per_point_radial_tangential, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_radial_tangential, float)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_radial_tangential, float)->Apply(sizes);
BENCHMARK_TEMPLATE(per_point_radial_tangential, float)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_rational_thin_prism, double)->Apply(sizes);
BENCHMARK_TEMPLATE(per_point_rational_thin_prism, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_rational_thin_prism, float)->Apply(sizes);
BENCHMARK_TEMPLATE(per_point_rational_thin_prism, float)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_unified, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_unified, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_unified, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_unified, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_extended_unified, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_extended_unified, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_extended_unified, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_extended_unified, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_double_sphere, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_double_sphere, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_double_sphere, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_double_sphere, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_field_of_view, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_field_of_view, double)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_field_of_view, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(per_point_field_of_view, float)->Apply(wide_angle_sizes);
BENCHMARK_TEMPLATE(rtf_soa_fisheye, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_fisheye, double)->Apply(sizes);
BENCHMARK_TEMPLATE(per_point_fisheye, double)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_soa_fisheye, float)->Apply(sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_fisheye, float)->Apply(sizes);
BENCHMARK_TEMPLATE(per_point_fisheye, float)->Apply(sizes);

BENCHMARK_TEMPLATE(rtf_soa_paired_with_floor, double)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_paired_with_floor, double)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_soa_radial_tangential_paired_with_floor, double)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_radial_tangential_paired_with_floor, double)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_soa_fisheye_paired_with_floor, double)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_fisheye_paired_with_floor, double)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_soa_paired_with_floor, float)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_paired_with_floor, float)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_soa_radial_tangential_paired_with_floor, float)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_radial_tangential_paired_with_floor, float)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_soa_fisheye_paired_with_floor, float)->Apply(paired_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_fisheye_paired_with_floor, float)->Apply(paired_sizes);

BENCHMARK_TEMPLATE(rtf_soa_denormal, double)->Arg(10'000)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(rtf_soa_denormal, float)->Arg(10'000)->Unit(benchmark::kMicrosecond);
#if defined(_OPENMP)
void large_sizes(benchmark::internal::Benchmark* b) {
  for (long n : {1'000'000L, 10'000'000L}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond)->UseRealTime();
}
BENCHMARK_TEMPLATE(rtf_soa_parallel, double)->Apply(large_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_parallel, double)->Apply(large_sizes);
BENCHMARK_TEMPLATE(floor_memory_copy_parallel, double)->Apply(large_sizes);
BENCHMARK_TEMPLATE(rtf_soa_parallel, float)->Apply(large_sizes);
BENCHMARK_TEMPLATE(rtf_interleaved_parallel, float)->Apply(large_sizes);
BENCHMARK_TEMPLATE(floor_memory_copy_parallel, float)->Apply(large_sizes);
#endif

namespace {
const bool registered = [] {
  for (const char* scalar : {"double", "float"}) {
    for (const char* n : {"100", "1000", "10000", "100000", "1000000", "10000000"}) {
      const auto name = [&](const char* kernel) { return std::string(kernel) + "<" + scalar + ">/" + n; };
      for (const char* subject : {"rtf_soa", "rtf_interleaved"}) {
#if RTF_BENCH_HAVE_OPENCV
        rtf_bench::compare(name(subject), name("opencv_project_points"));
#endif
        rtf_bench::compare(name(subject), name("naive_isometry_loop"));
        rtf_bench::compare(name(subject), name("eigen_one_liner"));
        rtf_bench::compare(name(subject), name("floor_memory_copy"));
        rtf_bench::compare(name(subject), name("floor_divide"));
      }
    }
    // Through the lens: against OpenCV with the same coefficients, the per-point loop, rtf's
    // own pinhole kernel and the memory floor.
    for (const char* n : {"100", "1000", "10000", "100000", "1000000", "10000000"}) {
      const auto name = [&](const char* kernel) { return std::string(kernel) + "<" + scalar + ">/" + n; };
      for (const char* subject : {"rtf_soa_radial_tangential", "rtf_interleaved_radial_tangential"}) {
#if RTF_BENCH_HAVE_OPENCV
        rtf_bench::compare(name(subject), name("opencv_project_points_radial_tangential"));
#endif
        rtf_bench::compare(name(subject), name("per_point_radial_tangential"));
        rtf_bench::compare(name(subject), name("floor_memory_copy"));
      }
      rtf_bench::compare(name("rtf_soa_radial_tangential"), name("rtf_soa"));
#if RTF_BENCH_HAVE_OPENCV
      rtf_bench::compare(name("rtf_soa_rational_thin_prism"), name("opencv_project_points_rational_thin_prism"));
#endif
      rtf_bench::compare(name("rtf_soa_rational_thin_prism"), name("per_point_rational_thin_prism"));
      rtf_bench::compare(name("rtf_soa_rational_thin_prism"), name("rtf_soa_radial_tangential"));
      for (const char* model : {"unified", "extended_unified", "double_sphere", "field_of_view"}) {
        const std::string soa = std::string("rtf_soa_") + model, loop = std::string("per_point_") + model;
        rtf_bench::compare(name(soa.c_str()), name(loop.c_str()));
        rtf_bench::compare(name(soa.c_str()), name("rtf_soa"));
        rtf_bench::compare(name(soa.c_str()), name("floor_memory_copy"));
      }
      rtf_bench::compare(name("rtf_interleaved_radial_tangential"), name("rtf_interleaved"));
      for (const char* subject : {"rtf_soa_fisheye", "rtf_interleaved_fisheye"}) {
#if RTF_BENCH_HAVE_OPENCV
        rtf_bench::compare(name(subject), name("opencv_fisheye_project_points"));
#endif
        rtf_bench::compare(name(subject), name("per_point_fisheye"));
        rtf_bench::compare(name(subject), name("floor_memory_copy"));
      }
      rtf_bench::compare(name("rtf_soa_fisheye"), name("rtf_soa"));
      rtf_bench::compare(name("rtf_interleaved_fisheye"), name("rtf_interleaved"));
    }
    rtf_bench::compare(std::string("rtf_soa_denormal<") + scalar + ">/10000",
                       std::string("rtf_soa<") + scalar + ">/10000");
#if defined(_OPENMP)
    for (const char* n : {"1000000", "10000000"}) {
      for (const char* layout : {"soa", "interleaved"}) {
        const std::string suffix = std::string("<") + scalar + ">/" + n;
        rtf_bench::compare(std::string("rtf_") + layout + "_parallel" + suffix + "/real_time",
                           "floor_memory_copy_parallel" + suffix + "/real_time", rtf_bench::Clock::wall);
        rtf_bench::compare(std::string("rtf_") + layout + "_parallel" + suffix + "/real_time",
                           std::string("rtf_") + layout + suffix, rtf_bench::Clock::wall);
      }
    }
#endif
  }
  return true;
}();
}  // namespace
