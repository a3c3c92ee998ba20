// bench/jacobians.cpp: batched projection with Jacobians (pixel, J_pixel_point, J_pixel_pose)
// over N points, pinhole and through OpenCV's radial-tangential and fisheye lenses: rtf's two
// layouts (per-point blocks from interleaved points, planes from structure of arrays) against
// the single-point project_with_jacobians in a loop, cv::projectPoints with its jacobian output
// (when OpenCV is found), ceres::AutoDiffCostFunction of the same reprojection residual (when
// Ceres is found), and rtf's own projection without Jacobians (bench/projection.cpp's
// rtf_interleaved, at the same N).
#include <benchmark/benchmark.h>

#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#if RTF_BENCH_HAVE_OPENCV
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#endif
#if RTF_BENCH_HAVE_CERES
#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>
#endif

#include "projection_scene.hpp"
#include "ratio_reporter.hpp"

namespace {

using rtf_bench::Cam;
using rtf_bench::World;

// The projection benchmarks' camera and points (bench/projection_scene.hpp), and room for the
// outputs: blocks (uv 2, J_pixel_point 6, J_pixel_pose 12 per point) and planes.
template <class S, class Lens>
struct Scene : rtf_bench::Points<S> {
  rtf::Camera<Cam, World, rtf::camera_model_t<Lens>> camera = rtf_bench::typical_camera<S, Lens>();
  std::vector<S> uv, point, pose;
  explicit Scene(std::size_t n) : rtf_bench::Points<S>(n), uv(2 * n), point(6 * n), pose(12 * n) {}
};

// 3 scalars read, 2 + 6 + 12 written per point.
template <class S>
void set_counters(benchmark::State& state, std::size_t n) {
  rtf_bench::set_counters<S>(state, n, 23);
}

// Interleaved points into per-point blocks (Ceres' row-major layout).
template <class S, class Lens = rtf::NoDistortion<S>>
void rtf_jacobian_blocks(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        s.camera.project_with_jacobians(s.xyz.data(), n, s.uv.data(), s.point.data(), s.pose.data()));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// Structure of arrays into planes.
template <class S, class Lens = rtf::NoDistortion<S>>
void rtf_jacobian_planes(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.camera.project_with_jacobians(s.x.data(), s.y.data(), s.z.data(), n, s.uv.data(),
                                                             s.uv.data() + n, s.point.data(), s.pose.data()));
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

// What a caller without the batched call writes: the single-point project_with_jacobians in a
// loop, copied into the same blocks.
template <class S, class Lens = rtf::NoDistortion<S>>
void per_point_jacobians(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<S, Lens> s(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto j = s.camera.project_with_jacobians(rtf::Point<World, S>(s.x[i], s.y[i], s.z[i]));
      s.uv[2 * i] = j.pixel.u();
      s.uv[2 * i + 1] = j.pixel.v();
      Eigen::Map<Eigen::Matrix<S, 2, 3, Eigen::RowMajor>>(s.point.data() + 6 * i) = j.J_pixel_point.matrix();
      Eigen::Map<Eigen::Matrix<S, 2, 6, Eigen::RowMajor>>(s.pose.data() + 12 * i) = j.J_pixel_pose.matrix();
    }
    benchmark::DoNotOptimize(s.uv.data());
    benchmark::ClobberMemory();
  }
  set_counters<S>(state, n);
}

#if RTF_BENCH_HAVE_OPENCV
// cv::projectPoints (cv::fisheye::projectPoints for the fisheye) with its jacobian output: the
// pixels and d pixel / d (rvec, tvec, f, c, distortion), 2N rows (double only).
template <class Lens = rtf::NoDistortion<double>>
void opencv_project_points_jacobian(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<double, Lens> s(n);
  const cv::Mat points(static_cast<int>(n), 1, CV_64FC3, s.xyz.data());
  const Eigen::Vector3d r = s.camera.extrinsics().rotation().to_rotation_vector();
  const Eigen::Vector3d t = s.camera.extrinsics().translation().eigen();
  const cv::Mat rvec = (cv::Mat_<double>(3, 1) << r.x(), r.y(), r.z());
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
  const rtf::Intrinsics<double>& k = s.camera.intrinsics();
  const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx(), 0, k.cx(), 0, k.fy(), k.cy(), 0, 0, 1);
  const Lens& d = s.camera.distortion();
  cv::Mat coefficients;
  if constexpr (std::is_same_v<Lens, rtf::RadialTangential<double>>) {
    coefficients = (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
  } else if constexpr (std::is_same_v<Lens, rtf::Fisheye<double>>) {
    coefficients = (cv::Mat_<double>(1, 4) << d.k1, d.k2, d.k3, d.k4);
  }
  cv::Mat out, jacobian;
  for (auto _ : state) {
    if constexpr (std::is_same_v<Lens, rtf::Fisheye<double>>) {
      cv::fisheye::projectPoints(points, out, rvec, tvec, K, coefficients, 0.0, jacobian);
    } else {
      cv::projectPoints(points, rvec, tvec, K, coefficients, out, jacobian);
    }
    benchmark::DoNotOptimize(jacobian.data);
    benchmark::ClobberMemory();
  }
  set_counters<double>(state, n);
}
#endif

#if RTF_BENCH_HAVE_CERES
// The reprojection residual as a Ceres user writes it (the bundle adjuster's): pose = (rvec,
// t), rotated by ceres::AngleAxisRotatePoint, divided by depth, through rtf's lens model (the
// same formulas in Jets), then K.
template <class Lens>
struct Reprojection {
  rtf::Intrinsics<double> k;
  Lens lens;
  template <class T>
  bool operator()(const T* pose, const T* point, T* pixel) const {
    T p[3];
    ceres::AngleAxisRotatePoint(pose, point, p);
    for (int i = 0; i < 3; ++i) p[i] += pose[3 + i];
    const Eigen::Matrix<T, 2, 1> n(p[0] / p[2], p[1] / p[2]);
    const Eigen::Matrix<T, 2, 1> d = lens.template cast<T>().distort(n);
    pixel[0] = T(k.fx()) * d.x() + T(k.skew()) * d.y() + T(k.cx());
    pixel[1] = T(k.fy()) * d.y() + T(k.cy());
    return true;
  }
};

// ceres::AutoDiffCostFunction<Reprojection, 2, 6, 3>::Evaluate for every point: the residual
// and its row-major 2x6 and 2x3 Jacobians, by ceres::Jet autodiff.
template <class Lens = rtf::NoDistortion<double>>
void ceres_autodiff_jacobians(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<double, Lens> s(n);
  const ceres::AutoDiffCostFunction<Reprojection<Lens>, 2, 6, 3> cost(
      new Reprojection<Lens>{s.camera.intrinsics(), s.camera.distortion()});
  const Eigen::Vector3d r = s.camera.extrinsics().rotation().to_rotation_vector();
  const Eigen::Vector3d t = s.camera.extrinsics().translation().eigen();
  const double pose[6] = {r.x(), r.y(), r.z(), t.x(), t.y(), t.z()};
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const double* parameters[2] = {pose, s.xyz.data() + 3 * i};
      double* jacobians[2] = {s.pose.data() + 12 * i, s.point.data() + 6 * i};
      benchmark::DoNotOptimize(cost.Evaluate(parameters, s.uv.data() + 2 * i, jacobians));
    }
    benchmark::ClobberMemory();
  }
  set_counters<double>(state, n);
}
#endif

template <class S>
void rtf_jacobian_blocks_radial_tangential(benchmark::State& state) {
  rtf_jacobian_blocks<S, rtf::RadialTangential<S>>(state);
}
template <class S>
void rtf_jacobian_planes_radial_tangential(benchmark::State& state) {
  rtf_jacobian_planes<S, rtf::RadialTangential<S>>(state);
}
template <class S>
void per_point_jacobians_radial_tangential(benchmark::State& state) {
  per_point_jacobians<S, rtf::RadialTangential<S>>(state);
}
template <class S>
void rtf_jacobian_blocks_fisheye(benchmark::State& state) {
  rtf_jacobian_blocks<S, rtf::Fisheye<S>>(state);
}
template <class S>
void rtf_jacobian_planes_fisheye(benchmark::State& state) {
  rtf_jacobian_planes<S, rtf::Fisheye<S>>(state);
}
template <class S>
void per_point_jacobians_fisheye(benchmark::State& state) {
  per_point_jacobians<S, rtf::Fisheye<S>>(state);
}
#if RTF_BENCH_HAVE_OPENCV
void opencv_project_points_jacobian_radial_tangential(benchmark::State& state) {
  opencv_project_points_jacobian<rtf::RadialTangential<double>>(state);
}
void opencv_fisheye_project_points_jacobian(benchmark::State& state) {
  opencv_project_points_jacobian<rtf::Fisheye<double>>(state);
}
#endif
#if RTF_BENCH_HAVE_CERES
void ceres_autodiff_jacobians_radial_tangential(benchmark::State& state) {
  ceres_autodiff_jacobians<rtf::RadialTangential<double>>(state);
}
void ceres_autodiff_jacobians_fisheye(benchmark::State& state) {
  ceres_autodiff_jacobians<rtf::Fisheye<double>>(state);
}
#endif

// Up to 1e6 points: 23 scalars a point, 184 MB in double.
void jacobian_sizes(benchmark::internal::Benchmark* b) {
  for (long n : {100L, 1'000L, 10'000L, 100'000L, 1'000'000L}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK_TEMPLATE(rtf_jacobian_blocks, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_planes, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(per_point_jacobians, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_blocks, float)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_planes, float)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(per_point_jacobians, float)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_blocks_radial_tangential, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_planes_radial_tangential, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(per_point_jacobians_radial_tangential, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_blocks_fisheye, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(rtf_jacobian_planes_fisheye, double)->Apply(jacobian_sizes);
BENCHMARK_TEMPLATE(per_point_jacobians_fisheye, double)->Apply(jacobian_sizes);
#if RTF_BENCH_HAVE_OPENCV
BENCHMARK(opencv_project_points_jacobian)->Apply(jacobian_sizes);
BENCHMARK(opencv_project_points_jacobian_radial_tangential)->Apply(jacobian_sizes);
BENCHMARK(opencv_fisheye_project_points_jacobian)->Apply(jacobian_sizes);
#endif
#if RTF_BENCH_HAVE_CERES
BENCHMARK(ceres_autodiff_jacobians)->Apply(jacobian_sizes);
BENCHMARK(ceres_autodiff_jacobians_radial_tangential)->Apply(jacobian_sizes);
BENCHMARK(ceres_autodiff_jacobians_fisheye)->Apply(jacobian_sizes);
#endif

namespace {
const bool registered = [] {
  for (const char* n : {"100", "1000", "10000", "100000", "1000000"}) {
    // Each model: rtf's two layouts against OpenCV, Ceres, the single-point loop and rtf's
    // projection without Jacobians.
    for (const std::string lens : {"", "_radial_tangential", "_fisheye"}) {
      const auto name = [&](const std::string& kernel, const char* scalar) {
        return kernel + (scalar[0] != '\0' ? std::string("<") + scalar + ">" : std::string()) + "/" + n;
      };
      const std::string opencv =
          lens == "_fisheye" ? "opencv_fisheye_project_points_jacobian" : "opencv_project_points_jacobian" + lens;
      for (const std::string layout : {"rtf_jacobian_blocks", "rtf_jacobian_planes"}) {
#if RTF_BENCH_HAVE_OPENCV
        rtf_bench::compare(name(layout + lens, "double"), name(opencv, ""));
#endif
#if RTF_BENCH_HAVE_CERES
        rtf_bench::compare(name(layout + lens, "double"), name("ceres_autodiff_jacobians" + lens, ""));
#endif
        rtf_bench::compare(name(layout + lens, "double"), name("per_point_jacobians" + lens, "double"));
        rtf_bench::compare(name(layout + lens, "double"), name("rtf_interleaved" + lens, "double"));
        if (lens.empty()) {
          rtf_bench::compare(name(layout, "float"), name("per_point_jacobians", "float"));
          rtf_bench::compare(name(layout, "float"), name("rtf_interleaved", "float"));
        }
      }
    }
  }
  return true;
}();
}  // namespace
