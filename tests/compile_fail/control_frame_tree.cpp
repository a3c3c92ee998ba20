// expect: compiles
// The frame tree's and the DH links' accepted uses, beside the compile-fail tests of their rules.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Link1);
RTF_FRAME(Link2);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Link1>, rtf::Edge<Link1, Link2>, rtf::Edge<Base, Camera>> tree;
  tree.set(rtf::dh<Base, Link1>(0.3, 0.1, 0.2, 0.4));
  tree.set(rtf::modified_dh<Link1, Link2>(0.3, 0.1, 0.2, 0.4).inverse());
  tree.set<World, Base>(rtf::Transform<World, Base>());
  tree.set(rtf::Transform<World, Base>(), rtf::dh<Base, Link1>(0.3, 0.1, 0.2, 0.4).inverse(),
           rtf::Transform<Base, Camera>());
  const rtf::Transform<Camera, Link2> a = tree.get<Camera, Link2>();
  const rtf::Transform<World, Link2> b = tree.get<World, Link2>();
  const rtf::Transform<Link2, World> c = tree.get<Link2, World>();
  const rtf::Transform<Base, Base> d = tree.get<Base, Base>();
  const rtf::Transform<Base, Link2> chain =
      rtf::dh<Base, Link1>(0.1, 0.0, 0.4, 0.0) * rtf::dh<Link1, Link2>(0.2, 0.0, 0.3, 0.0);
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::DynamicEdge<Base, Link1>> moving(
      rtf::History{64, std::chrono::seconds(2)});
  const bool inserted = moving.set(rtf::dh<Base, Link1>(0.3, 0.1, 0.2, 0.4), rtf::TimePoint(std::chrono::seconds(1)));
  const rtf::Transform<World, Link1> e = moving.get<World, Link1>(rtf::TimePoint(std::chrono::seconds(1)));
  const std::optional<rtf::Transform<Link1, World>> f = moving.try_get<Link1, World>();
  (void)inserted;
  (void)e;
  (void)f;
  (void)a;
  (void)b;
  (void)c;
  (void)d;
  (void)chain;
}
