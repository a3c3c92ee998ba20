// bench/parameterize.cpp: rotation parameterizations and exp/log, rtf against Eigen's own
// (Quaternion(Matrix3), AngleAxis, eulerAngles, and the general matrix exp/log).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <rtf/rtf.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include <cstddef>
#include <random>
#include <vector>

#include "batch_runner.hpp"
#include "ratio_reporter.hpp"

namespace {

RTF_FRAME(World);
RTF_FRAME(Body);
using R = rtf::Rotation<World, Body>;
using T = rtf::Transform<World, Body>;

constexpr std::size_t batch = 1024;

struct Samples {
  std::vector<Eigen::Matrix3d> matrices;
  std::vector<R> rotations;
  std::vector<Eigen::Quaterniond> quaternions;
  std::vector<Eigen::Vector3d> rotation_vectors;
  std::vector<Eigen::Vector3d> euler_zyx;  // intrinsic z-y-x angles
  std::vector<Eigen::Matrix<double, 6, 1>> twists;
  std::vector<T> transforms;
  Samples() {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> normal;
    for (std::size_t i = 0; i < batch; ++i) {
      const Eigen::Quaterniond q = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      matrices.push_back(q.toRotationMatrix());
      rotations.push_back(R::from_matrix_unchecked(matrices.back()));
      quaternions.push_back(q);
      rotation_vectors.push_back(rotations.back().to_rotation_vector());
      euler_zyx.push_back(Eigen::Vector3d(normal(rng), 0.5 * normal(rng), normal(rng)));
      Eigen::Matrix<double, 6, 1> xi;
      xi << normal(rng), normal(rng), normal(rng), rotation_vectors.back();
      twists.push_back(xi);
      transforms.push_back(T::from_exp_coordinates(xi));
    }
  }
};

const Samples& samples() {
  static const Samples s;
  return s;
}

using rtf_bench::run_batch;

using Seq = rtf::intrinsic<rtf::Axis::z, rtf::Axis::y, rtf::Axis::x>;

void to_quaternion_rtf(benchmark::State& s) {
  run_batch(s, samples().rotations, [](const R& r) { return r.to_quaternion(); });
}
void to_quaternion_eigen(benchmark::State& s) {
  run_batch(s, samples().matrices, [](const Eigen::Matrix3d& m) { return Eigen::Quaterniond(m); });
}
void from_quaternion_rtf(benchmark::State& s) {
  run_batch(s, samples().quaternions, [](const Eigen::Quaterniond& q) { return R::from_quaternion(q); });
}
void from_quaternion_eigen(benchmark::State& s) {
  run_batch(s, samples().quaternions, [](const Eigen::Quaterniond& q) { return q.normalized().toRotationMatrix(); });
}
void to_axis_angle_rtf(benchmark::State& s) {
  run_batch(s, samples().rotations, [](const R& r) { return r.to_axis_angle(); });
}
void to_axis_angle_eigen(benchmark::State& s) {
  run_batch(s, samples().matrices, [](const Eigen::Matrix3d& m) { return Eigen::AngleAxisd(m); });
}
void from_axis_angle_rtf(benchmark::State& s) {
  run_batch(s, samples().rotation_vectors, [](const Eigen::Vector3d& w) { return R::from_axis_angle(w, w.norm()); });
}
void from_axis_angle_eigen(benchmark::State& s) {
  run_batch(s, samples().rotation_vectors,
            [](const Eigen::Vector3d& w) { return Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix(); });
}
void to_euler_rtf(benchmark::State& s) {
  run_batch(s, samples().rotations, [](const R& r) { return r.to_euler<Seq>(); });
}
void to_euler_eigen(benchmark::State& s) {
  run_batch(s, samples().matrices, [](const Eigen::Matrix3d& m) { return Eigen::Vector3d(m.eulerAngles(2, 1, 0)); });
}
void from_euler_rtf(benchmark::State& s) {
  run_batch(s, samples().euler_zyx, [](const Eigen::Vector3d& a) { return R::from_euler<Seq>(a.x(), a.y(), a.z()); });
}
void from_euler_eigen(benchmark::State& s) {
  run_batch(s, samples().euler_zyx, [](const Eigen::Vector3d& a) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitX()));
  });
}
void so3_exp_rtf(benchmark::State& s) {
  run_batch(s, samples().rotation_vectors,
            [](const Eigen::Vector3d& w) { return R::from_rotation_vector_unchecked(w); });
}
void so3_exp_eigen(benchmark::State& s) {
  run_batch(s, samples().rotation_vectors,
            [](const Eigen::Vector3d& w) { return Eigen::AngleAxisd(w.norm(), w / w.norm()).toRotationMatrix(); });
}
void so3_log_rtf(benchmark::State& s) {
  run_batch(s, samples().rotations, [](const R& r) { return r.to_rotation_vector(); });
}
void so3_log_eigen(benchmark::State& s) {
  run_batch(s, samples().matrices, [](const Eigen::Matrix3d& m) {
    const Eigen::AngleAxisd aa(m);
    return Eigen::Vector3d(aa.angle() * aa.axis());
  });
}
void se3_exp_rtf(benchmark::State& s) {
  run_batch(s, samples().twists, [](const Eigen::Matrix<double, 6, 1>& xi) { return T::from_exp_coordinates(xi); });
}
void se3_exp_eigen(benchmark::State& s) {
  run_batch(s, samples().twists, [](const Eigen::Matrix<double, 6, 1>& xi) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.topLeftCorner<3, 3>() << 0, -xi(5), xi(4), xi(5), 0, -xi(3), -xi(4), xi(3), 0;
    m.topRightCorner<3, 1>() = xi.head<3>();
    return Eigen::Matrix4d(m.exp());
  });
}
void se3_log_rtf(benchmark::State& s) {
  run_batch(s, samples().transforms, [](const T& t) { return t.to_exp_coordinates(); });
}
void se3_log_eigen(benchmark::State& s) {
  run_batch(s, samples().transforms, [](const T& t) { return Eigen::Matrix4d(t.matrix().log()); });
}

}  // namespace

BENCHMARK(to_quaternion_rtf);
BENCHMARK(to_quaternion_eigen);
BENCHMARK(from_quaternion_rtf);
BENCHMARK(from_quaternion_eigen);
BENCHMARK(to_axis_angle_rtf);
BENCHMARK(to_axis_angle_eigen);
BENCHMARK(from_axis_angle_rtf);
BENCHMARK(from_axis_angle_eigen);
BENCHMARK(to_euler_rtf);
BENCHMARK(to_euler_eigen);
BENCHMARK(from_euler_rtf);
BENCHMARK(from_euler_eigen);
BENCHMARK(so3_exp_rtf);
BENCHMARK(so3_exp_eigen);
BENCHMARK(so3_log_rtf);
BENCHMARK(so3_log_eigen);
BENCHMARK(se3_exp_rtf);
BENCHMARK(se3_exp_eigen);
BENCHMARK(se3_log_rtf)->Unit(benchmark::kMicrosecond);
BENCHMARK(se3_log_eigen)->Unit(benchmark::kMicrosecond);

namespace {
const bool registered = [] {
  for (const char* name : {"to_quaternion", "from_quaternion", "to_axis_angle", "from_axis_angle", "to_euler",
                           "from_euler", "so3_exp", "so3_log", "se3_exp", "se3_log"}) {
    rtf_bench::compare(std::string(name) + "_rtf", std::string(name) + "_eigen");
  }
  return true;
}();
}  // namespace
