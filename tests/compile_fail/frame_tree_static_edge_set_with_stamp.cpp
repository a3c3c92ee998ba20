// expect: rtf: FrameTree: this edge is a static Edge<Parent, Child>: set(T) without a stamp
// expect: static_edge_takes_no_stamp<Base, Camera, false>
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<Base, Camera>> tree;
  (void)tree.set(rtf::Transform<Base, Camera>(), rtf::TimePoint(std::chrono::seconds(1)));
}
