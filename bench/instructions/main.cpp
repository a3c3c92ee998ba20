// main.cpp, the program rtf_instructions: builds the same 4096 inputs for rtf's compositions
// and for the Eigen code a user writes instead, and runs one measured function
// (measured.hpp) over them, so that callgrind can count the instructions of that function
// and nothing else (the runtime_instructions target, bench/instructions.cmake): counts repeat
// exactly on a machine whose timings do not.
//
//   rtf_instructions <function>    runs <function> once over the inputs, prints a checksum
#include <cstdio>
#include <random>
#include <string_view>
#include <vector>

#include "measured.hpp"

namespace {

struct Inputs {
  std::vector<Eigen::Matrix3d> r1, r2;
  std::vector<Eigen::Vector3d> t1, t2;
};

Inputs make_inputs() {
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> normal;
  Inputs in;
  for (std::size_t i = 0; i < measured_count; ++i) {
    for (auto* r : {&in.r1, &in.r2}) {
      r->push_back(
          Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix());
    }
    for (auto* t : {&in.t1, &in.t2}) t->push_back(Eigen::Vector3d(normal(rng), normal(rng), normal(rng)));
  }
  return in;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: rtf_instructions <measured function>\n");
    return 2;
  }
  const Inputs in = make_inputs();
  const std::string_view function = argv[1];
  double checksum = 0;
  if (function == "compose_transform_rtf" || function == "compose_rotation_rtf") {
    std::vector<rtf::Transform<World, Body>> a;
    std::vector<rtf::Transform<Body, Tool>> b;
    for (std::size_t i = 0; i < measured_count; ++i) {
      a.emplace_back(rtf::Rotation<World, Body>::from_matrix(in.r1[i]), rtf::Vector<World>(in.t1[i]));
      b.emplace_back(rtf::Rotation<Body, Tool>::from_matrix(in.r2[i]), rtf::Vector<Body>(in.t2[i]));
    }
    if (function == "compose_transform_rtf") {
      std::vector<rtf::Transform<World, Tool>> out(measured_count);
      compose_transform_rtf(a.data(), b.data(), out.data());
      for (const auto& t : out) checksum += t.rotation().matrix().sum() + t.translation().eigen().sum();
    } else {
      std::vector<rtf::Rotation<World, Body>> ra;
      std::vector<rtf::Rotation<Body, Tool>> rb;
      for (std::size_t i = 0; i < measured_count; ++i) {
        ra.push_back(a[i].rotation());
        rb.push_back(b[i].rotation());
      }
      std::vector<rtf::Rotation<World, Tool>> out(measured_count);
      compose_rotation_rtf(ra.data(), rb.data(), out.data());
      for (const auto& r : out) checksum += r.matrix().sum();
    }
  } else if (function == "compose_transform_eigen_matrix_vector") {
    std::vector<RawPose> a(measured_count), b(measured_count), out(measured_count);
    for (std::size_t i = 0; i < measured_count; ++i) {
      a[i] = {in.r1[i], in.t1[i]};
      b[i] = {in.r2[i], in.t2[i]};
    }
    compose_transform_eigen_matrix_vector(a.data(), b.data(), out.data());
    for (const auto& p : out) checksum += p.r.sum() + p.t.sum();
  } else if (function == "compose_transform_eigen_isometry") {
    std::vector<Eigen::Isometry3d> a(measured_count), b(measured_count), out(measured_count);
    for (std::size_t i = 0; i < measured_count; ++i) {
      a[i].setIdentity();
      a[i].linear() = in.r1[i];
      a[i].translation() = in.t1[i];
      b[i].setIdentity();
      b[i].linear() = in.r2[i];
      b[i].translation() = in.t2[i];
    }
    compose_transform_eigen_isometry(a.data(), b.data(), out.data());
    for (const auto& t : out) checksum += t.matrix().sum();
  } else if (function == "compose_rotation_eigen") {
    std::vector<Eigen::Matrix3d> out(measured_count);
    compose_rotation_eigen(in.r1.data(), in.r2.data(), out.data());
    for (const auto& r : out) checksum += r.sum();
  } else if (function == "transform_point_rtf") {
    std::vector<rtf::Transform<World, Body>> t;
    std::vector<rtf::Point<Body>> p;
    for (std::size_t i = 0; i < measured_count; ++i) {
      t.emplace_back(rtf::Rotation<World, Body>::from_matrix(in.r1[i]), rtf::Vector<World>(in.t1[i]));
      p.emplace_back(in.t2[i]);
    }
    std::vector<rtf::Point<World>> out(measured_count);
    transform_point_rtf(t.data(), p.data(), out.data());
    for (const auto& q : out) checksum += q.eigen().sum();
  } else if (function == "transform_point_eigen_matrix_vector") {
    std::vector<RawPose> t(measured_count);
    for (std::size_t i = 0; i < measured_count; ++i) t[i] = {in.r1[i], in.t1[i]};
    std::vector<Eigen::Vector3d> out(measured_count);
    transform_point_eigen_matrix_vector(t.data(), in.t2.data(), out.data());
    for (const auto& q : out) checksum += q.sum();
  } else if (function == "transform_point_eigen_isometry") {
    std::vector<Eigen::Isometry3d> t(measured_count);
    for (std::size_t i = 0; i < measured_count; ++i) {
      t[i].setIdentity();
      t[i].linear() = in.r1[i];
      t[i].translation() = in.t1[i];
    }
    std::vector<Eigen::Vector3d> out(measured_count);
    transform_point_eigen_isometry(t.data(), in.t2.data(), out.data());
    for (const auto& q : out) checksum += q.sum();
  } else {
    std::fprintf(stderr, "rtf_instructions: no measured function '%s'\n", argv[1]);
    return 2;
  }
  std::printf("%s over %zu inputs: checksum %.17g\n", argv[1], measured_count, checksum);
  return 0;
}
