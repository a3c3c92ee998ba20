// expect: compiles
// The suggested fixes compile: a * b.inverse(), a.inverse() * b, b * a, and both relative
// transforms of two maps between the same frames.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Transform<World, Camera> a;
  const rtf::Transform<Body, Camera> b;
  const rtf::Transform<World, Body> fixed_from = a * b.inverse();
  const rtf::Rotation<World, Camera> ra;
  const rtf::Rotation<World, Body> rb;
  const rtf::Rotation<Camera, Body> fixed_to = ra.inverse() * rb;
  const rtf::Transform<Body, Camera> c;
  const rtf::Transform<World, Body> d;
  const rtf::Transform<World, Camera> swapped = d * c;
  const rtf::Transform<World, Camera> e;
  const rtf::Transform<Camera, Camera> in_camera = a.inverse() * e;
  const rtf::Transform<World, World> in_world = a * e.inverse();
  const rtf::Transform<Camera, World> was_inverted = a.inverse().inverse().inverse();
  (void)fixed_from, (void)fixed_to, (void)swapped, (void)in_camera, (void)in_world, (void)was_inverted;
}
