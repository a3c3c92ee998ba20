// expect: rtf: FrameTree: this edge is a DynamicEdge<Parent, Child>: set(T, stamp)
// expect: dynamic_edge_needs_a_stamp<Odom, Base, false>
// A dynamic edge keeps stamped transforms; one without a stamp has no place in its history.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(Odom);
RTF_FRAME(Base);
int main() {
  rtf::FrameTree<rtf::DynamicEdge<Odom, Base>> tree;
  tree.set(rtf::Transform<Odom, Base>());
}
