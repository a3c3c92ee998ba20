// rtf/transform.hpp: Transform<To, From>, a rigid motion (element of SE(3)), p_To = R p_From + d,
// with exp and log along the screw.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string_view>

#include "rtf/detail/so3.hpp"
#include "rtf/detail/transform_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"

namespace rtf {

/// A rigid motion, element of SE(3) = R^3 x SO(3), mapping coordinates in `From` to
/// coordinates in `To`: p_To = R p_From + d, the homogeneous transformation
/// H_From^To = [R d; 0 1] (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control,
/// 2.7). Equally, the pose of frame From in To: rotation() holds From's axes in To (the
/// n, s, a of Spong et al.) and translation() the position of From's origin in To.
///
/// Stored as a Rotation and a translation Vector, nothing else: sizeof is 12 scalars.
/// Composition follows the frames, `Transform<A, B> * Transform<B, C> -> Transform<A, C>`,
/// so a motion about the current (body) frame, Transform<Body, Body>, can only be
/// post-multiplied onto a pose Transform<World, Body>, and one about the fixed frame,
/// Transform<World, World>, only pre-multiplied (rtf/detail/transform_base.hpp holds what
/// Transform shares with Transform2).
template <class To, class From, class Scalar>
class Transform : public detail::TransformBase<To, From, Scalar, 3> {
  using Base = detail::TransformBase<To, From, Scalar, 3>;

 public:
  using typename Base::rotation_type;
  using typename Base::translation_type;
  using isometry_type = Eigen::Transform<Scalar, 3, Eigen::Isometry>;
  /// Twists are ordered (rho, omega): translational part first, then rotational.
  using twist_type = Eigen::Matrix<Scalar, 6, 1>;
  static constexpr std::string_view kind_name = "Transform";

  /// The identity.
  Transform() = default;
  /// Rotation R followed by translation d (in To): p_To = R p_From + d.
  Transform(const rotation_type& rotation, const translation_type& translation) : Base(rotation, translation) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  Transform(detail::trusted_t, const typename Base::rotation_matrix_type& r,
            const typename Base::translation_vector_type& d) noexcept
      : Base(detail::trusted, r, d) {}
  Transform(detail::trusted_t, const detail::RigidParts<Scalar, 3>& parts) noexcept : Base(detail::trusted, parts) {}
  /// A pure rotation (d = 0).
  explicit Transform(const rotation_type& rotation) : Base(rotation, translation_type()) {}
  /// From a 4x4 homogeneous matrix, checked like `from_matrix` (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Transform(const Eigen::MatrixBase<Derived>& h) : Transform(Base::from_matrix(h)) {}
  /// From an Eigen isometry, checked like `from_matrix`: Eigen's Isometry type does not
  /// guarantee that its linear part is a rotation.
  explicit Transform(const isometry_type& isometry) : Transform(Base::from_matrix(isometry.matrix())) {}
  /// Transforms of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Transform(const Transform<OtherTo, OtherFrom, OtherScalar>& other) : Base(other) {}

  /// exp of se(3): for the twist (rho, omega), R = exp(omega) and d = J_l(omega) rho with
  /// J_l the left Jacobian of SO(3) (so3_left_jacobian; Taylor series near 0). The rigid
  /// motion of a screw: rotation by |omega| about the axis omega, with translation
  /// (Barfoot, State Estimation for Robotics, 7.1.3). Unchecked, for optimizers: NaN or
  /// Inf components propagate as NaN.
  template <class Derived>
  static Transform exp(const Eigen::MatrixBase<Derived>& twist) {
    static_assert(Derived::SizeAtCompileTime == 6, "rtf: Transform::exp takes a 6-vector twist (rho, omega)");
    const twist_type xi = twist;
    const Eigen::Matrix<Scalar, 3, 1> rho = xi.template head<3>();
    const Eigen::Matrix<Scalar, 3, 1> omega = xi.template tail<3>();
    return Transform(rotation_type::exp(omega),
                     translation_type(Eigen::Matrix<Scalar, 3, 1>(detail::so3_left_jacobian(omega) * rho)));
  }

  /// log of SE(3): the twist (rho, omega) with omega = log(R) (|omega| in [0, pi], exact
  /// near 0 and pi) and rho = J_l(omega)^-1 d.
  twist_type log() const {
    const Eigen::Matrix<Scalar, 3, 1> omega = this->rotation().to_rotation_vector();
    twist_type xi;
    xi << detail::so3_left_jacobian_inverse(omega) * this->translation().eigen(), omega;
    return xi;
  }

  /// The top 3x4 block [R d].
  Eigen::Matrix<Scalar, 3, 4> matrix3x4() const {
    Eigen::Matrix<Scalar, 3, 4> m;
    m << this->rotation().matrix(), this->translation().eigen();
    return m;
  }

  /// From's axes written in To: the n, s, a columns of H.
  Vector<To, Scalar> x_axis() const { return this->rotation().x_axis(); }
  Vector<To, Scalar> y_axis() const { return this->rotation().y_axis(); }
  Vector<To, Scalar> z_axis() const { return this->rotation().z_axis(); }

  /// Eigen's isometry with the same matrix.
  explicit operator isometry_type() const { return to_isometry(); }
  isometry_type to_isometry() const {
    isometry_type iso = isometry_type::Identity();
    iso.linear() = this->rotation().matrix();
    iso.translation() = this->translation().eigen();
    return iso;
  }
};

/// Frame-free aliases, all on rtf::DefaultFrame.
using Transform3d = Transform<DefaultFrame, DefaultFrame, double>;
using Transform3f = Transform<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
