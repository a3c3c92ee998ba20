// expect: rtf: FrameTree: frame not in this tree
// expect: frame_must_be_in_tree<Lidar, rtf::detail::frame_list<World, Base, Camera>, false>
// Lidar is not declared: the message names it and lists the tree's frames.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
RTF_FRAME(Lidar);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Camera>> tree;
  auto t = tree.get<Camera, Lidar>();
  (void)t;
}
