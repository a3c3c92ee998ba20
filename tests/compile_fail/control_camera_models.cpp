// expect: compiles
// Every spelling of a camera and its lens that rtf accepts (the control of camera_*.cpp): the
// Model argument a scalar or a lens model, the lens by parentheses or braces, the type deduced
// from the arguments, and cast to another scalar.
#include <rtf/rtf.hpp>
#include <type_traits>
struct World {};
struct Cam {};
int main() {
  const rtf::Intrinsics<double> k(500, 500, 320, 240);
  const rtf::Transform<Cam, World> t;
  const rtf::Camera<Cam, World> pinhole(k, t);
  const rtf::Camera<Cam, World, float> small(k.cast<float>(), t.cast<float>());
  const rtf::Camera<Cam, World, rtf::RadialTangential<double>> braced(k, t, {-0.28, 0.07, 1e-3, -2e-4});
  const rtf::Camera<Cam, World, rtf::RadialTangential<double>> zero_lens(k, t);
  const rtf::Camera deduced(k, t, rtf::Fisheye<double>(0.1, -0.01, 0, 0));
  static_assert(std::is_same_v<decltype(deduced), const rtf::Camera<Cam, World, rtf::Fisheye<double>>>);
  const rtf::Camera deduced_pinhole(k, t, rtf::NoDistortion<double>());
  static_assert(std::is_same_v<decltype(deduced_pinhole), const rtf::Camera<Cam, World>>);
  static_assert(std::is_same_v<decltype(braced.cast<float>()), rtf::Camera<Cam, World, rtf::RadialTangential<float>>>);
  static_assert(std::is_same_v<decltype(pinhole.cast<float>()), rtf::Camera<Cam, World, float>>);
  static_assert(std::is_same_v<rtf::camera_model_t<rtf::NoDistortion<float>>, float>);
  return static_cast<int>(pinhole.project(rtf::Point<World>(0, 0, 1)).u() + small.intrinsics().fx() +
                          braced.intrinsics().fx() + zero_lens.intrinsics().fx() + deduced.intrinsics().fx() +
                          deduced_pinhole.intrinsics().fx());
}
