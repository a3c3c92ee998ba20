// bench/core.cpp: frame-tagged composition and point transforms against the same
// operations in raw Eigen (Isometry3d, and Matrix3d + Vector3d). Target ratio: 1.00.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <rtf/rtf.hpp>

#include <cstddef>
#include <random>
#include <vector>

#include "ratio_reporter.hpp"

namespace {

RTF_FRAME(World);
RTF_FRAME(Body);
RTF_FRAME(Tool);

// Work on arrays of this many elements per iteration, so that the loop, not one call,
// is timed and the compiler cannot fold the inputs into constants.
constexpr std::size_t batch = 1024;

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

Eigen::Vector3d random_vector(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  return {uniform(rng), uniform(rng), uniform(rng)};
}

struct Inputs {
  std::vector<Eigen::Matrix3d> r1, r2;
  std::vector<Eigen::Vector3d> t1, t2, points;
  Inputs() {
    std::mt19937_64 rng(7);
    for (std::size_t i = 0; i < batch; ++i) {
      r1.push_back(random_rotation(rng));
      r2.push_back(random_rotation(rng));
      t1.push_back(random_vector(rng));
      t2.push_back(random_vector(rng));
      points.push_back(random_vector(rng));
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

// -- composing two transforms ---------------------------------------------------------

void compose_rtf(benchmark::State& state) {
  const Inputs& in = inputs();
  // Reserved, so that the three arrays are allocated in the same order and sizes as the
  // baselines' (their relative addresses decide 4K-aliasing stalls).
  std::vector<rtf::Transform<World, Body>> a;
  std::vector<rtf::Transform<Body, Tool>> b;
  a.reserve(batch);
  b.reserve(batch);
  for (std::size_t i = 0; i < batch; ++i) {
    a.emplace_back(rtf::Rotation<World, Body>::from_matrix_unchecked(in.r1[i]), rtf::Vector<World>(in.t1[i]));
    b.emplace_back(rtf::Rotation<Body, Tool>::from_matrix_unchecked(in.r2[i]), rtf::Vector<Body>(in.t2[i]));
  }
  std::vector<rtf::Transform<World, Tool>> out(batch);
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch; ++i) out[i] = a[i] * b[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(batch));
}

void compose_eigen_isometry(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<Eigen::Isometry3d> a(batch), b(batch), out(batch);
  for (std::size_t i = 0; i < batch; ++i) {
    a[i].setIdentity();
    a[i].linear() = in.r1[i];
    a[i].translation() = in.t1[i];
    b[i].setIdentity();
    b[i].linear() = in.r2[i];
    b[i].translation() = in.t2[i];
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch; ++i) out[i] = a[i] * b[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(batch));
}

// The hand-written pair a user keeps instead of a transform class.
struct RawPose {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
};

void compose_eigen_matrix_vector(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<RawPose> a(batch), b(batch), out(batch);
  for (std::size_t i = 0; i < batch; ++i) {
    a[i] = {in.r1[i], in.t1[i]};
    b[i] = {in.r2[i], in.t2[i]};
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch; ++i) {
      out[i].r.noalias() = a[i].r * b[i].r;
      out[i].t.noalias() = a[i].r * b[i].t + a[i].t;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(batch));
}

// -- transforming one point -----------------------------------------------------------

void point_rtf(benchmark::State& state) {
  const Inputs& in = inputs();
  const rtf::Transform<World, Body> t(rtf::Rotation<World, Body>::from_matrix_unchecked(in.r1[0]),
                                      rtf::Vector<World>(in.t1[0]));
  std::vector<rtf::Point<Body>> p;  // a copy, as the baselines make (same allocation pattern)
  p.reserve(in.points.size());
  for (const auto& x : in.points) p.emplace_back(x);
  std::vector<rtf::Point<World>> out(batch);
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch; ++i) out[i] = t * p[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(batch));
}

void point_eigen_isometry(benchmark::State& state) {
  const Inputs& in = inputs();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = in.r1[0];
  t.translation() = in.t1[0];
  const std::vector<Eigen::Vector3d> p(in.points.begin(), in.points.end());
  std::vector<Eigen::Vector3d> out(batch);
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch; ++i) out[i] = t * p[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(batch));
}

void point_eigen_matrix_vector(benchmark::State& state) {
  const Inputs& in = inputs();
  const Eigen::Matrix3d r = in.r1[0];
  const Eigen::Vector3d d = in.t1[0];
  const std::vector<Eigen::Vector3d> p(in.points.begin(), in.points.end());
  std::vector<Eigen::Vector3d> out(batch);
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch; ++i) out[i] = r * p[i] + d;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(batch));
}

// -- transforming a batch of points (3xN; each side allocates its result) --------------

Eigen::Matrix3Xd random_cloud(Eigen::Index n) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  Eigen::Matrix3Xd cloud(3, n);
  for (Eigen::Index i = 0; i < n; ++i) cloud.col(i) << uniform(rng), uniform(rng), uniform(rng);
  return cloud;
}

void batch_rtf(benchmark::State& state) {
  const Inputs& in = inputs();
  const rtf::Transform<World, Body> t(rtf::Rotation<World, Body>::from_matrix_unchecked(in.r1[0]),
                                      rtf::Vector<World>(in.t1[0]));
  const rtf::Points<Body> cloud(random_cloud(state.range(0)));
  for (auto _ : state) {
    rtf::Points<World> out = t * cloud;
    benchmark::DoNotOptimize(out.eigen().data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void batch_eigen_isometry(benchmark::State& state) {
  const Inputs& in = inputs();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = in.r1[0];
  t.translation() = in.t1[0];
  const Eigen::Matrix3Xd cloud = random_cloud(state.range(0));
  for (auto _ : state) {
    Eigen::Matrix3Xd out = t * cloud;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void batch_eigen_matrix_vector(benchmark::State& state) {
  const Inputs& in = inputs();
  const Eigen::Matrix3d r = in.r1[0];
  const Eigen::Vector3d d = in.t1[0];
  const Eigen::Matrix3Xd cloud = random_cloud(state.range(0));
  for (auto _ : state) {
    Eigen::Matrix3Xd out(3, cloud.cols());
    out.noalias() = r * cloud;
    out.colwise() += d;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The one-liner many users write: Eigen evaluates the product into a temporary first.
void batch_eigen_one_liner(benchmark::State& state) {
  const Inputs& in = inputs();
  const Eigen::Matrix3d r = in.r1[0];
  const Eigen::Vector3d d = in.t1[0];
  const Eigen::Matrix3Xd cloud = random_cloud(state.range(0));
  for (auto _ : state) {
    Eigen::Matrix3Xd out = (r * cloud).colwise() + d;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(compose_rtf);
BENCHMARK(compose_eigen_isometry);
BENCHMARK(compose_eigen_matrix_vector);
BENCHMARK(point_rtf);
BENCHMARK(point_eigen_isometry);
BENCHMARK(point_eigen_matrix_vector);
BENCHMARK(batch_rtf)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(batch_eigen_isometry)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(batch_eigen_matrix_vector)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(batch_eigen_one_liner)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

namespace {
const bool registered = [] {
  rtf_bench::compare("compose_rtf", "compose_eigen_isometry");
  rtf_bench::compare("compose_rtf", "compose_eigen_matrix_vector");
  rtf_bench::compare("point_rtf", "point_eigen_isometry");
  rtf_bench::compare("point_rtf", "point_eigen_matrix_vector");
  rtf_bench::compare("batch_rtf/1000000", "batch_eigen_isometry/1000000");
  rtf_bench::compare("batch_rtf/1000000", "batch_eigen_matrix_vector/1000000");
  rtf_bench::compare("batch_rtf/1000000", "batch_eigen_one_liner/1000000");
  return true;
}();
}  // namespace
