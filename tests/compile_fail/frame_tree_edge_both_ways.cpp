// expect: rtf: FrameTree: Edge<Parent, Child> and Edge<Child, Parent> are both declared
// expect: edge_must_have_one_direction<false, World, Base>
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, World>> tree;
  (void)tree;
}
