// expect: rtf: FrameTree: an edge joins a frame to itself
// expect: edge_must_join_two_frames<false, Base>
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Base>> tree;
  (void)tree;
}
