// expect: rtf: FrameTree::set(t1, t2, ...) takes the edges' transforms
// Only transforms go into set(t1, t2, ...): here a rotation stands where an edge's transform belongs.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
RTF_FRAME(Lidar);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Camera>, rtf::Edge<Base, Lidar>> tree;
  tree.set(rtf::Transform<World, Base>(), rtf::Transform<Base, Camera>(), rtf::Rotation<Base, Lidar>());
}
