// Tests for the batched projection with Jacobians (rtf/camera/detail/project_kernel.hpp's
// project_jacobians, Camera's batched project_with_jacobians), built once per instruction set
// with the other kernel tests: every path (each kernel this CPU runs, serial and split across
// threads, whole and partial vectors, planes and per-point blocks, any output left out) gives
// the single-point project_with_jacobians' bits, with and without a lens; and the Jacobians
// agree with OpenCV's (tests/data/camera_jacobians.csv).
#include <rtf/camera/batched.hpp>
#include <rtf/lie/so3.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "kernel_scenes.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using namespace kernel_scenes;

namespace {

using rtf::detail::never;
using rtf::detail::ProjectionPolicy;

// The sizes of the outputs per point, in JacobianOutputs' order after u and v.
constexpr std::size_t blocks[3] = {6, 12, 10};

// What the single-point project_with_jacobians gives, per point: u, v, then the three
// Jacobians row-major (6 + 12 + 10).
template <class S>
struct JacobianReference {
  std::vector<std::vector<S>> values;  // per point: 30 scalars
  std::size_t valid = 0;
};
template <class Cam>
auto single_point_jacobians(const Cam& camera, const Scene<typename Cam::scalar_type>& s) {
  using S = typename Cam::scalar_type;
  JacobianReference<S> r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto j = camera.project_with_jacobians(rtf::Point<World, S>(s.x[i], s.y[i], s.z[i]));
    std::vector<S> v{j.pixel.u(), j.pixel.v()};
    for (int e = 0; e < 6; ++e) v.push_back(j.J_pixel_point.matrix()(e / 3, e % 3));
    for (int e = 0; e < 12; ++e) v.push_back(j.J_pixel_pose.matrix()(e / 6, e % 6));
    for (int e = 0; e < 10; ++e) v.push_back(j.J_pixel_intrinsics(e / 5, e % 5));
    r.values.push_back(v);
    r.valid += j.pixel.is_valid() ? std::size_t{1} : std::size_t{0};
  }
  return r;
}

// One layout under one policy, with the outputs in `wanted` (bit k: u and v, J_point, J_pose,
// J_intrinsics) given and the others null; every output surrounded by -7 that must survive.
template <class S, class Lens>
void check_layout(const rtf::detail::JacobianRows<S, Lens>& rows, const Scene<S>& s,
                  const JacobianReference<S>& reference, const ProjectionPolicy& policy, bool planes, unsigned wanted) {
  const std::size_t n = s.size();
  const std::size_t guard = 5;
  // Each output: guard, the values, guard.
  std::vector<S> pixels(2 * n + 2 * guard, S(-7));
  std::vector<std::vector<S>> jacobians;
  for (std::size_t b : blocks) jacobians.emplace_back(b * n + 2 * guard, S(-7));
  const auto given = [&](unsigned bit, std::vector<S>& out) {
    return (wanted >> bit) & 1u ? out.data() + guard : nullptr;
  };
  std::vector<S> xyz;
  for (std::size_t i = 0; i < n; ++i) xyz.insert(xyz.end(), {s.x[i], s.y[i], s.z[i]});
  S* const uv = given(0, pixels);
  const rtf::detail::JacobianOutputs<S> out{uv,
                                            uv == nullptr ? nullptr
                                            : planes      ? uv + n
                                                          : uv + 1,
                                            given(1, jacobians[0]),
                                            given(2, jacobians[1]),
                                            given(3, jacobians[2]),
                                            planes ? n : 0};
  const std::size_t valid =
      planes ? rtf::detail::project_jacobians(rows, s.x.data(), s.y.data(), s.z.data(), n, out, policy)
             : rtf::detail::project_jacobians(rows, xyz.data(), static_cast<const S*>(nullptr),
                                              static_cast<const S*>(nullptr), n, out, policy);
  CAPTURE(n, planes, wanted, policy.parallel_above_points, rtf::detail::simd::isa_name(policy.isa));
  CHECK(valid == reference.valid);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<S>& r = reference.values[i];
    if ((wanted & 1u) != 0) {
      const std::size_t step = planes ? 1 : 2;
      mismatches += same(out.u[step * i], r[0]) ? std::size_t{0} : std::size_t{1};
      mismatches += same(out.v[step * i], r[1]) ? std::size_t{0} : std::size_t{1};
    }
    std::size_t first = 2;
    for (std::size_t k = 0; k < 3; ++k) {
      if (((wanted >> (k + 1)) & 1u) != 0) {
        const S* base = jacobians[k].data() + guard;
        for (std::size_t e = 0; e < blocks[k]; ++e) {
          const S got = *rtf::detail::JacobianOutputs<S>::entry(const_cast<S*>(base), out.planes, blocks[k], i, e);
          if (!same(got, r[first + e])) {
            CAPTURE(i, k, e, got, r[first + e]);
            CHECK(false);
            ++mismatches;
          }
        }
      }
      first += blocks[k];
    }
  }
  CHECK(mismatches == 0);
  // Nothing written outside the outputs given, nothing at all into those left out.
  std::size_t untouched_changed = 0;
  const auto count_changed = [&](const std::vector<S>& v, bool used, std::size_t size) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      const bool inside = used && k >= guard && k < guard + size;
      if (!inside && v[k] != S(-7)) ++untouched_changed;
    }
  };
  count_changed(pixels, (wanted & 1u) != 0, 2 * n);
  for (std::size_t k = 0; k < 3; ++k) count_changed(jacobians[k], ((wanted >> (k + 1)) & 1u) != 0, blocks[k] * n);
  CHECK(untouched_changed == 0);
}

const std::size_t jacobian_sizes[] = {0, 1, 2, 3, 7, 8, 9, 15, 16, 17, 33, 100, 1021};

template <class S, class MakeCamera>
void check_every_jacobian_path(Random& random, MakeCamera make_camera) {
  for (const rtf::detail::simd::Isa isa : runnable_isas()) {
    const ProjectionPolicy policies[] = {{never, never, isa}, {never, 0, isa}};
    for (std::size_t n : jacobian_sizes) {
      const Scene<S> s = random_scene<S>(n, random);
      const auto camera = make_camera(s.camera);
      const auto reference = single_point_jacobians(camera, s);
      const auto rows = rtf::detail::jacobian_rows(camera.intrinsics(), camera.extrinsics(), camera.distortion());
      for (const ProjectionPolicy& policy : policies) {
        for (bool planes : {true, false}) {
          for (unsigned wanted : {15u, 1u, 2u, 4u, 8u, 6u, 0u})
            check_layout(rows, s, reference, policy, planes, wanted);
        }
      }
    }
  }
}

}  // namespace

TEMPLATE_TEST_CASE("every path of the projection with Jacobians gives the single-point bits, without a lens", "", float,
                   double) {
  Random random(21);
  check_every_jacobian_path<TestType>(random, [](const rtf::Camera<Camera, World, TestType>& c) { return c; });
}

TEMPLATE_TEST_CASE("every path of the projection with Jacobians gives the single-point bits, radial-tangential", "",
                   float, double) {
  Random random(22);
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::RadialTangential<TestType>>(c, random);
  });
}

TEMPLATE_TEST_CASE("every path of the projection with Jacobians gives the single-point bits, rational thin prism", "",
                   float, double) {
  Random random(24);
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::RationalThinPrism<TestType>>(c, random);
  });
}

TEMPLATE_TEST_CASE("every path of the projection with Jacobians gives the single-point bits, wide-angle", "", float,
                   double) {
  Random random(25);
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::Unified<TestType>>(c, random);
  });
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::ExtendedUnified<TestType>>(c, random);
  });
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::DoubleSphere<TestType>>(c, random);
  });
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::FieldOfView<TestType>>(c, random);
  });
}

TEMPLATE_TEST_CASE("every path of the projection with Jacobians gives the single-point bits, fisheye", "", float,
                   double) {
  Random random(23);
  check_every_jacobian_path<TestType>(random, [&](const rtf::Camera<Camera, World, TestType>& c) {
    return with_lens<rtf::Fisheye<TestType>>(c, random);
  });
}

TEMPLATE_TEST_CASE("Camera's batched project_with_jacobians is the kernel in both layouts, any lens", "", float,
                   double) {
  using S = TestType;
  Random random(24);
  const Scene<S> s = random_scene<S>(45, random);
  const std::size_t n = s.size();
  std::vector<S> xyz;
  for (std::size_t i = 0; i < n; ++i) xyz.insert(xyz.end(), {s.x[i], s.y[i], s.z[i]});
  const auto check = [&](const auto& camera) {
    const auto reference = single_point_jacobians(camera, s);
    std::vector<S> uv(2 * n), point(6 * n), pose(12 * n), intrinsics(10 * n);
    std::vector<S> u(n), v(n), point_planes(6 * n), pose_planes(12 * n), intrinsics_planes(10 * n);
    CHECK(camera.project_with_jacobians(xyz.data(), n, uv.data(), point.data(), pose.data(), intrinsics.data()) ==
          reference.valid);
    CHECK(camera.project_with_jacobians(s.x.data(), s.y.data(), s.z.data(), n, u.data(), v.data(), point_planes.data(),
                                        pose_planes.data(), intrinsics_planes.data()) == reference.valid);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<S>& r = reference.values[i];
      mismatches += same(uv[2 * i], r[0]) && same(uv[2 * i + 1], r[1]) && same(u[i], r[0]) && same(v[i], r[1])
                        ? std::size_t{0}
                        : std::size_t{1};
      for (std::size_t e = 0; e < 6; ++e) {
        mismatches += same(point[6 * i + e], r[2 + e]) && same(point_planes[e * n + i], r[2 + e]) ? std::size_t{0}
                                                                                                  : std::size_t{1};
      }
      for (std::size_t e = 0; e < 12; ++e) {
        mismatches += same(pose[12 * i + e], r[8 + e]) && same(pose_planes[e * n + i], r[8 + e]) ? std::size_t{0}
                                                                                                 : std::size_t{1};
      }
      for (std::size_t e = 0; e < 10; ++e) {
        mismatches += same(intrinsics[10 * i + e], r[20 + e]) && same(intrinsics_planes[e * n + i], r[20 + e])
                          ? std::size_t{0}
                          : std::size_t{1};
      }
    }
    CHECK(mismatches == 0);
    // Outputs left out are not written, and the count is the same.
    CHECK(camera.project_with_jacobians(xyz.data(), n, nullptr, nullptr, pose.data()) == reference.valid);
    CHECK(camera.project_with_jacobians(s.x.data(), s.y.data(), s.z.data(), 0, nullptr, nullptr, nullptr, nullptr) ==
          0);
  };
  check(s.camera);
  check(with_lens<rtf::RadialTangential<S>>(s.camera, random));
  check(with_lens<rtf::RationalThinPrism<S>>(s.camera, random));
  check(with_lens<rtf::DoubleSphere<S>>(s.camera, random));
  check(with_lens<rtf::FieldOfView<S>>(s.camera, random));
  check(with_lens<rtf::Fisheye<S>>(s.camera, random));
}

TEST_CASE("the batched Jacobians agree with cv2.projectPoints' and cv2.fisheye.projectPoints' on every kernel") {
  // tests/data/camera_jacobians.csv (tests/data/generate_camera_jacobians.py): 10 pinhole, 10
  // radial-tangential and 10 fisheye cameras, 10 points each, with OpenCV's pixel and its
  // Jacobian by rvec, tvec, (fx, fy) and (cx, cy). rtf's pose Jacobian is by the left
  // perturbation exp(delta) [R | t]; OpenCV's by tvec is its first three columns (d pixel /
  // d X^c), by rvec it is d pixel / d X^c . -[R X]x . J_l(rvec) (R = exp(rvec), and
  // exp(rvec + d) = exp(J_l(rvec) d) exp(rvec)), and d pixel / d X = d pixel / d X^c . R.
  struct Batch {
    std::vector<double> fields;
    std::vector<std::vector<double>> rows;
  };
  std::vector<Batch> batches;
  for (const auto& row : read_csv("camera_jacobians.csv")) {
    std::vector<double> f;
    for (std::size_t i = 1; i < row.size(); ++i) f.push_back(std::stod(row[i]));
    const auto camera = static_cast<std::size_t>(std::stoul(row[0]));
    if (batches.size() <= camera) batches.resize(camera + 1);
    batches[camera].fields = f;
    batches[camera].rows.push_back(f);
  }
  REQUIRE(batches.size() == 30);
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  int models[3] = {0, 0, 0};
  for (const Batch& b : batches) {
    const std::vector<double>& f = b.fields;
    const int model = static_cast<int>(f[0]);
    ++models[model];
    const rtf::Intrinsics<double> k(f[1], f[2], f[3], f[4]);
    const Eigen::Vector3d rvec(f[10], f[11], f[12]);
    const rtf::Transform<Camera, World> extrinsics(rtf::Rotation<Camera, World>::from_rotation_vector(rvec),
                                                   rtf::Vector<Camera>(f[13], f[14], f[15]));
    const std::size_t n = b.rows.size();
    std::vector<double> x, y, z;
    for (const auto& r : b.rows) x.push_back(r[16]), y.push_back(r[17]), z.push_back(r[18]);
    const Eigen::Matrix3d j_l = rtf::left_jacobian(rtf::RotationVector<Camera>(rvec)).matrix();
    const Eigen::Matrix3d rotation = extrinsics.rotation().matrix();
    const auto check = [&](const auto& camera) {
      for (const rtf::detail::simd::Isa isa : runnable_isas()) {
        CAPTURE(model, rtf::detail::simd::isa_name(isa));
        std::vector<double> uv(2 * n), point(6 * n), pose(12 * n), intrinsics(10 * n);
        const rtf::detail::JacobianOutputs<double> out{uv.data(),   uv.data() + 1,     point.data(),
                                                       pose.data(), intrinsics.data(), 0};
        std::vector<double> xyz;
        for (std::size_t i = 0; i < n; ++i) xyz.insert(xyz.end(), {x[i], y[i], z[i]});
        const auto rows = rtf::detail::jacobian_rows(camera.intrinsics(), camera.extrinsics(), camera.distortion());
        CHECK(rtf::detail::project_jacobians(rows, xyz.data(), static_cast<const double*>(nullptr),
                                             static_cast<const double*>(nullptr), n, out, {never, never, isa}) == n);
        for (std::size_t i = 0; i < n; ++i) {
          const auto r = [&](int column) { return b.rows[i][static_cast<std::size_t>(column)]; };
          CHECK(near(uv[2 * i], r(19)));
          CHECK(near(uv[2 * i + 1], r(20)));
          const Eigen::Map<const Eigen::Matrix<double, 2, 6, Eigen::RowMajor>> j_pose(pose.data() + 12 * i);
          const Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> j_point(point.data() + 6 * i);
          const Eigen::Map<const Eigen::Matrix<double, 2, 5, Eigen::RowMajor>> j_k(intrinsics.data() + 10 * i);
          const Eigen::Matrix<double, 2, 3> j_camera = j_pose.leftCols<3>();
          const Eigen::Vector3d rx = rotation * Eigen::Vector3d(x[i], y[i], z[i]);
          Eigen::Matrix3d minus_skew;
          minus_skew << 0, rx.z(), -rx.y(), -rx.z(), 0, rx.x(), rx.y(), -rx.x(), 0;
          const Eigen::Matrix<double, 2, 3> by_rvec = j_camera * minus_skew * j_l;
          const Eigen::Matrix<double, 2, 3> by_point = j_camera * rotation;
          for (int row = 0; row < 2; ++row) {
            for (int c = 0; c < 3; ++c) {
              CAPTURE(i, row, c);
              CHECK(near(by_rvec(row, c), r(21 + 3 * row + c)));
              CHECK(near(j_camera(row, c), r(27 + 3 * row + c)));
              CHECK(near(j_point(row, c), by_point(row, c)));
            }
            for (int c = 0; c < 2; ++c) {
              CHECK(near(j_k(row, c), r(33 + 2 * row + c)));
              CHECK(near(j_k(row, 2 + c), r(37 + 2 * row + c)));
            }
          }
        }
      }
    };
    if (model == 0) {
      check(rtf::Camera<Camera, World>(k, extrinsics));
    } else if (model == 1) {
      check(rtf::Camera<Camera, World, rtf::RadialTangential<double>>(k, extrinsics, {f[5], f[6], f[7], f[8], f[9]}));
    } else {
      check(rtf::Camera<Camera, World, rtf::Fisheye<double>>(k, extrinsics, {f[5], f[6], f[7], f[8]}));
    }
  }
  CHECK(models[0] == 10);
  CHECK(models[1] == 10);
  CHECK(models[2] == 10);
}
