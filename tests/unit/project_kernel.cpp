// Tests for rtf/camera/detail/project_kernel.hpp through Camera's batched overloads: every
// layout agrees with the plain per-point evaluation of P within 2 ulp, for all sizes and
// the awkward inputs (behind the camera, NaN, Inf, denormals).
#include <rtf/camera/camera.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

// Distance in units in the last place between two finite values of the same sign class.
template <class S>
std::int64_t ulp_distance(S a, S b) {
  using I = std::conditional_t<sizeof(S) == 8, std::int64_t, std::int32_t>;
  I ia, ib;
  std::memcpy(&ia, &a, sizeof(S));
  std::memcpy(&ib, &b, sizeof(S));
  if (ia < 0) ia = std::numeric_limits<I>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<I>::min() - ib;
  return std::abs(static_cast<std::int64_t>(ia) - static_cast<std::int64_t>(ib));
}

// The simple reference: P applied to one point, one division, no tiles.
template <class S>
bool reference(const Eigen::Matrix<S, 3, 4>& p, S x, S y, S z, S& u, S& v) {
  const S a = p(0, 0) * x + p(0, 1) * y + p(0, 2) * z + p(0, 3);
  const S b = p(1, 0) * x + p(1, 1) * y + p(1, 2) * z + p(1, 3);
  const S w = p(2, 0) * x + p(2, 1) * y + p(2, 2) * z + p(2, 3);
  u = a / w;
  v = b / w;
  const bool ok = w > S(0) && std::isfinite(u) && std::isfinite(v);
  if (!ok) u = v = std::numeric_limits<S>::quiet_NaN();
  return ok;
}

template <class S>
void check_all_layouts(std::size_t n, Random& random) {
  const rtf::Camera<Camera, World, S> camera(
      rtf::Intrinsics<S>(S(random.uniform(300, 1500)), S(random.uniform(300, 1500)), S(320), S(240), S(1.5)),
      rtf::Transform<Camera, World>(rtf::Rotation<Camera, World>(random.rotation()), rtf::Vector<Camera>(random.vector(1.0)))
          .template cast<S>());
  std::vector<S> xyz(3 * n), x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const rtf::Point<Camera> pc(random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-2, 20));
    const Eigen::Vector3d pw = (camera.pose().template cast<double>() * pc).eigen();
    Eigen::Matrix<S, 3, 1> q = pw.cast<S>();
    switch (i % 11) {  // sprinkle the awkward inputs
      case 3: q.x() = std::numeric_limits<S>::quiet_NaN(); break;
      case 5: q.z() = std::numeric_limits<S>::infinity(); break;
      case 7: q *= std::numeric_limits<S>::denorm_min(); break;
      default: break;
    }
    xyz[3 * i] = x[i] = q.x();
    xyz[3 * i + 1] = y[i] = q.y();
    xyz[3 * i + 2] = z[i] = q.z();
  }
  std::vector<S> uv(2 * n, S(-1)), u(n, S(-1)), v(n, S(-1));
  const std::size_t valid_interleaved = camera.project(xyz.data(), n, uv.data());
  const std::size_t valid_soa = camera.project(x.data(), y.data(), z.data(), n, u.data(), v.data());
  const Eigen::Matrix<S, 3, 4> p = camera.projection_matrix();
  std::size_t valid_reference = 0;
  std::int64_t worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    S ru, rv;
    const bool ok = reference(p, x[i], y[i], z[i], ru, rv);
    valid_reference += ok;
    CAPTURE(n, i);
    REQUIRE(std::isfinite(uv[2 * i]) == ok);
    REQUIRE(std::isfinite(u[i]) == ok);
    if (ok) {
      worst = std::max({worst, ulp_distance(uv[2 * i], ru), ulp_distance(uv[2 * i + 1], rv), ulp_distance(u[i], ru),
                        ulp_distance(v[i], rv)});
    } else {
      CHECK(std::isnan(uv[2 * i]));
      CHECK(std::isnan(uv[2 * i + 1]));
      CHECK(std::isnan(u[i]));
      CHECK(std::isnan(v[i]));
    }
  }
  CHECK(valid_interleaved == valid_reference);
  CHECK(valid_soa == valid_reference);
  CHECK(worst <= 2);
}

}  // namespace

TEMPLATE_TEST_CASE("project_kernel: every layout agrees with the reference within 2 ulp", "", float, double) {
  Random random;
  for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(7), std::size_t(15),
                        std::size_t(16), std::size_t(17), std::size_t(31), std::size_t(33), std::size_t(1000),
                        std::size_t(1021)}) {
    check_all_layouts<TestType>(n, random);
  }
}

TEST_CASE("project_kernel: the Points overload uses the same kernel") {
  Random random;
  const rtf::Camera<Camera, World> camera(rtf::Intrinsics<double>(800, 800, 320, 240),
                                          rtf::Transform<Camera, World>(rtf::Rotation<Camera, World>(random.rotation()),
                                                                        rtf::Vector<Camera>(0, 0, 5)));
  const Eigen::Matrix3Xd cloud = Eigen::Matrix3Xd::Random(3, 37);
  const rtf::Pixels<double> pixels = camera.project(rtf::Points<World>(cloud));
  std::vector<double> uv(2 * 37);
  camera.project(cloud.data(), 37, uv.data());
  for (std::size_t i = 0; i < 37; ++i) {
    const bool same = (pixels[i].u() == uv[2 * i]) || (std::isnan(pixels[i].u()) && std::isnan(uv[2 * i]));
    CHECK(same);
  }
}
