// rtf/camera/camera.hpp: Camera<Cam, World>, a pinhole camera (intrinsics K and extrinsics
// Transform<Cam, World>): projection, back-projection, rays, P = K [R | t] and its decomposition.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rtf/camera/detail/project_point.hpp"
#include "rtf/camera/distortion.hpp"
#include "rtf/camera/intrinsics.hpp"
#include "rtf/camera/pixel.hpp"
#include "rtf/detail/rotation_check.hpp"
#include "rtf/detail/scale.hpp"
#include "rtf/detail/so3.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/tangent.hpp"
#include "rtf/transform.hpp"

namespace rtf {

namespace detail {
/// The batched Camera::project calls run the SIMD kernel of <rtf/camera/batched.hpp>, which
/// specializes this for float and double with `available = true` and the kernel's entry
/// points. It is kept out of camera.hpp and rtf.hpp because it costs every includer compile
/// time (<immintrin.h> and one kernel per instruction set).
template <class Scalar>
struct batched_projection {
  static constexpr bool available = false;
};

/// What the batched kernel reads to project through a lens: [R | t] row-major, K, the model:
/// the numbers Camera's single-point projection through the lens uses, so that the kernel
/// repeats its operations on them.
template <class Cam, class World, class Scalar, class Lens>
LensRows<Scalar, Lens> lens_rows(const Intrinsics<Scalar>& k, const Transform<Cam, World, Scalar>& extrinsics,
                                 const Lens& lens) {
  const Eigen::Matrix<Scalar, 3, 4, Eigen::RowMajor> rt = extrinsics.matrix3x4();
  LensRows<Scalar, Lens> m{};
  for (int i = 0; i < 12; ++i) m.rt[i] = rt.data()[i];
  m.fx = k.fx();
  m.fy = k.fy();
  m.cx = k.cx();
  m.cy = k.cy();
  m.skew = k.skew();
  m.lens = lens;
  return m;
}

/// The rotation R_World^Cam of Camera::look_at, or why there is none.
template <class Scalar>
Verdict<Eigen::Matrix<Scalar, 3, 3>> look_at_rotation(const Eigen::Matrix<Scalar, 3, 1>& eye,
                                                      const Eigen::Matrix<Scalar, 3, 1>& target,
                                                      const Eigen::Matrix<Scalar, 3, 1>& up) {
  using Matrix = Eigen::Matrix<Scalar, 3, 3>;
  constexpr const char* function = "rtf::Camera::look_at";
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite())
    return invalid<Matrix>(function, "an input is NaN or Inf");
  const Eigen::Matrix<Scalar, 3, 1> forward = target - eye;
  const Scalar distance = forward.norm();
  if (!(distance > Scalar(0))) return invalid<Matrix>(function, "eye and target are the same point");
  const Eigen::Matrix<Scalar, 3, 1> z = forward / distance;
  const Eigen::Matrix<Scalar, 3, 1> x_raw = z.cross(up);
  const Scalar sine = x_raw.norm() / (up.norm() > Scalar(0) ? up.norm() : Scalar(1));
  if (!(sine > Scalar(1e3) * std::numeric_limits<Scalar>::epsilon())) {
    return invalid<Matrix>(function, "up is zero or parallel to the viewing direction; the roll is undefined");
  }
  const Eigen::Matrix<Scalar, 3, 1> x = x_raw / x_raw.norm();
  const Eigen::Matrix<Scalar, 3, 1> y = z.cross(x);
  Matrix r;
  r << x, y, z;
  return valid(r);
}

/// What the projection through K and the extrinsics [R | t] without a lens reads.
template <class Scalar, class Cam, class World>
PinholeRows<Scalar> pinhole_rows(const Intrinsics<Scalar>& k, const Transform<Cam, World, Scalar>& extrinsics) {
  return pinhole_rows(extrinsics.matrix3x4(), k.fx(), k.fy(), k.cx(), k.cy(), k.skew());
}

/// What the batched projection with Jacobians reads for a camera: its LensRows (NoDistortion
/// for a pinhole) and its PinholeRows.
template <class Cam, class World, class Scalar, class Lens>
JacobianRows<Scalar, Lens> jacobian_rows(const Intrinsics<Scalar>& k, const Transform<Cam, World, Scalar>& extrinsics,
                                         const Lens& lens) {
  return {lens_rows(k, extrinsics, lens), pinhole_rows(k, extrinsics)};
}

/// K's five parameters, R and t of a decomposed projection matrix.
template <class Scalar>
struct CameraParts {
  Scalar fx, fy, cx, cy, skew;
  Eigen::Matrix<Scalar, 3, 3> r;
  Eigen::Matrix<Scalar, 3, 1> t;
};

/// The RQ decomposition behind Camera::from_projection_matrix, or why there is none.
template <class Scalar>
Verdict<CameraParts<Scalar>> decompose_projection(Eigen::Matrix<Scalar, 3, 4> p) {
  using std::abs;
  using Parts = CameraParts<Scalar>;
  constexpr const char* function = "rtf::Camera::from_projection_matrix";
  if (!p.allFinite()) return invalid<Parts>(function, "P has a NaN or Inf entry");
  // P is defined up to scale: decompose it scaled so that its left 3x3 block has unit size
  // (exactly, by a power of two), so that the answer for s P is the answer for P at any
  // representable s. Its last column may then overflow: t is beyond the scalar's range.
  p /= unit_scale(p.template leftCols<3>());
  if (!p.allFinite()) {
    return invalid<Parts>(function,
                          "the decomposition is beyond the scalar's range: P's last column is too large next to its "
                          "left 3x3 block (t overflows)");
  }
  Eigen::Matrix<Scalar, 3, 3> m = p.template leftCols<3>();
  const Scalar scale = m.cwiseAbs().maxCoeff();
  const Scalar det = m.determinant();
  if (!(abs(det) > Scalar(64) * std::numeric_limits<Scalar>::epsilon() * scale * scale * scale)) {
    return invalid<Parts>(function, "the left 3x3 block of P is singular (rank < 3)");
  }
  // det K > 0 and det R = +1 force det M > 0: flip the overall sign of P if needed.
  if (det < Scalar(0)) {
    p = -p;
    m = -m;
  }
  // M = K R by three Givens rotations applied on the right (Hartley & Zisserman, A4.1.1): each
  // turns a pair of columns to zero one entry below the diagonal, (2, 1), (2, 0), then (1, 0),
  // leaving the zeros made before it, so that M G1 G2 G3 = K is upper triangular and
  // R = (G1 G2 G3)^T, a rotation: det R = +1. K's diagonal is positive: K22 and K11 are the
  // lengths of the last two rotations' pairs (nonzero, M being regular), and K00 K11 K22 = det M > 0.
  Eigen::Matrix<Scalar, 3, 3> k = m;
  Eigen::Matrix<Scalar, 3, 3> q = Eigen::Matrix<Scalar, 3, 3>::Identity();
  const auto zero_entry = [&k, &q](int row, int a, int b) {
    using std::hypot;
    const Scalar rho = hypot(k(row, a), k(row, b));
    if (!(rho > Scalar(0))) return;  // both entries are zero already
    // Columns (a, b) <- (c a + s b, c b - s a), with k(row, a) c + k(row, b) s = 0.
    const Scalar c = k(row, b) / rho, s = -k(row, a) / rho;
    const auto turn = [&](Eigen::Matrix<Scalar, 3, 3>& x) {
      for (int i = 0; i < 3; ++i) {
        const Scalar xa = x(i, a), xb = x(i, b);
        x(i, a) = c * xa + s * xb;
        x(i, b) = c * xb - s * xa;
      }
    };
    turn(k);
    turn(q);
    k(row, a) = Scalar(0);
  };
  zero_entry(2, 1, 2);
  zero_entry(2, 0, 2);
  zero_entry(1, 0, 1);
  const Eigen::Matrix<Scalar, 3, 3> r = q.transpose();
  const Eigen::Matrix<Scalar, 3, 1> t = k.template triangularView<Eigen::Upper>().solve(p.col(3));
  const Scalar k22 = k(2, 2);
  k /= k22;
  k(2, 2) = Scalar(1);
  // R is orthonormal to rounding by construction; the check only guards against NaN from
  // a P at the edge of the range.
  if (!rotation_matrix_defect(r, Scalar(1e4) * std::numeric_limits<Scalar>::epsilon()).empty()) {
    return invalid<Parts>(function,
                          "the rotation of the decomposition is not orthonormal (P is at the edge of the range)");
  }
  if (!t.allFinite() || !k.allFinite() ||
      !Intrinsics<Scalar>::try_from_parameters(k(0, 0), k(1, 1), k(0, 2), k(1, 2), k(0, 1))) {
    return invalid<Parts>(function,
                          "the decomposition is beyond the scalar's range: P's last column is too large next to its "
                          "left 3x3 block (t or K^-1 overflows)");
  }
  return valid(Parts{k(0, 0), k(1, 1), k(0, 2), k(1, 2), k(0, 1), r, t});
}

template <bool Available>
struct batched_projection_must_be_included {
  static_assert(Available,
                "rtf: Camera's batched project() and project_with_jacobians() run the projection kernel of "
                "<rtf/camera/batched.hpp>; "
                "#include <rtf/camera/batched.hpp> before the call (it is kept out of <rtf/rtf.hpp>, "
                "which it would make slower to compile)");
  static constexpr bool value = Available;
};
}  // namespace detail

/// A ray in frame F: origin + s direction for s >= 0, direction of unit length.
template <class F, class Scalar = double>
struct Ray {
  Point<F, Scalar> origin;
  Vector<F, Scalar> direction;
  /// The point at parameter s (distance s from the origin).
  Point<F, Scalar> at(Scalar s) const { return origin + direction * s; }
};

/// A projected pixel with the Jacobians optimizers need, typed (manif's J_out_in naming):
/// J_pixel_point = d pixel / d p_World, a Jacobian<Pixel, Point<World>> (2x3); J_pixel_pose =
/// d pixel / d delta for the left perturbation exp(delta) * extrinsics of the
/// Transform<Cam, World>, delta = (rho, omega) a Twist<Cam> (2x6; the right perturbation
/// extrinsics * exp(delta_world) has J_pixel_pose * adjoint_jacobian(extrinsics), a
/// Jacobian<Pixel, Twist<World>>, by the chain rule); J_pixel_intrinsics = d pixel /
/// d (fx, fy, cx, cy, skew) (2x5). For a point without a pixel (Camera::project's NaN pixel)
/// the pixel and all Jacobians are NaN.
template <class Cam, class World, class Scalar>
struct ProjectionJacobians {
  Pixel<Scalar> pixel;
  Jacobian<Pixel<Scalar>, Point<World, Scalar>> J_pixel_point;
  Jacobian<Pixel<Scalar>, Twist<Cam, Scalar>> J_pixel_pose;
  Eigen::Matrix<Scalar, 2, 5> J_pixel_intrinsics;
};

namespace detail {
/// Whether T is a lens model: it names its scalar_type and distorts a normalized point.
template <class T, class = void>
struct is_lens_model : std::false_type {};
template <class T>
struct is_lens_model<
    T, std::void_t<typename T::scalar_type, decltype(std::declval<const T&>().distort(
                                                std::declval<const Eigen::Matrix<typename T::scalar_type, 2, 1>&>()))>>
    : std::true_type {};

/// Whether a lens model is one of the wide-angle models of rtf/camera/wide_angle.hpp, which
/// name their factor's formula (and so run in the batched kernel's tiles).
template <class T, class = void>
struct has_scaled_lens_formula : std::false_type {};
template <class T>
struct has_scaled_lens_formula<T, std::void_t<typename T::formula>> : std::true_type {};

/// The scalar and the lens of Camera<Cam, World, Model>: a lens model brings its scalar; any
/// other Model is the scalar of a camera without a lens.
template <class Model, bool IsLens = is_lens_model<Model>::value>
struct camera_parts_of {
  using scalar = Model;
  using lens = NoDistortion<Model>;
};
template <class Model>
struct camera_parts_of<Model, true> {
  using scalar = typename Model::scalar_type;
  using lens = Model;
};
}  // namespace detail

/// The Model argument of the camera whose lens is Lens: S for NoDistortion<S> (the pinhole
/// Camera<Cam, World, S>), Lens itself otherwise. For code generic over lens models.
template <class Lens>
struct camera_model {
  using type = Lens;
};
template <class S>
struct camera_model<NoDistortion<S>> {
  using type = S;
};
template <class Lens>
using camera_model_t = typename camera_model<Lens>::type;

/// A pinhole camera: the extrinsics Transform<Cam, World> (Q_c = [R t; 0 1] Q with
/// t = -R C, C the centre of projection in World) followed by the perspective division
/// and K: q ~ K [R | t] Q (Hartley & Zisserman, Multiple View Geometry, 6.1).
///
/// Camera axes as OpenCV's: x right, y down, z forward (the optical axis); a point is in
/// front of the camera when its camera-frame z > 0. A point with z <= 0 has no image: its
/// pixel is (NaN, NaN), try_project returns nullopt, and the batched calls count it as
/// invalid. Pixels follow rtf::Pixel (u right, v down).
///
/// `Model` is the camera's scalar (double, float, ceres::Jet) for a camera without a lens,
/// or its lens model, whose scalar the camera takes: Camera<Cam, World, RadialTangential<double>>,
/// Camera<Cam, World, Fisheye<float>>. The lens acts on the normalized image plane between the
/// perspective division and K, as in OpenCV: pixel = K distort(X^c / Z^c, Y^c / Z^c).
template <class Cam, class World, class Model = double>
class Camera {
  using Scalar = typename detail::camera_parts_of<Model>::scalar;
  using Distortion = typename detail::camera_parts_of<Model>::lens;
  static_assert(!std::is_same_v<Model, NoDistortion<Scalar>>,
                "rtf: a camera without a lens is Camera<Cam, World, S> (S its scalar, double by default), not "
                "Camera<Cam, World, NoDistortion<S>>; NoDistortion is what its distortion() returns");
  static_assert(!std::is_integral_v<Model>,
                "rtf: Camera<Cam, World, Model>: Model is the scalar of a camera without a lens (double, float, "
                "ceres::Jet) or its lens model (RadialTangential<S>, Fisheye<S>); an integer is neither");

 public:
  using scalar_type = Scalar;
  /// The third template argument: the scalar without a lens, else the lens model.
  using model_type = Model;
  using camera_frame = Cam;
  using world_frame = World;
  using extrinsics_type = Transform<Cam, World, Scalar>;
  using pose_type = Transform<World, Cam, Scalar>;
  using projection_matrix_type = Eigen::Matrix<Scalar, 3, 4>;

  using distortion_type = Distortion;
  static constexpr bool has_distortion = !std::is_same_v<Distortion, NoDistortion<Scalar>>;

  Camera(const Intrinsics<Scalar>& intrinsics, const extrinsics_type& extrinsics,
         const Distortion& distortion = Distortion())
      : k_(intrinsics),
        extrinsics_(extrinsics),
        distortion_(distortion),
        rows_(detail::pinhole_rows(intrinsics, extrinsics)) {}
  /// Stops the compilation with the reason when the lens, or the scalar of the intrinsics and
  /// extrinsics, is not this camera's: a camera's lens model is part of its type.
  /// (It delegates to a valid camera so that the reason is the only error.)
  template <class OtherScalar, class OtherLens>
  Camera(const Intrinsics<OtherScalar>&, const Transform<Cam, World, OtherScalar>&, const OtherLens&)
      : Camera(Intrinsics<Scalar>(Scalar(1), Scalar(1), Scalar(0), Scalar(0)), extrinsics_type()) {
    static_assert(std::is_same_v<OtherLens, Distortion>,
                  "rtf: the lens given to this Camera is not its Model; a camera's lens model is part of its type: "
                  "with a RadialTangential<double> lens it is Camera<Cam, World, RadialTangential<double>>, without "
                  "one Camera<Cam, World, double> (or let the arguments deduce it: rtf::Camera camera(K, T, lens))");
    static_assert(std::is_same_v<OtherScalar, Scalar> || !std::is_same_v<OtherLens, Distortion>,
                  "rtf: the intrinsics and extrinsics given to this Camera are in another scalar than its Model; "
                  "cast them (.cast<S>()) or name the camera in theirs");
  }

  /// From the camera's pose in the world, Transform<World, Cam> (its inverse is the extrinsics).
  static Camera from_pose(const Intrinsics<Scalar>& intrinsics, const pose_type& pose,
                          const Distortion& distortion = Distortion()) {
    return Camera(intrinsics, pose.inverse(), distortion);
  }

  /// A camera at `eye` looking at `target`, rolled so that `up` (a World direction)
  /// appears up in the image (camera -y). Camera axes: z = (target - eye) / |.|,
  /// x = z x up / |.| (right), y = z x x (down). Throws rtf::InvalidArgument if eye and
  /// target coincide or up is parallel to the viewing direction (or any input is not finite).
  static Camera look_at(const Intrinsics<Scalar>& intrinsics, const Point<World, Scalar>& eye,
                        const Point<World, Scalar>& target, const Vector<World, Scalar>& up) {
    const Eigen::Matrix<Scalar, 3, 3> r =
        detail::value_or_fail(detail::look_at_rotation(eye.eigen(), target.eigen(), up.eigen()));
    return from_pose(intrinsics, pose_type(Rotation<World, Cam, Scalar>(detail::trusted, r), eye.vector()));
  }
  /// As look_at, but std::nullopt where it throws.
  static std::optional<Camera> try_look_at(const Intrinsics<Scalar>& intrinsics, const Point<World, Scalar>& eye,
                                           const Point<World, Scalar>& target, const Vector<World, Scalar>& up) {
    const auto r = detail::look_at_rotation(eye.eigen(), target.eigen(), up.eigen());
    if (!r.value) return std::nullopt;
    return from_pose(intrinsics, pose_type(Rotation<World, Cam, Scalar>(detail::trusted, *r.value), eye.vector()));
  }

  /// Decomposes a 3x4 projection matrix P ~ K [R | t] (any non-zero scale, either sign)
  /// by RQ decomposition of its left 3x3 block (Hartley & Zisserman, 6.2.4): K upper
  /// triangular with positive diagonal and K(2, 2) = 1, R in SO(3), t = -R C. Skew is kept.
  /// Throws rtf::InvalidArgument for a non-finite P or one whose left 3x3 block is singular
  /// (rank-deficient: no camera).
  template <class Derived>
  static Camera from_projection_matrix(const Eigen::MatrixBase<Derived>& p) {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 4,
                  "rtf: a projection matrix is 3x4");
    return from_parts(detail::value_or_fail(detail::decompose_projection(projection_matrix_type(p))));
  }
  /// As from_projection_matrix, but std::nullopt where it throws.
  template <class Derived>
  static std::optional<Camera> try_from_projection_matrix(const Eigen::MatrixBase<Derived>& p) {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 4,
                  "rtf: a projection matrix is 3x4");
    auto parts = detail::decompose_projection(projection_matrix_type(p));
    if (!parts.value) return std::nullopt;
    return from_parts(*parts.value);
  }

  /// The same camera in another scalar type (e.g. ceres::Jet, for autodiff of a residual).
  template <class NewScalar>
  auto cast() const {
    using NewDistortion = decltype(distortion_.template cast<NewScalar>());
    return Camera<Cam, World, camera_model_t<NewDistortion>>(
        k_.template cast<NewScalar>(), extrinsics_.template cast<NewScalar>(), distortion_.template cast<NewScalar>());
  }

  const Intrinsics<Scalar>& intrinsics() const noexcept { return k_; }
  const Distortion& distortion() const noexcept { return distortion_; }
  /// Transform<Cam, World>: world coordinates to camera coordinates ([R t]).
  const extrinsics_type& extrinsics() const noexcept { return extrinsics_; }
  /// Transform<World, Cam>: the camera's pose in the world.
  pose_type pose() const { return extrinsics_.inverse(); }
  /// The centre of projection C in World: -R^T t.
  Point<World, Scalar> center() const { return pose().origin(); }

  /// P = K [R | t], the finite projective camera (3x4; Hartley & Zisserman, 6.1); it
  /// describes the camera completely only without distortion.
  projection_matrix_type projection_matrix() const { return k_.matrix() * extrinsics_.matrix3x4(); }

  /// The pixel of a world point, or (NaN, NaN) if it has none: if it is not in front of
  /// the camera (camera-frame z <= 0, infinite or NaN) or its pixel is not finite. Every projection
  /// call (this one, try_project, project_with_jacobians and the batched ones) evaluates
  /// the same operations in the same order (rtf/camera/detail/project_point.hpp, and through
  /// a lens rtf/camera/detail/lens_formulas.hpp): one point gets the same bits, and the same
  /// validity, from each.
  Pixel<Scalar> project(const Point<World, Scalar>& p) const {
    if constexpr (has_distortion) {
      const detail::LensProjection<Scalar> steps = through_lens(p);
      return Pixel<Scalar>(steps.u, steps.v);
    } else {
      Scalar u, v;
      detail::project_point(rows_, p.x(), p.y(), p.z(), u, v);
      return Pixel<Scalar>(u, v);
    }
  }
  /// As project, but std::nullopt for a point that has no image.
  std::optional<Pixel<Scalar>> try_project(const Point<World, Scalar>& p) const {
    const Pixel<Scalar> px = project(p);
    if (!px.is_valid()) return std::nullopt;
    return px;
  }
  /// The pixels of a vector of points, in its order (NaN for points without an image), point
  /// by point: the bits of every other call; a Points batch takes the faster kernel below.
  std::vector<Pixel<Scalar>> project(const std::vector<Point<World, Scalar>>& points) const {
    std::vector<Pixel<Scalar>> pixels;
    pixels.reserve(points.size());
    for (const Point<World, Scalar>& p : points) pixels.push_back(project(p));
    return pixels;
  }
  /// The pixels of a batch (NaN for points without an image), by the interleaved kernel
  /// below. Needs <rtf/camera/batched.hpp>.
  template <class Kernel = detail::batched_projection<Scalar>>
  Pixels<Scalar> project(const Points<World, Scalar>& points) const {
    Pixels<Scalar> out(points.size());
    project<Kernel>(points.eigen().data(), points.size(), out.eigen().data());
    return out;
  }

  /// Projects n points stored interleaved (x0 y0 z0 x1 ...) into n pixels stored
  /// interleaved (u0 v0 u1 ...), in caller memory. Returns how many are valid; the
  /// others get (NaN, NaN). xyz and uv must not overlap.
  ///
  /// This is the batched kernel of <rtf/camera/batched.hpp>, which the call needs, without a
  /// lens and with RadialTangential, RationalThinPrism, Fisheye or a wide-angle model (any other lens model loops over
  /// the single-point project): the single-point operations, one reciprocal per point, vector tiles for the widest unit
  /// the CPU has (AVX-512F, AVX, SSE2, chosen at run time with g++ and clang++; plain C++ on other CPUs), no
  /// allocation. Outputs of RTF_PROJECTION_STREAM_BYTES (1 MiB) or more are written past the cache; with
  /// RTF_ENABLE_OPENMP, batches of RTF_PROJECTION_PARALLEL_POINTS (131072) or more are
  /// split across the OpenMP threads. Every path gives the bits of the single-point project.
  template <class Kernel = detail::batched_projection<Scalar>>
  std::size_t project(const Scalar* xyz, std::size_t n, Scalar* uv) const {
    static_assert(detail::batched_projection_must_be_included<Kernel::available>::value);
    if constexpr (has_batched_lens) {
      return Kernel::interleaved(detail::lens_rows(k_, extrinsics_, distortion_), xyz, n, uv);
    } else if constexpr (has_distortion) {
      std::size_t valid = 0;
      for (std::size_t i = 0; i < n; ++i) {
        valid +=
            store(project(Point<World, Scalar>(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2])), uv[2 * i], uv[2 * i + 1]);
      }
      return valid;
    } else {
      return Kernel::interleaved(rows_, xyz, n, uv);
    }
  }
  /// Projects n points stored as separate x, y, z arrays into separate u, v arrays.
  /// Returns how many are valid; the others get (NaN, NaN). Outputs must not overlap inputs.
  /// The same kernel as the interleaved overload; the fastest layout (no shuffles).
  template <class Kernel = detail::batched_projection<Scalar>>
  std::size_t project(const Scalar* x, const Scalar* y, const Scalar* z, std::size_t n, Scalar* u, Scalar* v) const {
    static_assert(detail::batched_projection_must_be_included<Kernel::available>::value);
    if constexpr (has_batched_lens) {
      return Kernel::soa(detail::lens_rows(k_, extrinsics_, distortion_), x, y, z, n, u, v);
    } else if constexpr (has_distortion) {
      std::size_t valid = 0;
      for (std::size_t i = 0; i < n; ++i) valid += store(project(Point<World, Scalar>(x[i], y[i], z[i])), u[i], v[i]);
      return valid;
    } else {
      return Kernel::soa(rows_, x, y, z, n, u, v);
    }
  }

  /// project(p) with its Jacobians (see ProjectionJacobians), by the chain rule
  /// d pixel/d d (K's 2x2) . d distort/d n (the model's) . d n/d p_Cam, with
  /// d p_Cam / d p_World = R and d p_Cam / d delta = [I, -[p_Cam]x], in the operations of
  /// detail::projection_jacobians (rtf/camera/detail/lens_formulas.hpp), which the batched
  /// project_with_jacobians repeats: the same bits from either.
  ProjectionJacobians<Cam, World, Scalar> project_with_jacobians(const Point<World, Scalar>& p) const {
    ProjectionJacobians<Cam, World, Scalar> out;
    // The steps through the lens (the identity without one), from which the Jacobians follow;
    // the pixel and its existence as project has them (without a lens, from the rows).
    const Eigen::Matrix<Scalar, 3, 4, Eigen::RowMajor> rt = extrinsics_.matrix3x4();
    const detail::LensProjection<Scalar> steps = through_lens(p, rt.data());
    out.pixel = has_distortion ? Pixel<Scalar>(steps.u, steps.v) : project(p);
    if (!out.pixel.is_valid()) {
      const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
      out.J_pixel_point = Jacobian<Pixel<Scalar>, Point<World, Scalar>>(Eigen::Matrix<Scalar, 2, 3>::Constant(nan));
      out.J_pixel_pose = Jacobian<Pixel<Scalar>, Twist<Cam, Scalar>>(Eigen::Matrix<Scalar, 2, 6>::Constant(nan));
      out.J_pixel_intrinsics.setConstant(nan);
      return out;
    }
    const Eigen::Matrix<Scalar, 3, 1>& pc = steps.camera;
    const Eigen::Matrix<Scalar, 2, 1>& n = steps.normalized;
    const Eigen::Matrix<Scalar, 2, 1>& d = steps.distorted;
    const Eigen::Matrix<Scalar, 2, 2, Eigen::RowMajor> j_lens = distortion_.jacobian(n);
    Eigen::Matrix<Scalar, 2, 3, Eigen::RowMajor> j_point;
    Eigen::Matrix<Scalar, 2, 6, Eigen::RowMajor> j_pose;
    detail::projection_jacobians<has_distortion, detail::ScalarLane<Scalar>>(
        rt.data(), k_.fx(), k_.fy(), k_.skew(), pc.x(), pc.y(), pc.z(), steps.inv_z, n.x(), n.y(), j_lens.data(),
        j_point.data(), j_pose.data());
    out.J_pixel_point = Jacobian<Pixel<Scalar>, Point<World, Scalar>>(Eigen::Matrix<Scalar, 2, 3>(j_point));
    out.J_pixel_pose = Jacobian<Pixel<Scalar>, Twist<Cam, Scalar>>(Eigen::Matrix<Scalar, 2, 6>(j_pose));
    out.J_pixel_intrinsics << d.x(), Scalar(0), Scalar(1), Scalar(0), d.y(), Scalar(0), d.y(), Scalar(0), Scalar(1),
        Scalar(0);
    return out;
  }

  /// project_with_jacobians of n points stored interleaved (x0 y0 z0 x1 ...), into caller
  /// memory in per-point blocks, row-major as Ceres' CostFunction::Evaluate and
  /// Eigen::Map<const Eigen::Matrix<Scalar, 2, 6, Eigen::RowMajor>>(J_pixel_pose + 12 * i) read
  /// them: the pixel at uv[2 i], uv[2 i + 1]; the 2x3 J_pixel_point (d pixel / d p_World) at
  /// J_pixel_point[6 i] onwards; the 2x6 J_pixel_pose (the left perturbation, a Twist<Cam>) at
  /// J_pixel_pose[12 i]; the 2x5 J_pixel_intrinsics (fx, fy, cx, cy, skew) at
  /// J_pixel_intrinsics[10 i]. Stacked, the blocks are the 2n x 3, 2n x 6 and 2n x 5 row-major
  /// Jacobians of all n residuals. Any output pointer may be null: it is not written. Returns how
  /// many points have a pixel; the others get NaN in every output, as project_with_jacobians.
  ///
  /// The kernel of <rtf/camera/batched.hpp>, which the call needs, without a lens and with
  /// RadialTangential, RationalThinPrism, Fisheye or a wide-angle model (other lens models loop over
  /// project_with_jacobians): the single-point operations in vectors (AVX-512F, AVX, SSE2 or plain C++, as for
  /// project), the same bits for every point. Outputs must not overlap inputs or each other.
  template <class Kernel = detail::batched_projection<Scalar>>
  std::size_t project_with_jacobians(const Scalar* xyz, std::size_t n, Scalar* uv, Scalar* J_pixel_point,
                                     Scalar* J_pixel_pose, Scalar* J_pixel_intrinsics = nullptr) const {
    static_assert(detail::batched_projection_must_be_included<Kernel::available>::value);
    const detail::JacobianOutputs<Scalar> out{uv, uv ? uv + 1 : uv, J_pixel_point, J_pixel_pose, J_pixel_intrinsics, 0};
    if constexpr (has_batched_jacobians) {
      return Kernel::jacobians(detail::jacobian_rows(k_, extrinsics_, distortion_), xyz, nullptr, nullptr, n, out);
    } else {
      return jacobians_point_by_point(
          n, out, [&](std::size_t i) { return Point<World, Scalar>(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]); });
    }
  }
  /// The same for points stored as separate x, y, z arrays, into planes: u[i], v[i], and
  /// entry e of each row-major Jacobian block of point i at [e * n + i] (J_pixel_point 6 n
  /// scalars, J_pixel_pose 12 n, J_pixel_intrinsics 10 n): e.g. d v / d p_World.x of point i,
  /// entry (1, 0), at J_pixel_point[3 n + i]. Each entry is one vector store: the fastest layout.
  template <class Kernel = detail::batched_projection<Scalar>>
  std::size_t project_with_jacobians(const Scalar* x, const Scalar* y, const Scalar* z, std::size_t n, Scalar* u,
                                     Scalar* v, Scalar* J_pixel_point, Scalar* J_pixel_pose,
                                     Scalar* J_pixel_intrinsics = nullptr) const {
    static_assert(detail::batched_projection_must_be_included<Kernel::available>::value);
    if (n == 0) return 0;
    const detail::JacobianOutputs<Scalar> out{u, v, J_pixel_point, J_pixel_pose, J_pixel_intrinsics, n};
    if constexpr (has_batched_jacobians) {
      return Kernel::jacobians(detail::jacobian_rows(k_, extrinsics_, distortion_), x, y, z, n, out);
    } else {
      return jacobians_point_by_point(n, out, [&](std::size_t i) { return Point<World, Scalar>(x[i], y[i], z[i]); });
    }
  }

  /// The normalized image coordinates (X^c/Z^c, Y^c/Z^c) seen at `pixel`: K^-1, then the
  /// distortion model's documented iteration (see Undistorted for non-convergence).
  Undistorted<Scalar> undistort(const Pixel<Scalar>& pixel, const UndistortOptions<Scalar>& options = {}) const {
    return distortion_.undistort(k_.to_normalized(pixel), options);
  }

  /// The world point seen at `pixel` at depth `depth` (its camera-frame z, along the
  /// optical axis; not the distance from the centre). Throws rtf::InvalidArgument for a
  /// non-finite pixel or a depth that is not finite and positive.
  Point<World, Scalar> backproject(const Pixel<Scalar>& pixel, Scalar depth) const {
    using std::isfinite;
    if (!pixel.is_valid()) detail::fail("rtf::Camera::backproject: the pixel is NaN or Inf");
    if (!isfinite(depth) || !(depth > Scalar(0))) {
      detail::fail("rtf::Camera::backproject: depth must be finite and positive (in front of the camera)");
    }
    const Eigen::Matrix<Scalar, 2, 1> n = undistorted(pixel, "rtf::Camera::backproject");
    return pose() * Point<Cam, Scalar>(n.x() * depth, n.y() * depth, depth);
  }

  /// The ray of world points that project to `pixel`: from the centre C through the
  /// pixel, unit direction. Throws rtf::InvalidArgument for a non-finite pixel.
  Ray<World, Scalar> ray(const Pixel<Scalar>& pixel) const {
    if (!pixel.is_valid()) detail::fail("rtf::Camera::ray: the pixel is NaN or Inf");
    const Eigen::Matrix<Scalar, 2, 1> n = undistorted(pixel, "rtf::Camera::ray");
    const Vector<Cam, Scalar> d_cam(n.x(), n.y(), Scalar(1));
    const pose_type world_from_cam = pose();
    return {world_from_cam.origin(), (world_from_cam * d_cam).normalized()};
  }

 private:
  static Camera from_parts(const detail::CameraParts<Scalar>& parts) {
    return Camera(
        Intrinsics<Scalar>(parts.fx, parts.fy, parts.cx, parts.cy, parts.skew),
        extrinsics_type(Rotation<Cam, World, Scalar>(detail::trusted, parts.r), Vector<Cam, Scalar>(parts.t)));
  }

  // The undistorted normalized coordinates of a pixel; throws if the iteration fails.
  Eigen::Matrix<Scalar, 2, 1> undistorted(const Pixel<Scalar>& pixel, const char* function) const {
    const Undistorted<Scalar> n = undistort(pixel);
    if (!n.converged) {
      detail::fail(std::string(function) + ": undistortion of the pixel did not converge");
    }
    return n.point;
  }
  static std::size_t store(const Pixel<Scalar>& px, Scalar& u, Scalar& v) {
    u = px.u();
    v = px.v();
    return px.is_valid() ? 1 : 0;
  }

  // Lens models the batched kernel runs in vector tiles (the others loop over project).
  static constexpr bool has_batched_lens =
      std::is_same_v<Distortion, RadialTangential<Scalar>> || std::is_same_v<Distortion, RationalThinPrism<Scalar>> ||
      std::is_same_v<Distortion, Fisheye<Scalar>> || detail::has_scaled_lens_formula<Distortion>::value;
  static constexpr bool has_batched_jacobians = has_batched_lens || !has_distortion;

  // project_with_jacobians of point(i) for i < n, written where `out` says; returns the valid.
  template <class PointAt>
  std::size_t jacobians_point_by_point(std::size_t n, const detail::JacobianOutputs<Scalar>& out, PointAt point) const {
    std::size_t valid = 0;
    const std::size_t pixel_step = out.planes != 0 ? 1 : 2;
    for (std::size_t i = 0; i < n; ++i) {
      const ProjectionJacobians<Cam, World, Scalar> j = project_with_jacobians(point(i));
      valid += j.pixel.is_valid() ? std::size_t{1} : std::size_t{0};
      if (out.u != nullptr) out.u[pixel_step * i] = j.pixel.u();
      if (out.v != nullptr) out.v[pixel_step * i] = j.pixel.v();
      const auto put = [&](Scalar* base, const auto& m) {
        if (base == nullptr) return;
        const int cols = static_cast<int>(m.cols());
        for (int e = 0; e < 2 * cols; ++e) {
          *detail::JacobianOutputs<Scalar>::entry(base, out.planes, std::size_t(2 * cols), i, std::size_t(e)) =
              m(e / cols, e % cols);
        }
      };
      put(out.point, j.J_pixel_point.matrix());
      put(out.pose, j.J_pixel_pose.matrix());
      put(out.intrinsics, j.J_pixel_intrinsics);
    }
    return valid;
  }

  // The projection through the lens model, step by step (rtf/camera/detail/project_point.hpp),
  // with rt the extrinsics' [R | t] row-major.
  detail::LensProjection<Scalar> through_lens(const Point<World, Scalar>& p, const Scalar* rt) const {
    return detail::project_through_lens(
        rt, k_.fx(), k_.fy(), k_.cx(), k_.cy(), k_.skew(),
        [this](const Eigen::Matrix<Scalar, 2, 1>& n) { return distortion_.distort(n); }, p.x(), p.y(), p.z());
  }
  detail::LensProjection<Scalar> through_lens(const Point<World, Scalar>& p) const {
    const Eigen::Matrix<Scalar, 3, 4, Eigen::RowMajor> rt = extrinsics_.matrix3x4();
    return through_lens(p, rt.data());
  }

  Intrinsics<Scalar> k_;
  extrinsics_type extrinsics_;
  Distortion distortion_;
  // K0 [R | t] and the principal point (project_point), what the projection without a lens
  // reads: derived from k_ and extrinsics_ once, here, rather than on every call.
  detail::PinholeRows<Scalar> rows_;
};

/// A camera's type from its parts, as the constructor takes them: rtf::Camera camera(K, T) is
/// a Camera<Cam, World, S>, rtf::Camera camera(K, T, lens) a Camera<Cam, World, Lens>.
template <class Cam, class World, class S>
Camera(const Intrinsics<S>&, const Transform<Cam, World, S>&) -> Camera<Cam, World, S>;
template <class Cam, class World, class S, class Lens>
Camera(const Intrinsics<S>&, const Transform<Cam, World, S>&, const Lens&) -> Camera<Cam, World, camera_model_t<Lens>>;

/// Exact equality of intrinsics, extrinsics and lens model.
template <class Cam, class World, class Model>
bool operator==(const Camera<Cam, World, Model>& a, const Camera<Cam, World, Model>& b) {
  return a.intrinsics() == b.intrinsics() && a.extrinsics() == b.extrinsics() && a.distortion() == b.distortion();
}
template <class Cam, class World, class Model>
bool operator!=(const Camera<Cam, World, Model>& a, const Camera<Cam, World, Model>& b) {
  return !(a == b);
}

/// Prints e.g. "Camera<Cam, World>(Intrinsics(fx 500, ...), centre Point<World>(0, 0, -4))", with
/// the lens after the intrinsics when there is one: "..., RadialTangential(k1 -0.28, ...), centre ...".
template <class Cam, class World, class Model>
std::ostream& operator<<(std::ostream& os, const Camera<Cam, World, Model>& c) {
  os << "Camera<" << frame_name<Cam>() << ", " << frame_name<World>() << ">(" << c.intrinsics();
  if constexpr (Camera<Cam, World, Model>::has_distortion) os << ", " << c.distortion();
  return os << ", centre " << c.center() << ")";
}

}  // namespace rtf
