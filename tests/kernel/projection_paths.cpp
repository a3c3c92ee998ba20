// Tests for rtf/camera/detail/project_kernel.hpp, built once per instruction set (see
// tests/kernel/CMakeLists.txt): every path of the batched projection (vector tiles,
// padded prologue/tail tiles, streaming stores, the OpenMP split, both layouts, the public
// Camera overloads) gives exactly the bits of the one-point reference, and the reference
// is within its rounding bound of an independent long-double K (R X + t).
#include <rtf/camera/batched.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#endif

#include "catch.hpp"
#include "kernel_scenes.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using namespace kernel_scenes;

namespace {

using rtf::detail::never;
using rtf::detail::ProjectionPolicy;

// The single-point answer for every point of a scene, which every path must reproduce.
template <class S>
struct Reference {
  std::vector<S> u, v;
  std::size_t valid = 0;
};
template <class S, class Model>
Reference<S> single_point_reference(const rtf::Camera<Camera, World, Model>& camera, const Scene<S>& s) {
  Reference<S> r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const rtf::Pixel<S> px = camera.project(rtf::Point<World, S>(s.x[i], s.y[i], s.z[i]));
    r.u.push_back(px.u());
    r.v.push_back(px.v());
    r.valid += px.is_valid() ? std::size_t{1} : std::size_t{0};
  }
  return r;
}

// Runs one layout under one policy with outputs starting `offset` scalars past a cache
// line (so that the streaming prologue meets every misalignment) and v a further
// `v_shift` scalars along (so that u and v are aligned differently, as two std::vectors
// usually are), v at u's offset in a 4 KiB page or half a page away (two large std::vectors
// are at the same offset: the kernel then streams v later), and compares every pixel with
// the reference bits.
template <class Rows, class S>
void check_paths(const Rows& rows, const Scene<S>& s, const Reference<S>& reference, const ProjectionPolicy& policy,
                 std::size_t offset, std::size_t v_shift, bool v_half_a_page_away) {
  const std::size_t n = s.size();
  const std::vector<S>& ru = reference.u;
  const std::vector<S>& rv = reference.v;
  const std::size_t reference_valid = reference.valid;

  std::vector<S> xyz(3 * n + 3 * offset);
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * (offset + i)] = s.x[i];
    xyz[3 * (offset + i) + 1] = s.y[i];
    xyz[3 * (offset + i) + 2] = s.z[i];
  }
  // u at a cache line + offset, v at u's offset in a later page (or half a page on) +
  // v_shift, -7 around both.
  constexpr std::size_t line = 64 / sizeof(S), page = rtf::detail::page_bytes / sizeof(S);
  const std::size_t stride =
      (n + offset + v_shift + 2 * line + page - 1) / page * page + (v_half_a_page_away ? page / 2 : 0);
  std::vector<S> outputs(2 * stride + 2 * line, S(-7));
  const std::size_t to_line = rtf::detail::points_until_aligned(outputs.data(), 1, 64);
  REQUIRE(to_line != never);
  S* const u = outputs.data() + to_line + offset;
  S* const v = outputs.data() + to_line + stride + offset + v_shift;
  REQUIRE(rtf::detail::near_in_page(u, v) == !v_half_a_page_away);
  std::vector<S> uv(2 * (n + offset) + 1, S(-7));
  const std::size_t soa_valid = rtf::detail::project_soa(rows, s.x.data(), s.y.data(), s.z.data(), n, u, v, policy);
  const std::size_t interleaved_valid =
      rtf::detail::project_interleaved(rows, xyz.data() + 3 * offset, n, uv.data() + 2 * offset, policy);

  CAPTURE(n, offset, v_shift, v_half_a_page_away, policy.stream_above_bytes, policy.parallel_above_points,
          policy.streamed_regions, static_cast<int>(policy.isa));
  CHECK(soa_valid == reference_valid);
  CHECK(interleaved_valid == reference_valid);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = same(u[i], ru[i]) && same(v[i], rv[i]) && same(uv[2 * (offset + i)], ru[i]) &&
                    same(uv[2 * (offset + i) + 1], rv[i]);
    if (!ok) {
      CAPTURE(i, u[i], ru[i], v[i], rv[i], uv[2 * (offset + i)], uv[2 * (offset + i) + 1]);
      CHECK(ok);
    }
    mismatches += ok ? 0 : 1;
  }
  CHECK(mismatches == 0);
  // Nothing written outside u[0, n), v[0, n) and uv[2 offset, 2 (offset + n)).
  std::size_t written_outside = 0;
  for (const S* p = outputs.data(); p != outputs.data() + outputs.size(); ++p) {
    const bool inside = (p >= u && p < u + n) || (p >= v && p < v + n);
    if (!inside && *p != S(-7)) ++written_outside;
  }
  CHECK(written_outside == 0);
  for (std::size_t i = 0; i < 2 * offset; ++i) CHECK(uv[i] == S(-7));
  CHECK(uv[2 * (offset + n)] == S(-7));
}

// Around the pinhole's tiles of 16 points and the lens cameras' of 32 (project_kernel.hpp).
const std::size_t projection_sizes[] = {0,  1,  2,  3,  5,  7,  8,   15,  16,   17,  31,
                                        32, 33, 47, 63, 64, 65, 100, 129, 1021, 4099};

}  // namespace

// Output misalignments (offset past a cache line, v's further shift, v half a page from u's
// offset in a page or not): every one for the pinhole camera and for the radial-tangential
// lens, two for each other lens. The stores (prologue, streaming, tails) are one walk for
// every camera with a lens whatever its model computes per lane (in tiles of 32 points; the
// pinhole's of 16), so the radial-tangential lens tests each misalignment of that walk once
// and every other lens needs only an aligned and a misaligned pair to show its lanes reach
// every store. Half a page away matters only where u and v are aligned alike (v_shift 0): v is
// then streamed as the tiles write it, not later.
struct Misalignment {
  std::size_t offset, v_shift;
  bool v_half_a_page_away;
};
std::vector<Misalignment> every_misalignment() {
  std::vector<Misalignment> all;
  for (std::size_t offset : {0u, 1u, 2u, 3u, 5u}) {
    for (std::size_t v_shift : {0u, 1u, 6u, 13u}) all.push_back({offset, v_shift, false});
    all.push_back({offset, 0, true});
  }
  return all;
}
const std::vector<Misalignment> lens_misalignments = {{0, 0, false}, {3, 13, false}};

// Every path of every kernel this CPU runs, for the camera `make_camera` makes of a scene's,
// with the outputs at each of `misalignments`.
template <class S, class MakeCamera>
void check_every_path(Random& random, MakeCamera make_camera, const std::vector<Misalignment>& misalignments) {
  for (const rtf::detail::simd::Isa isa : runnable_isas()) {
    INFO("kernel: " << rtf::detail::simd::isa_name(isa));
    const ProjectionPolicy policies[] = {
        {never, never, isa},  // normal stores, one thread
        {0, never, isa},      // streaming stores from the first point, the CPU's default regions
        {0, never, isa, 1},   // streamed in one region, whichever the CPU's default
        {0, never, isa, 3},   // three: whole tiles left after the regions
        {never, 0, isa},      // split across threads (one thread where OpenMP is off)
        {0, 0, isa, 4},       // both, four regions
    };
    for (std::size_t n : projection_sizes) {
      const Scene<S> s = random_scene<S>(n, random);
      const auto camera = make_camera(s.camera);
      const Reference<S> reference = single_point_reference(camera, s);
      for (const ProjectionPolicy& policy : policies) {
        for (const Misalignment& m : misalignments)
          check_paths(rows_of(camera), s, reference, policy, m.offset, m.v_shift, m.v_half_a_page_away);
      }
    }
  }
}

// check_every_path for a scene's camera with a random lens of model Lens.
template <class Lens, class S = typename Lens::scalar_type>
void check_every_lens_path(Random& random, const std::vector<Misalignment>& misalignments = lens_misalignments) {
  check_every_path<S>(
      random, [&](const rtf::Camera<Camera, World, S>& c) { return with_lens<Lens>(c, random); }, misalignments);
}

TEMPLATE_TEST_CASE("every projection path gives the reference's bits", "", float, double) {
  Random random(11);
  check_every_path<TestType>(
      random, [](const rtf::Camera<Camera, World, TestType>& c) { return c; }, every_misalignment());
}

TEMPLATE_TEST_CASE("every projection path through a radial-tangential lens gives the single-point bits", "", float,
                   double) {
  Random random(13);
  check_every_lens_path<rtf::RadialTangential<TestType>>(random, every_misalignment());
}

TEMPLATE_TEST_CASE("every projection path through a rational thin-prism lens gives the single-point bits", "", float,
                   double) {
  Random random(16);
  check_every_lens_path<rtf::RationalThinPrism<TestType>>(random);
}

TEMPLATE_TEST_CASE("every projection path through a wide-angle lens gives the single-point bits", "", float, double) {
  Random random(17);
  check_every_lens_path<rtf::Unified<TestType>>(random);
  check_every_lens_path<rtf::ExtendedUnified<TestType>>(random);
  check_every_lens_path<rtf::DoubleSphere<TestType>>(random);
  check_every_lens_path<rtf::FieldOfView<TestType>>(random);
}

TEMPLATE_TEST_CASE("every projection path through a fisheye lens gives the single-point bits", "", float, double) {
  Random random(14);
  check_every_lens_path<rtf::Fisheye<TestType>>(random);
}

TEST_CASE("a streamed batch is walked in the policy's regions, by default four but one for a lens on AMD") {
  using rtf::detail::regions_to_stream;
  using Pinhole = rtf::detail::PinholeRows<double>;
  using Lens = rtf::detail::LensRows<double, rtf::RadialTangential<double>>;
  constexpr std::size_t four = rtf::detail::max_streamed_regions;
  static_assert(four == 4);
  const ProjectionPolicy by_default{1024, never};
  // Below the threshold (1024 bytes: 64 pixels of doubles) nothing is streamed.
  CHECK(regions_to_stream<Pinhole, double>(by_default, 63) == 0);
  CHECK(regions_to_stream<Lens, double>(by_default, 63) == 0);
  CHECK(regions_to_stream<Pinhole, float>(by_default, 127) == 0);
  CHECK(regions_to_stream<Pinhole, float>(by_default, 128) == four);
  CHECK(regions_to_stream<Pinhole, double>(by_default, 64) == four);
  CHECK(regions_to_stream<Lens, double>(by_default, 64) == (rtf::detail::simd::amd_cpu() ? 1 : four));
  // A count the policy names is taken as it is, up to the most.
  for (std::size_t count : {1u, 2u, 3u, 4u}) {
    const ProjectionPolicy policy{1024, never, rtf::detail::simd::best_isa(), count};
    CHECK(regions_to_stream<Pinhole, double>(policy, 1000) == count);
    CHECK(regions_to_stream<Lens, double>(policy, 1000) == count);
  }
  const ProjectionPolicy too_many{1024, never, rtf::detail::simd::best_isa(), 9};
  CHECK(regions_to_stream<Lens, double>(too_many, 1000) == four);
#if defined(__x86_64__) && !defined(RTF_DISABLE_SIMD) && (defined(__GNUC__) || defined(__clang__))
  // The maker, read independently of __builtin_cpu_is: CPUID leaf 0's vendor string.
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  REQUIRE(__get_cpuid(0, &eax, &ebx, &ecx, &edx) == 1);
  char vendor[13] = {};
  std::memcpy(vendor, &ebx, 4);
  std::memcpy(vendor + 4, &edx, 4);
  std::memcpy(vendor + 8, &ecx, 4);
  CAPTURE(vendor);
  CHECK(rtf::detail::simd::amd_cpu() == (std::string(vendor) == "AuthenticAMD"));
#endif
}

TEST_CASE("the widest kernel the CPU runs is the default, and the portable one is always there") {
  using rtf::detail::simd::Isa;
  const std::vector<Isa> isas = runnable_isas();
  REQUIRE(!isas.empty());
  CHECK(isas.front() == Isa::scalar);
  CHECK(rtf::detail::simd::best_isa() == (isas.size() == 1 ? Isa::scalar : isas.back()));
  CHECK(rtf::detail::default_projection_policy().isa == rtf::detail::simd::best_isa());
#if defined(__x86_64__) && !defined(RTF_DISABLE_SIMD)
  CHECK(rtf::detail::simd::runnable(Isa::sse2));
#endif
}

TEMPLATE_TEST_CASE("the public batched overloads are the kernel with the default policy", "", float, double) {
  Random random(12);
  for (std::size_t n : {std::size_t(0), std::size_t(37), std::size_t(1000)}) {
    const Scene<TestType> s = random_scene<TestType>(n, random);
    // The pinhole camera and the same camera with a lens, in turn.
    const auto check = [&](const auto& camera) {
      std::vector<TestType> u(n), v(n), uv(2 * n), ku(n), kv(n);
      const std::size_t valid = camera.project(s.x.data(), s.y.data(), s.z.data(), n, u.data(), v.data());
      const std::size_t expected = rtf::detail::project_soa(rows_of(camera), s.x.data(), s.y.data(), s.z.data(), n,
                                                            ku.data(), kv.data(), {never, never});
      CHECK(valid == expected);
      Eigen::Matrix<TestType, 3, Eigen::Dynamic> cloud(3, static_cast<Eigen::Index>(n));
      for (std::size_t i = 0; i < n; ++i) cloud.col(static_cast<Eigen::Index>(i)) << s.x[i], s.y[i], s.z[i];
      CHECK(camera.project(cloud.data(), n, uv.data()) == expected);
      const rtf::Pixels<TestType> pixels = camera.project(rtf::Points<World, TestType>(cloud));
      for (std::size_t i = 0; i < n; ++i) {
        CAPTURE(n, i);
        CHECK(same(u[i], ku[i]));
        CHECK(same(v[i], kv[i]));
        CHECK(same(uv[2 * i], ku[i]));
        CHECK(same(uv[2 * i + 1], kv[i]));
        CHECK(same(pixels[i].u(), ku[i]));
        CHECK(same(pixels[i].v(), kv[i]));
      }
    };
    check(s.camera);
    check(with_lens<rtf::RadialTangential<TestType>>(s.camera, random));
    check(with_lens<rtf::RationalThinPrism<TestType>>(s.camera, random));
    check(with_lens<rtf::DoubleSphere<TestType>>(s.camera, random));
    check(with_lens<rtf::FieldOfView<TestType>>(s.camera, random));
    check(with_lens<rtf::Fisheye<TestType>>(s.camera, random));
  }
}

TEMPLATE_TEST_CASE("the reference is within its rounding bound of K (R X + t) in long double", "", float, double) {
  using S = TestType;
  Random random(13);
  const S epsilon = std::numeric_limits<S>::epsilon();
  for (int trial = 0; trial < 20; ++trial) {
    const Scene<S> s = random_scene<S>(500, random);
    const rtf::detail::PinholeRows<S> rows = rows_of(s.camera);
    // Independent: the camera's own K, R, t (not P), applied in long double.
    const Eigen::Matrix<long double, 3, 3> k = s.camera.intrinsics().matrix().template cast<long double>();
    const Eigen::Matrix<long double, 3, 3> r = s.camera.extrinsics().rotation().matrix().template cast<long double>();
    const Eigen::Matrix<long double, 3, 1> t = s.camera.extrinsics().translation().eigen().template cast<long double>();
    for (std::size_t i = 0; i < s.size(); ++i) {
      S u, v;
      const bool ok = rtf::detail::project_point(rows, s.x[i], s.y[i], s.z[i], u, v);
      const Eigen::Matrix<long double, 3, 1> X(s.x[i], s.y[i], s.z[i]);
      const Eigen::Matrix<long double, 3, 1> q = k * (r * X + t);
      CAPTURE(trial, i, static_cast<int>(s.kind[i]), s.x[i], s.y[i], s.z[i], u, v);
      switch (s.kind[i]) {
        case Awkward::on_plane:  // z is the rounding noise of a zero: NaN, or any pixel
          if (!ok) CHECK((std::isnan(u) && std::isnan(v)));
          continue;
        case Awkward::nan:
        case Awkward::inf:
        case Awkward::behind:
          CHECK_FALSE(ok);
          CHECK(std::isnan(u));
          CHECK(std::isnan(v));
          continue;
        case Awkward::huge:  // R X + t overflows or not, but never a wrong finite pixel
          if (!ok) {
            CHECK(std::isnan(u));
            CHECK(std::isnan(v));
            continue;
          }
          break;
        default:
          break;
      }
      if (s.kind[i] == Awkward::denormal && !(q.z() > 0)) {  // a point at the world origin, behind
        CHECK_FALSE(ok);
        continue;
      }
      REQUIRE(ok);
      // Rounding bound: the rows of K0 [R | t] are rounded (fx r0 + skew r1, fy r1), then
      // three fused or unfused multiply-adds per row, one reciprocal, one multiply-add with
      // the principal point. Each error is a few eps of the magnitudes involved; 16 eps of
      // |K| (|R| |X| + |t|) / w covers them with margin.
      const Eigen::Matrix<long double, 3, 1> abs_x(std::fabs(X.x()), std::fabs(X.y()), std::fabs(X.z()));
      const Eigen::Matrix<long double, 3, 1> scale = k.cwiseAbs() * (r.cwiseAbs() * abs_x + t.cwiseAbs());
      const long double w = q.z();
      const long double exact_u = q.x() / w, exact_v = q.y() / w;
      const long double bound_u = 16 * epsilon * (scale.x() + std::fabs(exact_u) * scale.z()) / w;
      const long double bound_v = 16 * epsilon * (scale.y() + std::fabs(exact_v) * scale.z()) / w;
      CHECK(std::fabs(u - exact_u) <= bound_u);
      CHECK(std::fabs(v - exact_v) <= bound_v);
    }
  }
}

TEMPLATE_TEST_CASE("points behind the camera, on its plane, NaN or Inf give NaN pixels and are not counted", "", float,
                   double) {
  using S = TestType;
  const rtf::Camera<Camera, World, S> camera(rtf::Intrinsics<S>(S(500), S(500), S(320), S(240)),
                                             rtf::Transform<Camera, World>::identity().template cast<S>());
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  // 19 points: not a multiple of any vector width, so the padded tail is exercised too.
  const std::vector<S> x = {0, 1, 0, 0, nan, 0, inf, 1, 0, 2, -1, 0, 0, 0, 1, 0, 0, 3, 0};
  const std::vector<S> y = {0, 1, 0, 0, 0, nan, 0, 1, 0, 2, -1, 0, inf, 0, 1, 0, 0, 3, 0};
  const std::vector<S> z = {1, 2, -1, 0, 1, 1, 1, -S(0.5), nan, 4, 2, -inf, 1, inf, 1, S(-0.0), 5, 6, 1};
  std::vector<S> u(19), v(19);
  const std::size_t valid = camera.project(x.data(), y.data(), z.data(), 19, u.data(), v.data());
  // (0, 0, +inf): z^c = inf, so 1 / z^c = 0 and the pixel (cx, cy) would be of no finite point.
  const bool expected[19] = {true, true,  false, false, false, false, false, false, false, true,
                             true, false, false, false, true,  false, true,  true,  true};
  std::size_t count = 0;
  for (std::size_t i = 0; i < 19; ++i) {
    CAPTURE(i);
    CHECK(std::isfinite(u[i]) == expected[i]);
    CHECK(std::isfinite(v[i]) == expected[i]);
    if (!expected[i]) CHECK((std::isnan(u[i]) && std::isnan(v[i])));
    count += expected[i];
  }
  CHECK(valid == count);
  CHECK(u[0] == S(320));
  CHECK(v[0] == S(240));
  CHECK(u[9] == S(320 + 250));
}

TEMPLATE_TEST_CASE("denormal coordinates project like the reference", "", float, double) {
  using S = TestType;
  const rtf::Camera<Camera, World, S> camera(rtf::Intrinsics<S>(S(500), S(500), S(320), S(240)),
                                             rtf::Transform<Camera, World>::identity().template cast<S>());
  const S tiny = std::numeric_limits<S>::denorm_min();
  const std::size_t n = 37;
  std::vector<S> x(n), y(n), z(n, S(1)), u(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = tiny * S(static_cast<int>(i) - 18);
    y[i] = std::numeric_limits<S>::min() / S(1 << (i % 20));  // min normal down into the denormals
  }
  const std::size_t valid = camera.project(x.data(), y.data(), z.data(), n, u.data(), v.data());
  CHECK(valid == n);
  const rtf::detail::PinholeRows<S> rows = rows_of(camera);
  for (std::size_t i = 0; i < n; ++i) {
    S ru, rv;
    rtf::detail::project_point(rows, x[i], y[i], z[i], ru, rv);
    CHECK(same(u[i], ru));
    CHECK(same(v[i], rv));
    // 500 * denormal + 320 rounds to 320 in both scalars.
    CHECK(u[i] == S(320));
    CHECK(v[i] == S(240));
  }
}

TEMPLATE_TEST_CASE("a pixel with one coordinate that overflows is not a pixel, on every path", "", float, double) {
  using S = TestType;
  // K0 [R | t] = [I | 0], principal point 0: u = x / z and v = y / z, which can be made to overflow
  // one at a time, with finite inputs and z > 0.
  const rtf::detail::PinholeRows<S> rows{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, 0, 0};
  const S big = std::numeric_limits<S>::max() / 2, tiny = std::numeric_limits<S>::denorm_min();
  struct Case {
    S x, y, z;
  };
  const Case cases[] = {
      {1, 2, 4},           // a pixel
      {big, 1, S(1e-3)},   // u overflows to +inf, v = 1000
      {1, big, S(1e-3)},   // v overflows
      {-big, 1, S(1e-3)},  // u overflows to -inf
      {1, -big, S(1e-3)},  // v overflows to -inf
      {1, 1, tiny},        // 1 / w overflows: both
      {big, 0, 1},         // large but finite: a pixel
      {1, 1, 0},           // on the camera plane
      {1, 1, S(-0.0)},     // on the camera plane, negative zero
      {1, 1, -1},          // behind
      {std::numeric_limits<S>::quiet_NaN(), 1, 1},
  };
  constexpr std::size_t kinds = sizeof(cases) / sizeof(cases[0]);
  const std::size_t n = 67;  // every kind in every lane position of every vector width
  std::vector<S> x(n), y(n), z(n);
  std::size_t expected_valid = 0;
  std::vector<bool> expected(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Case& c = cases[(i * 5) % kinds];
    x[i] = c.x, y[i] = c.y, z[i] = c.z;
    // Independently: w > 0 and both exact quotients within the scalar's range.
    const long double lx = c.x, ly = c.y, lz = c.z, max = std::numeric_limits<S>::max();
    expected[i] = std::isfinite(lx) && lz > 0 && std::fabs(lx / lz) <= max && std::fabs(ly / lz) <= max;
    expected_valid += expected[i];
  }
  for (const rtf::detail::simd::Isa isa : runnable_isas()) {
    INFO("kernel: " << rtf::detail::simd::isa_name(isa));
    const ProjectionPolicy policies[] = {{never, never, isa}, {0, never, isa}, {never, 0, isa}, {0, 0, isa}};
    for (const ProjectionPolicy& policy : policies) {
      std::vector<S> u(n), v(n), uv(2 * n), xyz(3 * n);
      for (std::size_t i = 0; i < n; ++i) xyz[3 * i] = x[i], xyz[3 * i + 1] = y[i], xyz[3 * i + 2] = z[i];
      CHECK(rtf::detail::project_soa(rows, x.data(), y.data(), z.data(), n, u.data(), v.data(), policy) ==
            expected_valid);
      CHECK(rtf::detail::project_interleaved(rows, xyz.data(), n, uv.data(), policy) == expected_valid);
      for (std::size_t i = 0; i < n; ++i) {
        CAPTURE(i, x[i], y[i], z[i], u[i], v[i], policy.stream_above_bytes, policy.parallel_above_points);
        CHECK(std::isfinite(u[i]) == expected[i]);
        CHECK(std::isfinite(v[i]) == expected[i]);
        CHECK(same(uv[2 * i], u[i]));
        CHECK(same(uv[2 * i + 1], v[i]));
        if (expected[i]) {
          CHECK(u[i] == x[i] * (S(1) / z[i]));
          CHECK(v[i] == y[i] * (S(1) / z[i]));
        } else {
          CHECK((std::isnan(u[i]) && std::isnan(v[i])));
        }
      }
    }
  }
}

TEST_CASE("batched projection through a lens agrees with cv2.projectPoints on every kernel") {
  // tests/data/camera_distortion.csv (tests/data/generate_camera.py): 20 radial-tangential and
  // 20 fisheye cameras with 25 points each, and OpenCV's pixels for them (cv2.projectPoints,
  // cv2.fisheye.projectPoints).
  struct Batch {
    std::vector<double> fields;  // the camera's columns of its first row
    std::vector<double> x, y, z, u, v;
  };
  std::map<std::string, Batch> batches;
  for (const auto& row : read_csv("camera_distortion.csv")) {
    std::vector<double> f;
    for (std::size_t i = 1; i < row.size(); ++i) f.push_back(std::stod(row[i]));
    Batch& b = batches[row[0]];
    if (b.fields.empty()) b.fields = f;
    b.x.push_back(f[17]);
    b.y.push_back(f[18]);
    b.z.push_back(f[19]);
    b.u.push_back(f[20]);
    b.v.push_back(f[21]);
  }
  REQUIRE(batches.size() == 40);
  const auto check = [](const std::string& name, const auto& camera, const Batch& b) {
    const std::size_t n = b.x.size();
    for (const rtf::detail::simd::Isa isa : runnable_isas()) {
      CAPTURE(name, rtf::detail::simd::isa_name(isa));
      std::vector<double> u(n), v(n);
      CHECK(rtf::detail::project_soa(rows_of(camera), b.x.data(), b.y.data(), b.z.data(), n, u.data(), v.data(),
                                     {never, never, isa}) == n);
      for (std::size_t i = 0; i < n; ++i) {
        CHECK(std::abs(u[i] - b.u[i]) < 1e-9);
        CHECK(std::abs(v[i] - b.v[i]) < 1e-9);
      }
    }
  };
  int fisheye = 0;
  for (const auto& [name, b] : batches) {
    const std::vector<double>& f = b.fields;
    const rtf::Intrinsics<double> k(f[1], f[2], f[3], f[4], f[5]);
    const rtf::Transform<Camera, World> extrinsics(
        rtf::Rotation<Camera, World>::from_rotation_vector(Eigen::Vector3d(f[11], f[12], f[13])),
        rtf::Vector<Camera>(f[14], f[15], f[16]));
    if (f[0] == 1.0) {
      check(name, rtf::Camera<Camera, World, rtf::Fisheye<double>>(k, extrinsics, {f[6], f[7], f[8], f[9]}), b);
      ++fisheye;
    } else {
      check(name,
            rtf::Camera<Camera, World, rtf::RadialTangential<double>>(k, extrinsics, {f[6], f[7], f[8], f[9], f[10]}),
            b);
    }
  }
  CHECK(fisheye == 20);
}
