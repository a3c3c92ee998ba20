// One answer from every projection call: Camera::project of one point, try_project,
// project_with_jacobians and the three batched calls (Points, interleaved, structure of
// arrays) give the same bits and the same validity for every point of an adversarial set
// (NaN, Inf, +-0, subnormal, huge, camera-frame z within 1e-300 of zero, ordinary), for each
// lens model, in float and in double, in cache and on the streaming path.
#include <rtf/camera/batched.hpp>
#include <rtf/camera/camera.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

template <class S>
bool same_bits(S a, S b) {
  return std::memcmp(&a, &b, sizeof(S)) == 0;
}
template <class S>
bool same_pixel(const rtf::Pixel<S>& a, const rtf::Pixel<S>& b) {
  return same_bits(a.u(), b.u()) && same_bits(a.v(), b.v());
}

// Every value an adversary would try for one coordinate.
template <class S>
std::vector<S> adversarial_values() {
  using limits = std::numeric_limits<S>;
  std::vector<S> values = {S(0),
                           -S(0),
                           S(1),
                           S(-1),
                           S(2.5),
                           S(-0.3),
                           S(7),
                           limits::quiet_NaN(),
                           -limits::quiet_NaN(),
                           limits::infinity(),
                           -limits::infinity(),
                           limits::denorm_min(),
                           -limits::denorm_min(),
                           limits::min() / S(8),  // subnormal
                           limits::min(),
                           limits::max(),
                           -limits::max(),
                           limits::max() / S(4),
                           S(1e30),
                           S(-1e30)};
  if constexpr (sizeof(S) == 8) {
    // Within (-1e-300, 1e-300) of the camera plane, and huge.
    for (const double v : {1e-300, -1e-300, 1e-310, -1e-310, 4e-320, 1e300, -1e300, 1e154}) values.push_back(S(v));
  } else {
    for (const float v : {1e-38f, -1e-38f, 1e-42f, 1e-20f, -1e-20f, 1e38f, -1e38f, 1e19f}) values.push_back(S(v));
  }
  return values;
}

// Every (x, y, z) of adversarial values, then points at ordinary positions and at tiny
// camera depths seen through `camera` (world points C + R^T (a, b, depth)).
template <class Cam>
std::vector<Eigen::Matrix<typename Cam::scalar_type, 3, 1>> adversarial_points(const Cam& camera) {
  using S = typename Cam::scalar_type;
  const std::vector<S> values = adversarial_values<S>();
  std::vector<Eigen::Matrix<S, 3, 1>> points;
  for (const S x : values)
    for (const S y : values)
      for (const S z : values) points.emplace_back(x, y, z);
  const auto pose = camera.pose().template cast<double>();
  Random random(29);
  for (int i = 0; i < 2000; ++i) {
    const double depth = i % 4 == 0   ? random.uniform(0.1, 30)
                         : i % 4 == 1 ? random.uniform(-1e-300, 1e-300)
                         : i % 4 == 2 ? random.uniform(-1e-6, 1e-6)
                                      : 0.0;
    const rtf::Point<typename Cam::world_frame> p =
        pose * rtf::Point<typename Cam::camera_frame>(random.uniform(-3, 3), random.uniform(-3, 3), depth);
    points.push_back(p.eigen().template cast<S>());
  }
  return points;
}

// Runs every public projection call on `points` and requires the single-point bits from
// each. `copies` repeats the set so that the batched calls also take their streaming path.
template <class Cam>
void check_every_call(const Cam& camera, std::size_t copies) {
  using S = typename Cam::scalar_type;
  using W = typename Cam::world_frame;
  const std::vector<Eigen::Matrix<S, 3, 1>> set = adversarial_points(camera);
  const std::size_t n = set.size() * copies;
  std::vector<S> xyz(3 * n), x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = set[i % set.size()];
    x[i] = xyz[3 * i] = p.x();
    y[i] = xyz[3 * i + 1] = p.y();
    z[i] = xyz[3 * i + 2] = p.z();
  }
  Eigen::Matrix<S, 3, Eigen::Dynamic> matrix(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) matrix.col(static_cast<Eigen::Index>(i)) = set[i % set.size()];

  std::vector<S> uv(2 * n), u(n), v(n);
  const std::size_t interleaved_valid = camera.project(xyz.data(), n, uv.data());
  const std::size_t soa_valid = camera.project(x.data(), y.data(), z.data(), n, u.data(), v.data());
  const rtf::Pixels<S> pixels = camera.project(rtf::Points<W, S>(matrix));
  REQUIRE(pixels.size() == n);

  // The single-point calls once per distinct point; the copies share their answers.
  std::vector<rtf::Pixel<S>> singles;
  std::size_t distinct_valid = 0, mismatches = 0, infinite = 0;
  for (const auto& q : set) {
    const rtf::Point<W, S> p(q.x(), q.y(), q.z());
    const rtf::Pixel<S> single = camera.project(p);
    const bool ok = single.is_valid();
    distinct_valid += ok ? 1 : 0;
    const std::optional<rtf::Pixel<S>> tried = camera.try_project(p);
    const auto with_jacobians = camera.project_with_jacobians(p);
    const bool agree = tried.has_value() == ok && (!ok || same_pixel(single, *tried)) &&
                       same_pixel(single, with_jacobians.pixel) &&
                       (ok || same_pixel(single, rtf::Pixel<S>::invalid()));  // every invalid pixel has the same bits
    // A pixel is finite or (NaN, NaN): Inf never leaves a projection.
    const bool no_inf = !std::isinf(single.u()) && !std::isinf(single.v()) && (ok || std::isnan(single.u()));
    if (!agree || !no_inf) {
      CAPTURE(q.x(), q.y(), q.z(), single.u(), single.v(), with_jacobians.pixel.u());
      CHECK(agree);
      CHECK(no_inf);
    }
    mismatches += agree ? 0 : 1;
    infinite += no_inf ? 0 : 1;
    singles.push_back(single);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const rtf::Pixel<S>& single = singles[i % set.size()];
    const bool agree = same_pixel(single, pixels[i]) && same_pixel(single, rtf::Pixel<S>(uv[2 * i], uv[2 * i + 1])) &&
                       same_pixel(single, rtf::Pixel<S>(u[i], v[i]));
    if (!agree) {
      CAPTURE(i, x[i], y[i], z[i], single.u(), single.v(), uv[2 * i], uv[2 * i + 1], u[i], v[i], pixels[i].u());
      CHECK(agree);
    }
    mismatches += agree ? 0 : 1;
  }
  const std::size_t valid = distinct_valid * copies;
  CHECK(mismatches == 0);
  CHECK(infinite == 0);
  CHECK(interleaved_valid == valid);
  CHECK(soa_valid == valid);
  // The set is adversarial, not degenerate: both outcomes occur.
  CHECK(valid > n / 20);
  CHECK(valid < n - n / 20);
}

template <class S>
rtf::Intrinsics<S> intrinsics() {
  return rtf::Intrinsics<S>(S(612.5), S(608.25), S(321.75), S(239.5), S(0.75));
}
template <class S>
rtf::Transform<Camera, World, S> rotated_extrinsics() {
  Random random(31);
  return rtf::Transform<Camera, World>(rtf::Rotation<Camera, World>(random.rotation()),
                                       rtf::Vector<Camera>(0.3, -0.2, 1.5))
      .template cast<S>();
}

}  // namespace

TEMPLATE_TEST_CASE("projection: every call gives the same bits and validity on an adversarial set, pinhole", "", float,
                   double) {
  using S = TestType;
  // The identity extrinsics make the camera-frame point the input itself, so the adversarial
  // values reach the division and K unchanged; the rotated one mixes them.
  check_every_call(rtf::Camera<Camera, World, S>(intrinsics<S>(), rtf::Transform<Camera, World, S>::identity()), 1);
  check_every_call(rtf::Camera<Camera, World, S>(intrinsics<S>(), rotated_extrinsics<S>()), 1);
  // Outputs of 1 MiB or more are streamed past the cache: the same bits there too.
  check_every_call(rtf::Camera<Camera, World, S>(intrinsics<S>(), rotated_extrinsics<S>()), sizeof(S) == 8 ? 10 : 18);
}

TEMPLATE_TEST_CASE("projection: every call gives the same bits and validity on an adversarial set, lens models", "",
                   float, double) {
  using S = TestType;
  const rtf::RadialTangential<S> radial{S(-0.28), S(0.07), S(1e-3), S(-2e-4), S(0.01)};
  const rtf::Fisheye<S> fisheye{S(0.05), S(-0.01), S(2e-3), S(-1e-4)};
  const rtf::RationalThinPrism<S> rational{S(-0.28), S(0.07), S(1e-3), S(-2e-4), S(0.01), S(0.1),
                                           S(-0.02), S(3e-3), S(1e-3), S(-2e-4), S(5e-4), S(1e-4)};
  for (const auto& extrinsics : {rtf::Transform<Camera, World, S>::identity(), rotated_extrinsics<S>()}) {
    check_every_call(rtf::Camera<Camera, World, rtf::RadialTangential<S>>(intrinsics<S>(), extrinsics, radial), 1);
    check_every_call(rtf::Camera<Camera, World, rtf::Fisheye<S>>(intrinsics<S>(), extrinsics, fisheye), 1);
    check_every_call(rtf::Camera<Camera, World, rtf::RationalThinPrism<S>>(intrinsics<S>(), extrinsics, rational), 1);
  }
}

TEMPLATE_TEST_CASE("projection: a point whose pixel overflows has none, in every call", "", float, double) {
  using S = TestType;
  // (max, 1, 30) through the identity: x / z = max / 30 is finite, fx x / z is not.
  const rtf::Camera<Camera, World, S> camera(rtf::Intrinsics<S>(S(500), S(500), S(320), S(240)),
                                             rtf::Transform<Camera, World, S>::identity());
  const rtf::Point<World, S> p(std::numeric_limits<S>::max(), S(1), S(30));
  CHECK_FALSE(camera.project(p).is_valid());
  CHECK_FALSE(camera.try_project(p).has_value());
  CHECK(std::isnan(camera.project_with_jacobians(p).pixel.u()));
  CHECK(std::isnan(camera.project_with_jacobians(p).J_pixel_pose(0, 0)));
  const S xyz[3] = {p.x(), p.y(), p.z()};
  S uv[2];
  CHECK(camera.project(xyz, 1, uv) == 0);
  CHECK((std::isnan(uv[0]) && std::isnan(uv[1])));
  // At infinite depth there is no point and no pixel, though x / z = 0 would give (cx, cy).
  CHECK_FALSE(camera.project(rtf::Point<World, S>(S(1), S(1), std::numeric_limits<S>::infinity())).is_valid());
  // A camera-frame z that overflows to +inf from finite inputs: the same.
  const rtf::Camera<Camera, World, S> shifted(
      rtf::Intrinsics<S>(S(500), S(500), S(320), S(240)),
      rtf::Transform<Camera, World, S>(rtf::Rotation<Camera, World, S>::identity(),
                                       rtf::Vector<Camera, S>(S(0), S(0), std::numeric_limits<S>::max())));
  const rtf::Point<World, S> far(S(1), S(1), std::numeric_limits<S>::max());
  CHECK_FALSE(shifted.project(far).is_valid());
  const S far_xyz[3] = {far.x(), far.y(), far.z()};
  CHECK(shifted.project(far_xyz, 1, uv) == 0);
}

// The pixel error of Camera::project against long double, in units of the ulp of 1000 px,
// over random cameras (skewed or not) and points in front of them, as its header states.
template <class S>
void check_accuracy(double mean_bound, double p999_bound) {
  Random random(37);
  std::vector<double> errors;
  const long double ulp = std::nextafter(S(1000), S(2000)) - S(1000);
  for (int c = 0; c < 100; ++c) {
    const rtf::Intrinsics<S> k(S(random.uniform(400, 1600)), S(random.uniform(400, 1600)), S(random.uniform(270, 370)),
                               S(random.uniform(190, 290)), c % 2 ? S(0) : S(random.uniform(-0.5, 0.5)));
    const rtf::Transform<Camera, World, S> extrinsics =
        rtf::Transform<Camera, World>(
            rtf::Rotation<Camera, World>(random.rotation()),
            rtf::Vector<Camera>(random.uniform(-1, 1), random.uniform(-1, 1), 5 + random.uniform(-1, 1)))
            .template cast<S>();
    const rtf::Camera<Camera, World, S> camera(k, extrinsics);
    // The reference: the camera's own (rounded) K, R and t, applied in long double.
    const Eigen::Matrix<long double, 3, 3> kl = k.matrix().template cast<long double>();
    const Eigen::Matrix<long double, 3, 3> rl = extrinsics.rotation().matrix().template cast<long double>();
    const Eigen::Matrix<long double, 3, 1> tl = extrinsics.translation().eigen().template cast<long double>();
    for (int i = 0; i < 1000; ++i) {
      const rtf::Point<World, S> p(S(random.uniform(-3, 3)), S(random.uniform(-3, 3)), S(random.uniform(-3, 3)));
      const Eigen::Matrix<long double, 3, 1> q = kl * (rl * p.eigen().template cast<long double>() + tl);
      const long double u = q.x() / q.z(), v = q.y() / q.z();
      if (!(q.z() > 0.1L) || std::fabs(u) > 2000 || std::fabs(v) > 2000) continue;
      const rtf::Pixel<S> px = camera.project(p);
      REQUIRE(px.is_valid());
      errors.push_back(double(std::max(std::fabs(px.u() - u), std::fabs(px.v() - v)) / ulp));
    }
  }
  std::sort(errors.begin(), errors.end());
  double sum = 0;
  for (const double e : errors) sum += e;
  const double mean = sum / double(errors.size());
  const double p999 = errors[errors.size() * 999 / 1000];
  CAPTURE(errors.size(), mean, p999, errors.back());
  CHECK(errors.size() > 50000);
  CHECK(mean <= mean_bound);
  CHECK(p999 <= p999_bound);
}

TEMPLATE_TEST_CASE("projection: pixel error against long double is what project_point.hpp states", "", float, double) {
  // On this test's cameras and points the formulation measures a mean of 0.62 ulp of 1000 px
  // with FMA and 0.71 without (99.9th percentile 6.1 and 7.1); the rows of P = K [R | t],
  // which the kernel used before, measure 0.76 and 0.84 (6.3 and 7.2): the mean bounds below
  // fail for them.
#if defined(RTF_SIMD_FMA)
  check_accuracy<TestType>(0.66, 6.6);
#else
  check_accuracy<TestType>(0.75, 7.5);
#endif
}

TEST_CASE("projection: the invalid pixel is the NaN with every bit set, in float and double") {
  const rtf::Pixel<double> d = rtf::Pixel<double>::invalid();
  const rtf::Pixel<float> f = rtf::Pixel<float>::invalid();
  std::uint64_t db;
  std::uint32_t fb;
  const double du = d.u();
  const float fu = f.u();
  std::memcpy(&db, &du, sizeof db);
  std::memcpy(&fb, &fu, sizeof fb);
  CHECK(db == ~std::uint64_t{0});
  CHECK(fb == ~std::uint32_t{0});
  CHECK_FALSE(d.is_valid());
  CHECK(std::isnan(d.v()));
}
