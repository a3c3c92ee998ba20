// rtf/interop/ros.hpp with ROS 1's real message types (geometry_msgs): every conversion
// against the message's fields read back independently (Eigen's quaternion for rotations),
// the frame ids a stamped transform carries and checks, and the stamps' range.
#include <rtf/interop/ros.hpp>

#include <Eigen/Geometry>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

RTF_FRAME(Odom);
RTF_NAMED_FRAME(BaseLink, "base_link");

static_assert(rtf::frame_name<BaseLink>() == "base_link");

Eigen::Matrix3d rotation_of(const geometry_msgs::Quaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
}

rtf::TimePoint at_ns(std::int64_t ns) { return rtf::TimePoint(std::chrono::nanoseconds(ns)); }

// A rotation matrix through its quaternion and back: a few eps in each direction.
constexpr double round_trip = 16 * std::numeric_limits<double>::epsilon();

}  // namespace

TEST_CASE("ros: the README's conversions") {
  std::mt19937_64 rng(63);
  const rtf::Transform<Odom, BaseLink> T_odom_base(random_isometry(rng));
  const rtf::TimePoint stamp(std::chrono::seconds(1700000000));
  // --- begin README ros ---
  geometry_msgs::TransformStamped msg = rtf::ros::to_msg(T_odom_base, stamp);  // frame ids "Odom", "base_link"
  rtf::ros::StampedTransform<Odom, BaseLink> s = rtf::ros::from_msg<Odom, BaseLink>(msg);  // checks the ids
  geometry_msgs::Pose pose = rtf::ros::to_pose_msg(s.transform);                           // Base in Odom
  rtf::Rotation<Odom, BaseLink> R = rtf::ros::from_msg<Odom, BaseLink>(pose.orientation);
  std::array<double, 4> xyzw = R.to_xyzw();  // ROS's order; w >= 0
  // rtf::ros::from_msg<BaseLink, Odom>(msg) throws: the message is base_link in Odom
  // --- end README ros ---
  CHECK(msg.child_frame_id == "base_link");
  CHECK(s.stamp == stamp);
  CHECK(max_abs_diff(R.matrix(), T_odom_base.rotation().matrix()) < round_trip);
  CHECK(std::abs(xyzw[3] - pose.orientation.w) < round_trip);
  CHECK_THROWS_AS((rtf::ros::from_msg<BaseLink, Odom>(msg)), rtf::InvalidArgument);
}

TEST_CASE("ros: points and vectors go to their messages and back exactly") {
  const rtf::Point<World> p(1.5, -2.25, 1e-300);
  const geometry_msgs::Point m = rtf::ros::to_msg(p);
  CHECK((m.x == 1.5 && m.y == -2.25 && m.z == 1e-300));
  CHECK(rtf::ros::from_msg<World>(m) == p);
  const rtf::Vector<Odom> v(0.1, 0.2, -0.3);
  const geometry_msgs::Vector3 n = rtf::ros::to_msg(v);
  CHECK((n.x == 0.1 && n.y == 0.2 && n.z == -0.3));
  CHECK(rtf::ros::from_msg<Odom>(n) == v);
  // Float points widen to the message's doubles.
  const geometry_msgs::Point f = rtf::ros::to_msg(rtf::Point<World, float>(0.1f, 0.2f, 0.3f));
  CHECK(f.x == double(0.1f));
}

TEST_CASE("ros: a rotation's message is its canonical quaternion, and a message's is normalized") {
  std::mt19937_64 rng(60);
  for (int i = 0; i < 100; ++i) {
    const rtf::Rotation<Odom, BaseLink> r(random_isometry(rng).linear());
    const geometry_msgs::Quaternion m = rtf::ros::to_msg(r);
    const std::array<double, 4> xyzw = r.to_xyzw();
    CHECK((m.x == xyzw[0] && m.y == xyzw[1] && m.z == xyzw[2] && m.w == xyzw[3]));
    CHECK(m.w >= 0);
    CHECK(max_abs_diff(rotation_of(m), r.matrix()) < 1e-15);
    CHECK(max_abs_diff(rtf::ros::from_msg<Odom, BaseLink>(m).matrix(), r.matrix()) < round_trip);
  }
  geometry_msgs::Quaternion twice;  // a quarter turn about z, scaled by 2
  twice.z = 2 * std::sqrt(0.5);
  twice.w = 2 * std::sqrt(0.5);
  CHECK(max_abs_diff(rtf::ros::from_msg<Odom, BaseLink>(twice).matrix(), lecture_rz(pi / 2)) < 1e-15);
  // A message left at its default is all zeros: no rotation.
  const geometry_msgs::Quaternion zero;
  CHECK_THROWS_AS((rtf::ros::from_msg<Odom, BaseLink>(zero)), rtf::InvalidArgument);
}

TEST_CASE("ros: transforms and poses go to their messages and back") {
  std::mt19937_64 rng(61);
  for (int i = 0; i < 100; ++i) {
    const rtf::Transform<Odom, BaseLink> t(random_isometry(rng));
    const geometry_msgs::Transform m = rtf::ros::to_msg(t);
    CHECK((m.translation.x == t.translation().x() && m.translation.y == t.translation().y() &&
           m.translation.z == t.translation().z()));
    CHECK(max_abs_diff(rotation_of(m.rotation), t.rotation().matrix()) < 1e-15);
    CHECK(max_abs_diff(rtf::ros::from_msg<Odom, BaseLink>(m).matrix(), t.matrix()) < round_trip);

    const geometry_msgs::Pose pose = rtf::ros::to_pose_msg(t);
    CHECK((pose.position.x == t.translation().x() && pose.position.y == t.translation().y() &&
           pose.position.z == t.translation().z()));
    CHECK(max_abs_diff(rotation_of(pose.orientation), t.rotation().matrix()) < 1e-15);
    CHECK(max_abs_diff(rtf::ros::from_msg<Odom, BaseLink>(pose).matrix(), t.matrix()) < round_trip);
  }
}

TEST_CASE("ros: a stamped transform carries its frames' names and its stamp") {
  std::mt19937_64 rng(62);
  const rtf::Transform<Odom, BaseLink> t(random_isometry(rng));
  const std::int64_t ns = 1700000000123456789;
  const geometry_msgs::TransformStamped m = rtf::ros::to_msg(t, at_ns(ns));
  CHECK(m.header.frame_id == "Odom");
  CHECK(m.child_frame_id == "base_link");
  CHECK(m.header.stamp.sec == 1700000000u);
  CHECK(m.header.stamp.nsec == 123456789u);
  CHECK(max_abs_diff(rotation_of(m.transform.rotation), t.rotation().matrix()) < 1e-15);

  const rtf::ros::StampedTransform<Odom, BaseLink> back = rtf::ros::from_msg<Odom, BaseLink>(m);
  CHECK(back.stamp == at_ns(ns));
  CHECK(max_abs_diff(back.transform.matrix(), t.matrix()) < round_trip);
  const geometry_msgs::TransformStamped again = rtf::ros::to_msg(back);
  CHECK((again.header.stamp.sec == m.header.stamp.sec && again.header.stamp.nsec == m.header.stamp.nsec));

  // tf's old names with a leading '/' name the same frames; empty ids are not checked.
  geometry_msgs::TransformStamped old_names = m, no_names = m;
  old_names.header.frame_id = "/Odom";
  old_names.child_frame_id = "/base_link";
  no_names.header.frame_id.clear();
  no_names.child_frame_id.clear();
  CHECK(rtf::ros::from_msg<Odom, BaseLink>(old_names).stamp == at_ns(ns));
  CHECK(rtf::ros::from_msg<Odom, BaseLink>(no_names).stamp == at_ns(ns));
}

TEST_CASE("ros: a stamped transform of other frames is refused, naming both pairs") {
  const geometry_msgs::TransformStamped m = rtf::ros::to_msg(rtf::Transform<Odom, BaseLink>(), at_ns(5));
  CHECK(message_of([&] { rtf::ros::from_msg<BaseLink, Odom>(m); }) ==
        "rtf::ros::from_msg: the message is the pose of \"base_link\" in \"Odom\" (child_frame_id in frame_id), not "
        "of Odom in base_link: name the frames as the message does (RTF_NAMED_FRAME), or convert its .transform");
  geometry_msgs::TransformStamped other_child = m;
  other_child.child_frame_id = "camera";
  CHECK_THROWS_AS((rtf::ros::from_msg<Odom, BaseLink>(other_child)), rtf::InvalidArgument);
}

TEST_CASE("ros: stamps convert exactly within ROS 1's range, and are refused outside it") {
  for (std::int64_t ns : {std::int64_t(0), std::int64_t(999999999), std::int64_t(1000000000),
                          std::int64_t(4294967295) * 1000000000 + 999999999}) {
    CAPTURE(ns);
    CHECK(rtf::ros::from_ros_time(rtf::ros::to_ros_time(at_ns(ns))) == at_ns(ns));
  }
  CHECK(message_of([] { rtf::ros::to_ros_time(at_ns(-1)); }) ==
        "rtf::ros::to_ros_time: -1 ns since the epoch is outside ROS 1's time (0 to 2^32 s, unsigned)");
  CHECK_THROWS_AS(rtf::ros::to_ros_time(at_ns(std::int64_t(4294967296) * 1000000000)), rtf::InvalidArgument);
  // ROS normalizes nanoseconds past a second into the seconds; so does the conversion.
  ros::Time unnormalized;
  unnormalized.sec = 3;
  unnormalized.nsec = 1500000000;
  CHECK(rtf::ros::from_ros_time(unnormalized) == at_ns(4500000000));
}
