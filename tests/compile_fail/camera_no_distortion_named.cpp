// expect: rtf: a camera without a lens is Camera<Cam, World, S>
// Camera<Cam, World, NoDistortion<double>> would be a second type for Camera<Cam, World>.
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  const rtf::Camera<Cam, World, rtf::NoDistortion<double>> camera(rtf::Intrinsics<double>(500, 500, 320, 240),
                                                                  rtf::Transform<Cam, World>());
  (void)camera;
}
