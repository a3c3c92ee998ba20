// expect: rtf: scalar mismatch: every edge of a FrameTree has the same scalar type
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Camera, float>> tree;
  (void)tree;
}
