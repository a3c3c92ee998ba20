// expect: rtf: FrameTree: the edges form two trees, not one
// expect: tree_must_have_one_root<false, World, Map>
// Nothing joins the world's tree to the map's: no transform between Base and Odom exists.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Map);
RTF_FRAME(Odom);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Map, Odom>> tree;
  (void)tree;
}
