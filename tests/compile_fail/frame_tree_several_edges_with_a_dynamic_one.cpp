// expect: rtf: FrameTree: this edge is a DynamicEdge<Parent, Child>: set(T, stamp)
// expect: dynamic_edge_needs_a_stamp<Odom, Base, false>
// set(t1, t2, ...) sets static edges; a dynamic edge among them would lose its stamp.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Odom);
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Base>, rtf::Edge<Base, Camera>> tree;
  tree.set(rtf::Transform<World, Odom>(), rtf::Transform<Odom, Base>(), rtf::Transform<Base, Camera>());
}
