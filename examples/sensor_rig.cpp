// sensor_rig: a vehicle's frames as a FrameTree: the world, the odometry frame, the vehicle
// driving a circle (wheel odometry at 50 Hz), a lidar on a fixed mount and a camera on a
// panning mast (its joint at 20 Hz, in a DH link). A lidar scan arrives stamped between the
// odometry and mast updates; its points are brought into the camera image through
// tree.get<Camera, Lidar>(stamp), each moving edge interpolated at the scan's time.
#include <rtf/camera/batched.hpp>  // Camera::project of a batch of points
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

RTF_FRAME(World);
RTF_FRAME(Odom);
RTF_FRAME(Vehicle);  // x forward, y left, z up (ROS base_link)
RTF_FRAME(Lidar);    // the lidar's own axes, as its driver gives its points
RTF_FRAME(Mast);     // the pan joint's frame: z up, turning the camera
RTF_FRAME(Camera);   // optical frame: x right, y down, z forward

using Rig = rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Vehicle>, rtf::Edge<Vehicle, Lidar>,
                           rtf::DynamicEdge<Vehicle, Mast>, rtf::Edge<Mast, Camera>>;

namespace {

using std::chrono::milliseconds;
constexpr double speed = 2.0;  // m/s, driving a circle of radius 10 m, counter-clockwise
constexpr double radius = 10.0;
constexpr double pan_rate = 0.5;  // rad/s, the mast turning left

double seconds_since(rtf::TimePoint t0, rtf::TimePoint t) { return std::chrono::duration<double>(t - t0).count(); }

/// The vehicle on its circle at time s: at angle speed s / radius about the circle's centre
/// (0, radius), heading along the tangent.
rtf::Transform<Odom, Vehicle> vehicle_at(double s) {
  const double angle = speed * s / radius;
  return (rtf::trans<Odom>(rtf::Vector<Odom>(radius * std::sin(angle), radius * (1 - std::cos(angle)), 0.0)) *
          rtf::rot_z<Odom>(angle))
      .relabel<Odom, Vehicle>();
}

}  // namespace

int main() {
  bool ok = true;
  const auto check = [&ok](bool condition, const char* what) {
    std::printf("%-66s %s\n", what, condition ? "ok" : "FAILED");
    ok = ok && condition;
  };

  Rig rig(rtf::History{256, std::chrono::seconds(5)});
  // Static edges, set once: the odometry frame in the world, the two mounts on the vehicle.
  rig.set((rtf::trans<World>(rtf::Vector<World>(100.0, -20.0, 0.0)) * rtf::rot_z<World>(0.25)).relabel<World, Odom>());
  rig.set(rtf::Transform<Vehicle, Lidar>(rtf::Rotation<Vehicle, Lidar>::identity(), rtf::Vector<Vehicle>(1.2, 0, 1.8)));
  // The camera 0.3 m up the mast, looking along the mast's x: optical z = mast x, optical x = -mast y.
  rig.set(rtf::Transform<Mast, Camera>(
      rtf::Rotation<Mast, Camera>::from_matrix((Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished()),
      rtf::Vector<Mast>(0, 0, 0.3)));
  // The pan joint: a revolute DH link 1.5 m above the vehicle's origin (theta = pan angle).
  const rtf::DhLink<Vehicle, Mast> pan(1.5, 0.0, 0.0);

  // Two seconds of updates, odometry every 20 ms and the mast every 50 ms, each stream
  // arriving with its own latency (the mast's updates come in pairs, the later first).
  const rtf::TimePoint t0(std::chrono::seconds(1700000000));
  for (int i = 0; i <= 100; ++i) rig.set(vehicle_at(0.02 * i), t0 + milliseconds(20 * i));
  for (int i = 0; i <= 40; i += 2) {
    rig.set(pan(pan_rate * 0.05 * (i + 1)), t0 + milliseconds(50 * (i + 1)));
    rig.set(pan(pan_rate * 0.05 * i), t0 + milliseconds(50 * i));
  }

  // A lidar scan stamped 1.234 s in, between updates of both moving edges.
  const rtf::TimePoint scan_time = t0 + milliseconds(1234);
  Eigen::Matrix<double, 3, 4> xyz;
  xyz << 6, 10, 16, 5,  // ahead and to the left, where the mast has turned the camera
      4, 6, 12, 3.5,    //
      -1.5, -1.0, 0.5, -1.6;
  const rtf::Points<Lidar> scan(xyz);
  const rtf::Transform<Camera, Lidar> T_camera_lidar = rig.get<Camera, Lidar>(scan_time);
  const rtf::Camera<Camera, Lidar> camera(rtf::Intrinsics<double>(600, 600, 320, 240), T_camera_lidar);
  const rtf::Pixels<double> pixels = camera.project(scan);
  for (Eigen::Index k = 0; k < xyz.cols(); ++k) {
    std::printf("lidar point %ld at (%5.1f, %5.1f, %5.1f) -> pixel (%7.2f, %7.2f)\n", static_cast<long>(k),
                scan.eigen()(0, k), scan.eigen()(1, k), scan.eigen()(2, k), pixels.eigen()(0, k), pixels.eigen()(1, k));
  }

  // The same transform by hand: the edges at the scan's time, each moving one computed from
  // its motion (both move at constant rates, so interpolation between updates is exact for
  // the mast and for the vehicle's rotation; its position is interpolated along the chord of
  // the arc, 0.02 mm from it at most between updates 4 cm apart).
  const double s = seconds_since(t0, scan_time);
  const rtf::Transform<Camera, Lidar> by_hand =
      rig.get<Mast, Camera>().inverse() * pan(pan_rate * s).inverse() * rig.get<Vehicle, Lidar>();
  check(T_camera_lidar.rotation().is_approx(by_hand.rotation(), 1e-12), "camera <- lidar rotation at the scan's stamp");
  check((T_camera_lidar.translation() - by_hand.translation()).norm() < 1e-12,
        "camera <- lidar translation at the scan's stamp");
  // Through the world: the vehicle's pose interpolated between its two updates around 1.234 s.
  const rtf::Transform<World, Vehicle> world_vehicle = rig.get<World, Vehicle>(scan_time);
  const rtf::Transform<World, Vehicle> on_the_arc = rig.get<World, Odom>() * vehicle_at(s);
  check((world_vehicle.translation() - on_the_arc.translation()).norm() < 1e-4,
        "vehicle in the world within 0.1 mm of its arc between updates");
  check(world_vehicle.rotation().is_approx(on_the_arc.rotation(), 1e-12), "vehicle heading interpolated exactly");
  // Every point lands in the 640 x 480 image (the scan was chosen so; a point with no image
  // would be NaN and fail the comparisons).
  bool in_image = true;
  for (Eigen::Index k = 0; k < xyz.cols(); ++k) {
    in_image = in_image && pixels.eigen()(0, k) > 0 && pixels.eigen()(0, k) < 640 && pixels.eigen()(1, k) > 0 &&
               pixels.eigen()(1, k) < 480;
  }
  check(in_image, "all four lidar points project into the image");

  // A scan stamped after the mast's last update cannot be placed: the error says why.
  try {
    (void)rig.get<Camera, Lidar>(t0 + milliseconds(2100));
    check(false, "a scan after the last mast update is refused");
  } catch (const rtf::LookupError& e) {
    std::printf("%s\n", e.what());
    check(true, "a scan after the last mast update is refused");
  }
  std::printf(ok ? "sensor rig ok\n" : "sensor rig FAILED\n");
  return ok ? 0 : 1;
}
