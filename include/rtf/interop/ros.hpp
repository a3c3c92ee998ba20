// rtf/interop/ros.hpp: rtf's points, vectors, rotations and transforms to and from ROS's
// geometry_msgs (ROS 1: geometry_msgs::Point, ...; Debian's libgeometry-msgs-dev), the frames
// given as types on the way in and taken from the types on the way out.
//
//   geometry_msgs::TransformStamped m = rtf::ros::to_msg(T_odom_base, stamp);  // frame ids from the frames
//   const auto s = rtf::ros::from_msg<Odom, Base>(m);  // checks m's frame ids name Odom and Base
//   tree.set(s.transform, s.stamp);
//
// A message's frame ids are compared with rtf::frame_name<F>(), the name RTF_FRAME gives a
// frame (its type's name) or RTF_NAMED_FRAME(BaseLink, "base_link") gives it. Optional: include
// it only with ROS's message headers on the include path; rtf.hpp does not. Header-only: the
// stamps are written field by field, so nothing of ROS is linked.
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Vector3.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/time.hpp"
#include "rtf/transform.hpp"

namespace rtf {
namespace detail {
/// A ROS frame id without the leading '/' of tf's old names, as tf2 reads it.
inline std::string_view ros_frame_id(std::string_view id) noexcept {
  if (!id.empty() && id.front() == '/') id.remove_prefix(1);
  return id;
}

/// A message with fields x, y, z (Point, Vector3) of a point's or a vector's coordinates.
template <class Message, class Coordinates>
Message xyz_message(const Coordinates& c) {
  Message m;
  m.x = static_cast<double>(c.x());
  m.y = static_cast<double>(c.y());
  m.z = static_cast<double>(c.z());
  return m;
}
}  // namespace detail

namespace ros {

/// A transform and the time it holds at, as a geometry_msgs::TransformStamped carries them.
template <class Parent, class Child>
struct StampedTransform {
  Transform<Parent, Child> transform;
  TimePoint stamp;
};

// -- Points and vectors ----------------------------------------------------------------

template <class F, class Scalar>
geometry_msgs::Point to_msg(const Point<F, Scalar>& p) {
  return rtf::detail::xyz_message<geometry_msgs::Point>(p);
}

template <class F, class Scalar>
geometry_msgs::Vector3 to_msg(const Vector<F, Scalar>& v) {
  return rtf::detail::xyz_message<geometry_msgs::Vector3>(v);
}

/// The message's point as a point of frame F.
template <class F>
Point<F> from_msg(const geometry_msgs::Point& m) {
  return Point<F>(m.x, m.y, m.z);
}

/// The message's vector as a vector of frame F.
template <class F>
Vector<F> from_msg(const geometry_msgs::Vector3& m) {
  return Vector<F>(m.x, m.y, m.z);
}

// -- Rotations ---------------------------------------------------------------------------

/// The rotation's unit quaternion (to_xyzw(): w >= 0, scipy's sign at w = 0).
template <class To, class From, class Scalar>
geometry_msgs::Quaternion to_msg(const Rotation<To, From, Scalar>& r) {
  const std::array<Scalar, 4> q = r.to_xyzw();
  geometry_msgs::Quaternion m;
  m.x = static_cast<double>(q[0]);
  m.y = static_cast<double>(q[1]);
  m.z = static_cast<double>(q[2]);
  m.w = static_cast<double>(q[3]);
  return m;
}

/// The message's quaternion as Rotation<To, From>: normalized, as Rotation::from_xyzw does; a
/// zero or non-finite one (a message left at its default, all zeros) throws
/// rtf::InvalidArgument.
template <class To, class From>
Rotation<To, From> from_msg(const geometry_msgs::Quaternion& m) {
  return Rotation<To, From>::from_xyzw(m.x, m.y, m.z, m.w);
}

// -- Transforms and poses ----------------------------------------------------------------

/// Transform<Parent, Child> (the pose of Child in Parent) as geometry_msgs::Transform.
template <class Parent, class Child, class Scalar>
geometry_msgs::Transform to_msg(const Transform<Parent, Child, Scalar>& t) {
  geometry_msgs::Transform m;
  m.translation = to_msg(t.translation());
  m.rotation = to_msg(t.rotation());
  return m;
}

/// The same transform as the pose of Child in Parent, geometry_msgs::Pose.
template <class Parent, class Child, class Scalar>
geometry_msgs::Pose to_pose_msg(const Transform<Parent, Child, Scalar>& t) {
  geometry_msgs::Pose m;
  m.position = to_msg(t.origin());
  m.orientation = to_msg(t.rotation());
  return m;
}

template <class Parent, class Child>
Transform<Parent, Child> from_msg(const geometry_msgs::Transform& m) {
  return Transform<Parent, Child>(from_msg<Parent, Child>(m.rotation), from_msg<Parent>(m.translation));
}

/// A pose message, the pose of Child in Parent, as Transform<Parent, Child>.
template <class Parent, class Child>
Transform<Parent, Child> from_msg(const geometry_msgs::Pose& m) {
  const Point<Parent> position = from_msg<Parent>(m.position);
  return Transform<Parent, Child>(from_msg<Parent, Child>(m.orientation),
                                  Vector<Parent>(position.x(), position.y(), position.z()));
}

// -- Stamps and stamped transforms ---------------------------------------------------------

/// A stamp as ROS 1's time (unsigned seconds and nanoseconds since the epoch). A stamp before
/// the epoch or past 2106 has none: rtf::InvalidArgument.
inline ::ros::Time to_ros_time(TimePoint stamp) {
  const std::int64_t ns = stamp.time_since_epoch().count();
  constexpr std::int64_t per_second = 1000000000;
  if (ns < 0 || ns / per_second > std::int64_t(std::numeric_limits<std::uint32_t>::max())) {
    rtf::detail::fail("rtf::ros::to_ros_time: " + std::to_string(ns) +
                      " ns since the epoch is outside ROS 1's time (0 to 2^32 s, unsigned)");
  }
  ::ros::Time t;
  t.sec = static_cast<std::uint32_t>(ns / per_second);
  t.nsec = static_cast<std::uint32_t>(ns % per_second);
  return t;
}

/// ROS 1's time as a stamp (nanoseconds above 10^9, which ROS normalizes, carry into the seconds).
inline TimePoint from_ros_time(const ::ros::Time& t) {
  return TimePoint(std::chrono::seconds(t.sec) + std::chrono::nanoseconds(t.nsec));
}

/// The transform of Child in Parent at `stamp`: header.frame_id names Parent and
/// child_frame_id names Child (rtf::frame_name).
template <class Parent, class Child, class Scalar>
geometry_msgs::TransformStamped to_msg(const Transform<Parent, Child, Scalar>& t, TimePoint stamp) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = to_ros_time(stamp);
  m.header.frame_id = std::string(frame_name<Parent>());
  m.child_frame_id = std::string(frame_name<Child>());
  m.transform = to_msg(t);
  return m;
}

template <class Parent, class Child>
geometry_msgs::TransformStamped to_msg(const StampedTransform<Parent, Child>& s) {
  return to_msg(s.transform, s.stamp);
}

/// The message's transform and stamp, as the pose of Child in Parent. Its header.frame_id must
/// name Parent and its child_frame_id Child (rtf::frame_name, a leading '/' ignored), or be
/// empty (then it is not checked); otherwise rtf::InvalidArgument names both pairs. To take a
/// message whose ids name the frames otherwise, name the frames as the message does
/// (RTF_NAMED_FRAME) or convert its .transform.
template <class Parent, class Child>
StampedTransform<Parent, Child> from_msg(const geometry_msgs::TransformStamped& m) {
  const std::string_view parent = rtf::detail::ros_frame_id(m.header.frame_id);
  const std::string_view child = rtf::detail::ros_frame_id(m.child_frame_id);
  if ((!parent.empty() && parent != frame_name<Parent>()) || (!child.empty() && child != frame_name<Child>())) {
    rtf::detail::fail("rtf::ros::from_msg: the message is the pose of \"" + std::string(child) + "\" in \"" +
                      std::string(parent) + "\" (child_frame_id in frame_id), not of " +
                      std::string(frame_name<Child>()) + " in " + std::string(frame_name<Parent>()) +
                      ": name the frames as the message does (RTF_NAMED_FRAME), or convert its .transform");
  }
  return {from_msg<Parent, Child>(m.transform), from_ros_time(m.header.stamp)};
}

}  // namespace ros
}  // namespace rtf
