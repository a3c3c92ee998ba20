// expect: rtf: FrameTree: a frame has two parents
// expect: frame_must_have_one_parent<false, Camera, World, Base>
// The camera is declared on the world and on the base: two paths from the world to it.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Camera>, rtf::Edge<World, Base>, rtf::Edge<Base, Camera>> tree;
  (void)tree;
}
