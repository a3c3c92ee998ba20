// rtf/projective/affine.hpp: Affine<To, From, S, Dim>, a general affine map x -> A x + b
// (scaling, shear, reflection, rotation, translation), frame-tagged, in the plane or space.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <optional>
#include <ostream>
#include <type_traits>

#include "rtf/detail/invertible.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/projective/homogeneous.hpp"
#include "rtf/rotation.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/tolerance.hpp"
#include "rtf/transform.hpp"
#include "rtf/transform2.hpp"

namespace rtf {

/// An affine map p_To = A p_From + b of dimension Dim (2 or 3), A any matrix, b a
/// translation: scaling, shear, reflection, translation, rotation and their products
/// (Hartley & Zisserman, Multiple View Geometry, 2.4.3). Points get A p + b, free
/// vectors only A v, homogeneous points (x, w) -> (A x + b w, w): points at infinity stay
/// at infinity. Stored as the Dim x (Dim + 1) matrix [A b].
template <class To, class From, class Scalar = double, int Dim = 3>
class Affine {
  static_assert(Dim == 2 || Dim == 3, "rtf: affine maps are of the plane (2) or of space (3)");

 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  static constexpr int dimension = Dim;
  static constexpr detail::product_family family = detail::product_family::affine;
  using linear_type = Eigen::Matrix<Scalar, Dim, Dim>;
  using translation_type = Eigen::Matrix<Scalar, Dim, 1>;
  using affine_matrix_type = Eigen::Matrix<Scalar, Dim, Dim + 1>;
  using matrix_type = Eigen::Matrix<Scalar, Dim + 1, Dim + 1>;
  using rotation_type = typename detail::space<Dim>::template rotation<To, From, Scalar>;
  using transform_type = typename detail::space<Dim>::template transform<To, From, Scalar>;

  /// The identity.
  Affine() : m_(affine_matrix_type::Identity()) {}
  /// From the linear part A and the translation b. Throws rtf::InvalidArgument if an
  /// entry is not finite.
  template <class D1, class D2>
  Affine(const Eigen::MatrixBase<D1>& linear, const Eigen::MatrixBase<D2>& translation) {
    m_ << linear, translation;
    check_finite();
  }
  /// From [A b] (Dim x (Dim + 1)) or the homogeneous [A b; 0 1] ((Dim + 1) x (Dim + 1),
  /// whose last row must be (0 ... 0 1) exactly). Throws rtf::InvalidArgument otherwise.
  template <class Derived>
  explicit Affine(const Eigen::MatrixBase<Derived>& m) {
    if constexpr (Derived::RowsAtCompileTime == Dim + 1) {
      static_assert(Derived::ColsAtCompileTime == Dim + 1, "rtf: an Affine is built from [A b] or [A b; 0 1]");
      Eigen::Matrix<Scalar, 1, Dim + 1> last = Eigen::Matrix<Scalar, 1, Dim + 1>::Zero();
      last(Dim) = Scalar(1);
      if (!(m.template bottomRows<1>() == last)) {
        detail::fail(
            "rtf::Affine: the last row of a homogeneous affine matrix must be (0 ... 0 1); "
            "a general one is a Projective");
      }
      m_ = m.template topRows<Dim>();
    } else {
      static_assert(Derived::RowsAtCompileTime == Dim && Derived::ColsAtCompileTime == Dim + 1,
                    "rtf: an Affine is built from [A b] or [A b; 0 1]");
      m_ = m;
    }
    check_finite();
  }
  /// Every rotation and rigid transform is an affine map (freely, no check needed).
  explicit Affine(const rotation_type& r) { m_ << r.matrix(), translation_type::Zero(); }
  explicit Affine(const transform_type& t) { m_ << t.rotation().matrix(), t.translation().eigen(); }
  template <class OtherTo, class OtherFrom, class OtherScalar, int OtherDim>
  Affine(const Affine<OtherTo, OtherFrom, OtherScalar, OtherDim>&) {
    static_assert(detail::dimensions_must_match<Dim, OtherDim, OtherTo>::value);
    static_assert(detail::frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Affine identity() { return Affine(); }

  // -- The basic transformations (each a map of one frame, To = From) -----------------

  /// Isotropic scaling by s about the origin.
  static Affine scaling(Scalar s) { return Affine(linear_type(linear_type::Identity() * s), translation_type::Zero()); }
  /// Anisotropic scaling by factors[i] along axis i.
  template <class Derived>
  static Affine scaling(const Eigen::MatrixBase<Derived>& factors) {
    return Affine(linear_type(translation_type(factors).asDiagonal()), translation_type::Zero());
  }
  /// Shear: coordinate `target` gains factor times coordinate `source` (target != source),
  /// the others unchanged. In 2-D, shear(0, 1, sh_x) is X' = X + sh_x Y,
  /// Y' = Y; in 3-D, e.g. shear(0, 2, k) is x' = x + k z.
  static Affine shear(int target, int source, Scalar factor) {
    if (target < 0 || target >= Dim || source < 0 || source >= Dim || target == source) {
      detail::fail("rtf::Affine::shear: target and source must be different coordinate indices");
    }
    linear_type a = linear_type::Identity();
    a(target, source) = factor;
    return Affine(a, translation_type::Zero());
  }
  /// Reflection across the coordinate hyperplane perpendicular to axis `axis` (through
  /// the origin): that coordinate changes sign. In 2-D, axis 1 reflects about the x axis.
  static Affine reflection_across_axis_plane(int axis) {
    if (axis < 0 || axis >= Dim) detail::fail("rtf::Affine::reflection_across_axis_plane: no such axis");
    linear_type a = linear_type::Identity();
    a(axis, axis) = Scalar(-1);
    return Affine(a, translation_type::Zero());
  }
  /// Reflection across the line (2-D) or plane (3-D) through `point` with normal
  /// `normal`: x -> x - 2 n (n . (x - p)) with n = normal / |normal|. Throws for a zero or
  /// non-finite normal.
  static Affine reflection(const point_t<From, Scalar, Dim>& point, const vector_t<From, Scalar, Dim>& normal) {
    return detail::value_or_fail(reflection_verdict(point, normal));
  }
  /// As reflection, but std::nullopt for a zero or non-finite normal.
  static std::optional<Affine> try_reflection(const point_t<From, Scalar, Dim>& point,
                                              const vector_t<From, Scalar, Dim>& normal) {
    return reflection_verdict(point, normal).value;
  }
  /// Translation by d.
  template <class Derived>
  static Affine from_translation(const Eigen::MatrixBase<Derived>& d) {
    return Affine(linear_type::Identity(), translation_type(d));
  }

  // -- Access ----------------------------------------------------------------------------

  /// The Dim x (Dim + 1) matrix [A b].
  const affine_matrix_type& affine_matrix() const noexcept { return m_; }
  /// The homogeneous (Dim + 1) x (Dim + 1) matrix [A b; 0 1].
  matrix_type matrix() const {
    matrix_type h = matrix_type::Identity();
    h.template topRows<Dim>() = m_;
    return h;
  }
  linear_type linear() const { return m_.template leftCols<Dim>(); }
  translation_type translation() const { return m_.col(Dim); }

  /// The inverse map [A^-1, -A^-1 b]. Throws rtf::InvalidArgument if A is singular.
  Affine<From, To, Scalar, Dim> inverse() const {
    return inverse_from(detail::inverse_or_fail(linear(), "rtf::Affine::inverse"));
  }
  /// As inverse, but std::nullopt for a singular A.
  std::optional<Affine<From, To, Scalar, Dim>> try_inverse() const {
    const auto inv = detail::inverse_if_regular(linear());
    if (!inv) return std::nullopt;
    return inverse_from(*inv);
  }

  /// The rigid transform this is, if A is a rotation (within `tolerance`); else
  /// rtf::InvalidArgument naming the defect (scaling, shear or reflection).
  transform_type to_transform(Scalar tolerance = default_tolerance<Scalar>()) const {
    return transform_type::from_matrix(matrix(), tolerance);
  }
  std::optional<transform_type> try_to_transform(Scalar tolerance = default_tolerance<Scalar>()) const {
    return transform_type::try_from_matrix(matrix(), tolerance);
  }

  /// The same map in another scalar type.
  template <class NewScalar>
  Affine<To, From, NewScalar, Dim> cast() const {
    return Affine<To, From, NewScalar, Dim>(Eigen::Matrix<NewScalar, Dim, Dim + 1>(m_.template cast<NewScalar>()));
  }
  /// x = x * map, for a map of the From frame.
  template <class RightTo, class RightFrom, class RightScalar>
  Affine& operator*=(const Affine<RightTo, RightFrom, RightScalar, Dim>& map) {
    if constexpr (detail::compound_must_keep_frames<To, From, RightTo, RightFrom>::value &&
                  detail::scalars_must_match<Scalar, RightScalar>::value) {
      *this = *this * map;
    }
    return *this;
  }

  template <class NewTo, class NewFrom>
  Affine<NewTo, NewFrom, Scalar, Dim> relabel() const {
    return Affine<NewTo, NewFrom, Scalar, Dim>(m_);
  }
  /// True if every entry of [A b] differs by at most tolerance * max(1, |entries|).
  bool is_approx(const Affine& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    const Scalar scale = max(Scalar(1), max(m_.cwiseAbs().maxCoeff(), other.m_.cwiseAbs().maxCoeff()));
    return (m_ - other.m_).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

 private:
  static detail::Verdict<Affine> reflection_verdict(const point_t<From, Scalar, Dim>& point,
                                                    const vector_t<From, Scalar, Dim>& normal) {
    const Scalar length = normal.norm();
    if (!normal.eigen().allFinite() || !(length > Scalar(0))) {
      return detail::invalid<Affine>("rtf::Affine::reflection", "the normal is zero or not finite");
    }
    const translation_type n = normal.eigen() / length;
    const linear_type a = linear_type::Identity() - Scalar(2) * n * n.transpose();
    return detail::valid(Affine(a, translation_type(Scalar(2) * n * n.dot(point.eigen()))));
  }
  Affine<From, To, Scalar, Dim> inverse_from(const linear_type& inv) const {
    return Affine<From, To, Scalar, Dim>(inv, translation_type(-(inv * translation())));
  }
  void check_finite() const {
    if (!m_.allFinite()) detail::fail("rtf::Affine: the matrix has a NaN or Inf entry");
  }
  affine_matrix_type m_;
};

template <class To, class From, class Scalar = double>
using Affine2 = Affine<To, From, Scalar, 2>;
template <class To, class From, class Scalar = double>
using Affine3 = Affine<To, From, Scalar, 3>;

/// Affine<A, B> * Affine<B, C> -> Affine<A, C>: [A1 A2, A1 b2 + b1].
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
Affine<A, D, S1, D1> operator*(const Affine<A, B, S1, D1>& left, const Affine<C, D, S2, D2>& right) {
  constexpr bool ok = detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    using Out = Affine<A, D, S1, D1>;
    return Out(typename Out::linear_type(left.linear() * right.linear()),
               typename Out::translation_type(left.linear() * right.translation() + left.translation()));
  } else {
    return {};
  }
}

/// Affine<A, B> applied to a point of B (A p + b) or a free vector of B (A v).
template <class A, class B, class S1, int D1, template <class, class> class Self, class F, class S2, int D2>
Self<A, S1> operator*(const Affine<A, B, S1, D1>& map, const detail::Coordinates<Self, F, S2, D2>& x) {
  constexpr bool ok = detail::map_must_act<B, F, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    using E = Eigen::Matrix<S1, D1, 1>;
    if constexpr (Self<F, S2>::is_position) {
      return Self<A, S1>(E(map.linear() * x.eigen() + map.translation()));
    } else {
      return Self<A, S1>(E(map.linear() * x.eigen()));
    }
  } else {
    return {};
  }
}

/// Affine<A, B> applied to a homogeneous point of B: (x, w) -> (A x + b w, w).
template <class A, class B, class S1, int D1, class F, class S2, int D2>
Homogeneous<A, S1, D1> operator*(const Affine<A, B, S1, D1>& map, const Homogeneous<F, S2, D2>& h) {
  constexpr bool ok = detail::map_must_act<B, F, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Homogeneous<A, S1, D1>(typename Homogeneous<A, S1, D1>::eigen_type(map.matrix() * h.eigen()));
  } else {
    return {};
  }
}

/// Exact equality of [A b] (use is_approx for computed maps).
template <class To, class From, class S, int Dim>
bool operator==(const Affine<To, From, S, Dim>& a, const Affine<To, From, S, Dim>& b) {
  return a.affine_matrix() == b.affine_matrix();
}
template <class To, class From, class S, int Dim>
bool operator!=(const Affine<To, From, S, Dim>& a, const Affine<To, From, S, Dim>& b) {
  return !(a == b);
}

/// Prints "Affine<To, From>" and the homogeneous matrix.
template <class To, class From, class S, int Dim>
std::ostream& operator<<(std::ostream& os, const Affine<To, From, S, Dim>& a) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Affine<" << frame_name<To>() << ", " << frame_name<From>() << ">\n" << a.matrix().format(format);
}

}  // namespace rtf
