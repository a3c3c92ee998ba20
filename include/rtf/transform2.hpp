// rtf/transform2.hpp: Transform2<To, From>, a rigid motion of the plane (element of SE(2)),
// p_To = R p_From + d; the plane's counterpart of Transform.
#pragma once

#include <Eigen/Core>

#include <string_view>

#include "rtf/detail/transform_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation2.hpp"

namespace rtf {

/// A rigid motion of the plane, element of SE(2): p_To = R p_From + d, the homogeneous
/// 3x3 matrix [R d; 0 0 1]. Equally the pose of frame From in the plane of To. Stored as
/// a Rotation2 and a Vector2 (6 scalars). Composition follows the frames exactly as for
/// Transform (rtf/detail/transform_base.hpp holds what the two share).
template <class To, class From, class Scalar>
class Transform2 : public detail::TransformBase<To, From, Scalar, 2> {
  using Base = detail::TransformBase<To, From, Scalar, 2>;

 public:
  using typename Base::rotation_type;
  using typename Base::translation_type;
  static constexpr std::string_view kind_name = "Transform2";

  /// The identity.
  Transform2() = default;
  /// Rotation R followed by translation d (in To).
  Transform2(const rotation_type& rotation, const translation_type& translation) : Base(rotation, translation) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  Transform2(detail::trusted_t, const typename Base::rotation_matrix_type& r,
             const typename Base::translation_vector_type& d) noexcept
      : Base(detail::trusted, r, d) {}
  Transform2(detail::trusted_t, const detail::RigidParts<Scalar, 2>& parts) noexcept : Base(detail::trusted, parts) {}
  /// A pure rotation (d = 0).
  explicit Transform2(const rotation_type& rotation) : Base(rotation, translation_type()) {}
  /// From a 3x3 homogeneous matrix, checked like from_matrix (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Transform2(const Eigen::MatrixBase<Derived>& h) : Transform2(Base::from_matrix(h)) {}
  /// Transforms of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Transform2(const Transform2<OtherTo, OtherFrom, OtherScalar>& other) : Base(other) {}
};

/// Frame-free aliases, on rtf::DefaultFrame.
using Transform2d = Transform2<DefaultFrame, DefaultFrame, double>;
using Transform2f = Transform2<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
