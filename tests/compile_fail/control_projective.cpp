// expect: compiles
// The correct forms of the plane, affine and projective mistakes above.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
int main() {
  const rtf::Affine3<World, Body> a;
  const rtf::Affine3<Body, Camera> b;
  const rtf::Affine3<World, Camera> ab = a * b;
  const rtf::Projective2<World, Body> h;
  const rtf::Homogeneous2<World> y = h * rtf::Homogeneous2<Body>();
  const rtf::Line2<World> l(1, 0, 0);
  const rtf::Line2<World> m(0, 1, 0);
  const rtf::Homogeneous2<World> x = rtf::meet(l, m);
  const rtf::Transform2<World, Body> t;
  const rtf::Point2<World> p = t * rtf::Point2<Body>(1, 2);
  const rtf::Vector2<World> v = rtf::Affine2<World, World>() * rtf::Vector2<World>(1, 2);
  const rtf::Line2<World> mapped = h * rtf::Line2<Body>(1, 1, 1);
  const rtf::Projective3<World, Camera> p3 = rtf::Projective3<World, Body>(a) * rtf::Projective3<Body, Camera>(b);
  (void)ab, (void)y, (void)x, (void)p, (void)v, (void)mapped, (void)p3;
}
