// bench/lie.cpp: the typed Jacobians of rtf/lie/ against ceres::Jet autodiff of the same
// functions (what a user without closed forms writes), for SO(3) and SE(3): J_r(w) as the
// derivative of log(exp(w)^-1 exp(w + d)), J_r(w)^-1 of log(exp(w) exp(d)), and the Jacobian of
// a transform's action on a point. Built when ceres/jet.h is found.
#include <benchmark/benchmark.h>

#if defined(RTF_BENCH_HAVE_CERES_JET)
#include <ceres/jet.h>
#include <rtf/rtf.hpp>

#include <cstddef>
#include <random>
#include <vector>

#include "batch_runner.hpp"
#include "ratio_reporter.hpp"

namespace {

RTF_FRAME(World);
RTF_FRAME(Body);

constexpr std::size_t batch = 1024;

struct LieSamples {
  std::vector<rtf::RotationVector<Body>> rotation_vectors;
  std::vector<rtf::Twist<Body>> twists;
  std::vector<rtf::Transform<World, Body>> poses;
  std::vector<rtf::Point<Body>> points;
  LieSamples() {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal;
    for (std::size_t i = 0; i < batch; ++i) {
      const Eigen::Vector3d w(normal(rng), normal(rng), normal(rng));
      rotation_vectors.emplace_back(Eigen::Vector3d(w.normalized() * std::abs(normal(rng))));
      twists.emplace_back(rtf::Vector<Body>(normal(rng), normal(rng), normal(rng)), rotation_vectors.back().vector());
      poses.push_back(rtf::exp(twists.back()).relabel<World, Body>());
      points.emplace_back(normal(rng), normal(rng), normal(rng));
    }
  }
};

const LieSamples& samples() {
  static const LieSamples s;
  return s;
}

using rtf_bench::run_batch;

// N Jets with the given values whose derivative slots are the identity: d / d values.
template <int N, class Values>
Eigen::Matrix<ceres::Jet<double, N>, N, 1> seeded(const Values& values) {
  Eigen::Matrix<ceres::Jet<double, N>, N, 1> out;
  for (int i = 0; i < N; ++i) out(i) = ceres::Jet<double, N>(values[i], i);
  return out;
}

template <int N, class Vector>
Eigen::Matrix<double, Vector::RowsAtCompileTime, N> derivatives(const Vector& v) {
  Eigen::Matrix<double, Vector::RowsAtCompileTime, N> j;
  for (int r = 0; r < Vector::RowsAtCompileTime; ++r) j.row(r) = v(r).v.transpose();
  return j;
}

void so3_right_jacobian_rtf(benchmark::State& s) {
  run_batch(s, samples().rotation_vectors, [](const rtf::RotationVector<Body>& w) { return rtf::right_jacobian(w); });
}
void so3_right_jacobian_jet(benchmark::State& s) {
  using Jet = ceres::Jet<double, 3>;
  run_batch(s, samples().rotation_vectors, [](const rtf::RotationVector<Body>& w) {
    const Eigen::Matrix<Jet, 3, 1> v = seeded<3>(w);
    const auto base = rtf::exp(w).cast<Jet>();
    return derivatives<3>(rtf::log(base.inverse() * rtf::exp(rtf::RotationVector<Body, Jet>(v))).eigen());
  });
}
void so3_right_jacobian_inverse_rtf(benchmark::State& s) {
  run_batch(s, samples().rotation_vectors,
            [](const rtf::RotationVector<Body>& w) { return rtf::right_jacobian_inverse(w); });
}
void so3_right_jacobian_inverse_jet(benchmark::State& s) {
  using Jet = ceres::Jet<double, 3>;
  run_batch(s, samples().rotation_vectors, [](const rtf::RotationVector<Body>& w) {
    const Eigen::Matrix<Jet, 3, 1> d = seeded<3>(Eigen::Vector3d::Zero());
    return derivatives<3>(rtf::log(rtf::exp(w).cast<Jet>() * rtf::exp(rtf::RotationVector<Body, Jet>(d))).eigen());
  });
}
void se3_right_jacobian_rtf(benchmark::State& s) {
  run_batch(s, samples().twists, [](const rtf::Twist<Body>& xi) { return rtf::right_jacobian(xi); });
}
void se3_right_jacobian_jet(benchmark::State& s) {
  using Jet = ceres::Jet<double, 6>;
  run_batch(s, samples().twists, [](const rtf::Twist<Body>& xi) {
    const Eigen::Matrix<Jet, 6, 1> v = seeded<6>(xi);
    const auto base = rtf::exp(xi).cast<Jet>();
    return derivatives<6>(rtf::log(base.inverse() * rtf::exp(rtf::Twist<Body, Jet>(v))).eigen());
  });
}
void se3_right_jacobian_inverse_rtf(benchmark::State& s) {
  run_batch(s, samples().twists, [](const rtf::Twist<Body>& xi) { return rtf::right_jacobian_inverse(xi); });
}
void se3_right_jacobian_inverse_jet(benchmark::State& s) {
  using Jet = ceres::Jet<double, 6>;
  run_batch(s, samples().twists, [](const rtf::Twist<Body>& xi) {
    const Eigen::Matrix<Jet, 6, 1> d = seeded<6>(Eigen::Matrix<double, 6, 1>::Zero());
    return derivatives<6>(rtf::log(rtf::exp(xi).cast<Jet>() * rtf::exp(rtf::Twist<Body, Jet>(d))).eigen());
  });
}
void se3_act_jacobian_rtf(benchmark::State& s) {
  run_batch(s, samples().poses,
            [](const rtf::Transform<World, Body>& t) { return rtf::J_act_x(t, samples().points[0]); });
}
void se3_act_jacobian_jet(benchmark::State& s) {
  using Jet = ceres::Jet<double, 6>;
  run_batch(s, samples().poses, [](const rtf::Transform<World, Body>& t) {
    const Eigen::Matrix<Jet, 6, 1> d = seeded<6>(Eigen::Matrix<double, 6, 1>::Zero());
    const auto moved = rtf::rplus(t.cast<Jet>(), rtf::Twist<Body, Jet>(d)) * samples().points[0].cast<Jet>();
    return derivatives<6>(moved.eigen());
  });
}

}  // namespace

BENCHMARK(so3_right_jacobian_rtf);
BENCHMARK(so3_right_jacobian_jet);
BENCHMARK(so3_right_jacobian_inverse_rtf);
BENCHMARK(so3_right_jacobian_inverse_jet);
BENCHMARK(se3_right_jacobian_rtf);
BENCHMARK(se3_right_jacobian_jet);
BENCHMARK(se3_right_jacobian_inverse_rtf);
BENCHMARK(se3_right_jacobian_inverse_jet);
BENCHMARK(se3_act_jacobian_rtf);
BENCHMARK(se3_act_jacobian_jet);

namespace {
const bool registered = [] {
  for (const char* name : {"so3_right_jacobian", "so3_right_jacobian_inverse", "se3_right_jacobian",
                           "se3_right_jacobian_inverse", "se3_act_jacobian"}) {
    rtf_bench::compare(std::string(name) + "_rtf", std::string(name) + "_jet");
  }
  return true;
}();
}  // namespace
#endif
