// expect: rtf: FrameTree: the edges form a cycle
// expect: edges_must_not_form_a_cycle<false, Map, Base>
// Map -> Odom -> Base -> Map: every frame has a parent, so there is no root and no unique path.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(Map);
RTF_FRAME(Odom);
RTF_FRAME(Base);
int main() {
  rtf::FrameTree<rtf::Edge<Map, Odom>, rtf::Edge<Odom, Base>, rtf::Edge<Base, Map>> tree;
  (void)tree;
}
