// expect: rtf: the intrinsics and extrinsics given to this Camera are in another scalar than its Model
// The lens brings the camera's scalar (float here); double intrinsics and extrinsics are not it.
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  const rtf::Camera<Cam, World, rtf::Fisheye<float>> camera(
      rtf::Intrinsics<double>(500, 500, 320, 240), rtf::Transform<Cam, World>(), rtf::Fisheye<float>(0.1f, 0, 0, 0));
  (void)camera;
}
