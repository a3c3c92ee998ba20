// interop: rtf types to and from Eigen's Isometry3d, Quaternion and AngleAxis, OpenCV's
// rvec/tvec camera pose convention, and ROS-style T_target_source names.
#include <Eigen/Geometry>
#include <rtf/rtf.hpp>

#include <cstdio>

RTF_FRAME(World);   // ROS: "map" or "odom"
RTF_FRAME(Robot);   // ROS: "base_link"
RTF_FRAME(Camera);  // ROS: "camera_optical_frame" (x right, y down, z forward, as OpenCV)

int main() {
  bool ok = true;
  const auto check = [&ok](bool condition, const char* what) {
    std::printf("%-58s %s\n", what, condition ? "ok" : "FAILED");
    ok = ok && condition;
  };

  // ROS names a transform T_target_source (tf2's lookupTransform(target, source)): it maps
  // coordinates in `source` to `target`, which is rtf's Transform<Target, Source>.
  const rtf::Transform<World, Robot> T_world_robot(rtf::Rotation<World, Robot>::from_euler<rtf::rpy>(0.0, 0.0, 0.7),
                                                   rtf::Vector<World>(2.0, 1.0, 0.0));

  // Eigen: explicit conversions both ways; Isometry3d input is checked (Eigen does not
  // guarantee its linear part is a rotation).
  const Eigen::Isometry3d iso = T_world_robot.to_isometry();
  const rtf::Transform<World, Robot> back(iso);
  check(back.is_approx(T_world_robot), "Transform -> Eigen::Isometry3d -> Transform");

  const Eigen::Quaterniond q = T_world_robot.rotation().to_quaternion();  // Hamilton, w >= 0
  check(rtf::Rotation<World, Robot>::from_quaternion(q).is_approx(T_world_robot.rotation()),
        "Rotation -> Eigen::Quaterniond -> Rotation");
  // ROS messages store quaternions x, y, z, w: the factory says so in its name.
  const auto from_msg = rtf::Rotation<World, Robot>::from_xyzw(q.x(), q.y(), q.z(), q.w());
  check(from_msg.is_approx(T_world_robot.rotation()), "geometry_msgs/Quaternion (x, y, z, w) -> Rotation");

  const auto aa = static_cast<Eigen::AngleAxisd>(T_world_robot.rotation());
  check(rtf::Rotation<World, Robot>(aa).is_approx(T_world_robot.rotation()),
        "Rotation -> Eigen::AngleAxisd -> Rotation");

  // OpenCV describes a camera by rvec, tvec: x_cam = R(rvec) x_world + tvec, i.e. the
  // extrinsics Transform<Camera, World>, with rvec its rotation vector (cv::Rodrigues).
  const rtf::Transform<Robot, Camera> T_robot_camera(
      rtf::Rotation<Robot, Camera>::from_matrix((Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished()),
      rtf::Vector<Robot>(0.2, 0.0, 0.5));  // camera looking along the robot's x axis
  const rtf::Transform<Camera, World> extrinsics = (T_world_robot * T_robot_camera).inverse();
  const Eigen::Vector3d rvec = extrinsics.rotation().to_rotation_vector();
  const Eigen::Vector3d tvec = extrinsics.translation().eigen();
  std::printf("OpenCV rvec = (%.6f, %.6f, %.6f), tvec = (%.6f, %.6f, %.6f)\n", rvec.x(), rvec.y(), rvec.z(), tvec.x(),
              tvec.y(), tvec.z());
  const rtf::Transform<Camera, World> from_opencv(rtf::Rotation<Camera, World>::from_rotation_vector(rvec),
                                                  rtf::Vector<Camera>(tvec));
  check(from_opencv.is_approx(extrinsics, 1e-12), "extrinsics -> OpenCV (rvec, tvec) -> extrinsics");

  // A point one metre ahead of the camera is in front of it (z > 0 in the optical frame).
  const rtf::Point<World> ahead = (T_world_robot * T_robot_camera) * rtf::Point<Camera>(0, 0, 1);
  check((from_opencv * ahead).z() > 0, "a point ahead of the camera has camera z > 0");

  std::printf("%s\n", ok ? "interop ok" : "interop FAILED");
  return ok ? 0 : 1;
}
