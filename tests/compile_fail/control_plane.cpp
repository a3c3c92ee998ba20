// expect: compiles
// The plane counterparts of the mistakes above, written correctly.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Rotation2<World, Body> a = rtf::Rotation2<World, Body>::from_angle(0.5);
  const rtf::Rotation2<Body, Camera> b;
  const rtf::Rotation2<World, Camera> c = a * b;
  const rtf::Point2<World> p = c * rtf::Point2<Camera>(1, 2);
  const rtf::Vector2<World> d = p - rtf::Point2<World>(0, 0);
  const rtf::Point2<World> q = p + d;
  (void)q;
}
