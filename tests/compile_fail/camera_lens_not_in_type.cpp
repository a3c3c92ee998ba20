// expect: rtf: the lens given to this Camera is not its Model
// A lens model is part of the camera's type: a pinhole Camera<Cam, World> given a lens would
// drop it silently if it compiled.
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  const rtf::Intrinsics<double> k(500, 500, 320, 240);
  const rtf::Camera<Cam, World> camera(k, rtf::Transform<Cam, World>(),
                                       rtf::RadialTangential<double>(-0.28, 0.07, 1e-3, -2e-4));
  (void)camera;
}
