// expect: compiles
// The correct forms of every mistake in this folder: these must compile, so the
// compile-fail tests cannot pass merely because nothing compiles.
#include <rtf/rtf.hpp>
struct World {};
struct Body {};
struct Camera {};
struct Link {};
int main() {
  const rtf::Transform<World, Body> pose;
  const rtf::Transform<Body, Camera> T_body_camera;
  const rtf::Transform<Camera, Link> T_camera_link;
  const rtf::Transform<World, Link> chained = pose * T_body_camera * T_camera_link;
  const rtf::Transform<World, Body> about_world = rtf::rot_z<World>(0.5) * pose;
  const rtf::Transform<World, Body> about_body = pose * rtf::trans_x<Body>(1.0);
  const rtf::Point<World> p = pose * rtf::Point<Body>(1, 2, 3);
  const rtf::Vector<World> d = p - rtf::Point<World>(0, 0, 0);
  const rtf::Point<World> q = p + d;
  const rtf::Rotation<World, Body, float> r_float;
  const rtf::Rotation<Body, Camera, float> r_float2 = rtf::Rotation<Body, Camera>().cast<float>();
  const rtf::Rotation<World, Camera, float> r_product = r_float * r_float2;
  const rtf::Rotation<Body, World> r_inverse = pose.rotation().inverse();
  const rtf::Transform<World, Camera> relabelled = pose.relabel<World, Camera>();
  const auto fixed_then_current = rtf::compose<World, Body>(rtf::fixed(rtf::rot_z(0.1)), rtf::current(rtf::rot_x(0.2)),
                                                            rtf::current(rtf::rot_x<Body>(0.3)));
  const rtf::Rotation<Body, Body> similar = rtf::rot_z<World>(0.3).expressed_in(pose.rotation());
  const rtf::Transform<World, Body> via_inverse = chained * T_camera_link.inverse() * T_body_camera.inverse();
  rtf::Transform<World, Body> moved = pose;
  moved *= rtf::trans_x<Body>(0.1);
  moved *= rtf::rot_z<Body>(0.2);
  rtf::Rotation<World, Body> turned = pose.rotation();
  turned *= rtf::rot_x<Body>(0.3);
  rtf::Transform2<World, Body> pose2;
  pose2 *= rtf::rot<Body>(0.4);
  (void)moved, (void)turned, (void)pose2;
  (void)chained, (void)about_world, (void)about_body, (void)q, (void)r_product, (void)r_inverse;
  (void)relabelled, (void)fixed_then_current, (void)similar, (void)via_inverse;
}
