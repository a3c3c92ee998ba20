// tests/kernel/kernel_scenes.hpp: what the kernel tests project: random cameras (with and
// without OpenCV's lenses) and points with every awkward input, the kernels this CPU runs, and
// bit-for-bit comparison.
#pragma once

#include <rtf/camera/batched.hpp>
#include <rtf/camera/wide_angle.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "rtf_test.hpp"

namespace kernel_scenes {

using rtf_test::Camera;
using rtf_test::Random;
using rtf_test::World;

// Same bits, or both NaN (the payload of a NaN is not part of the contract).
template <class S>
inline bool same(S a, S b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof(S)) == 0;
}

enum class Awkward { none, nan, inf, behind, on_plane, denormal, huge };

template <class S>
struct Scene {
  rtf::Camera<Camera, World, S> camera;
  std::vector<S> x, y, z;
  std::vector<Awkward> kind;
  std::size_t size() const { return x.size(); }
};

// A random camera and n points, most in front of it, with every awkward input sprinkled in.
template <class S>
Scene<S> random_scene(std::size_t n, Random& random) {
  Scene<S> s{rtf::Camera<Camera, World, S>(
                 rtf::Intrinsics<S>(S(random.uniform(300, 1500)), S(random.uniform(300, 1500)), S(320), S(240), S(1.5)),
                 rtf::Transform<Camera, World>(rtf::Rotation<Camera, World>(random.rotation()),
                                               rtf::Vector<Camera>(random.vector(1.0)))
                     .template cast<S>()),
             {},
             {},
             {},
             {}};
  const rtf::Transform<World, Camera> pose = s.camera.pose().template cast<double>();
  for (std::size_t i = 0; i < n; ++i) {
    const Awkward kind = i % 13 == 3    ? Awkward::nan
                         : i % 13 == 5  ? Awkward::inf
                         : i % 13 == 7  ? Awkward::behind
                         : i % 13 == 8  ? Awkward::on_plane
                         : i % 13 == 9  ? Awkward::denormal
                         : i % 13 == 11 ? Awkward::huge
                                        : Awkward::none;
    double depth = random.uniform(0.2, 20);
    if (kind == Awkward::behind) depth = -depth;
    if (kind == Awkward::on_plane) depth = 0;
    Eigen::Vector3d q = (pose * rtf::Point<Camera>(random.uniform(-3, 3), random.uniform(-3, 3), depth)).eigen();
    if (kind == Awkward::nan) q[static_cast<Eigen::Index>(i % 3)] = std::numeric_limits<double>::quiet_NaN();
    if (kind == Awkward::inf) q[static_cast<Eigen::Index>(i % 3)] = -std::numeric_limits<double>::infinity();
    Eigen::Matrix<S, 3, 1> qs = q.cast<S>();
    if (kind == Awkward::denormal) qs *= std::numeric_limits<S>::min() / S(64);  // mostly subnormal
    if (kind == Awkward::huge) qs *= std::numeric_limits<S>::max() / S(4);
    s.x.push_back(qs.x());
    s.y.push_back(qs.y());
    s.z.push_back(qs.z());
    s.kind.push_back(kind);
  }
  return s;
}

// The scene's camera with one of OpenCV's lenses, coefficients drawn in the range of real
// lenses (radial-tangential: barrel and pincushion, some tangential; fisheye: an equidistant
// lens' small corrections).
template <class S>
rtf::RadialTangential<S> random_lens(Random& random, rtf::RadialTangential<S>) {
  rtf::RadialTangential<S> lens;
  lens.k1 = S(random.uniform(-0.4, 0.2));
  lens.k2 = S(random.uniform(-0.1, 0.2));
  lens.p1 = S(random.uniform(-2e-3, 2e-3));
  lens.p2 = S(random.uniform(-2e-3, 2e-3));
  lens.k3 = S(random.uniform(-0.05, 0.05));
  return lens;
}
template <class S>
rtf::RationalThinPrism<S> random_lens(Random& random, rtf::RationalThinPrism<S>) {
  const rtf::RadialTangential<S> base = random_lens(random, rtf::RadialTangential<S>());
  rtf::RationalThinPrism<S> lens(base);
  lens.k4 = S(random.uniform(-0.3, 0.3));
  lens.k5 = S(random.uniform(-0.05, 0.05));
  lens.k6 = S(random.uniform(-0.01, 0.01));
  lens.s1 = S(random.uniform(-2e-3, 2e-3));
  lens.s2 = S(random.uniform(-2e-3, 2e-3));
  lens.s3 = S(random.uniform(-2e-3, 2e-3));
  lens.s4 = S(random.uniform(-2e-3, 2e-3));
  return lens;
}
// The wide-angle models with parameters of fisheye calibrations (Kalibr's and Basalt's ranges).
template <class S>
rtf::Unified<S> random_lens(Random& random, rtf::Unified<S>) {
  return rtf::Unified<S>(S(random.uniform(0.5, 1.8)));
}
template <class S>
rtf::ExtendedUnified<S> random_lens(Random& random, rtf::ExtendedUnified<S>) {
  return rtf::ExtendedUnified<S>(S(random.uniform(0.4, 0.8)), S(random.uniform(0.6, 1.8)));
}
template <class S>
rtf::DoubleSphere<S> random_lens(Random& random, rtf::DoubleSphere<S>) {
  return rtf::DoubleSphere<S>(S(random.uniform(-0.4, 0.4)), S(random.uniform(0.4, 0.75)));
}
template <class S>
rtf::FieldOfView<S> random_lens(Random& random, rtf::FieldOfView<S>) {
  return rtf::FieldOfView<S>(S(random.uniform(0.6, 2.0)));
}
template <class S>
rtf::Fisheye<S> random_lens(Random& random, rtf::Fisheye<S>) {
  rtf::Fisheye<S> lens;
  lens.k1 = S(random.uniform(-0.1, 0.1));
  lens.k2 = S(random.uniform(-0.05, 0.05));
  lens.k3 = S(random.uniform(-0.01, 0.01));
  lens.k4 = S(random.uniform(-0.005, 0.005));
  return lens;
}
template <class Lens, class S>
rtf::Camera<Camera, World, Lens> with_lens(const rtf::Camera<Camera, World, S>& camera, Random& random) {
  return rtf::Camera<Camera, World, Lens>(camera.intrinsics(), camera.extrinsics(), random_lens(random, Lens()));
}

// What the kernel reads for a camera: its PinholeRows without a lens, its LensRows
// with one (detail::lens_rows, what the public calls give the kernel).
template <class Model>
auto rows_of(const rtf::Camera<Camera, World, Model>& camera) {
  if constexpr (rtf::Camera<Camera, World, Model>::has_distortion) {
    return rtf::detail::lens_rows(camera.intrinsics(), camera.extrinsics(), camera.distortion());
  } else {
    return rtf::detail::pinhole_rows(camera.intrinsics(), camera.extrinsics());
  }
}

// Every kernel this build has and this CPU runs: the dispatched AVX and AVX-512 ones too.
inline std::vector<rtf::detail::simd::Isa> runnable_isas() {
  using rtf::detail::simd::Isa;
  std::vector<Isa> isas;
  for (Isa isa : {Isa::scalar, Isa::sse2, Isa::avx, Isa::avx512}) {
    if (rtf::detail::simd::runnable(isa)) isas.push_back(isa);
  }
  return isas;
}

}  // namespace kernel_scenes
