// expect: rtf: FrameTree: the same edge Edge<Parent, Child> is declared twice
// expect: edge_must_be_declared_once<false, Base, Camera>
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Camera>, rtf::Edge<Base, Camera>> tree;
  (void)tree;
}
