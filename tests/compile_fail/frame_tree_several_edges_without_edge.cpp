// expect: rtf: FrameTree: no edge joins these two frames
// expect: frames_must_be_joined_by_an_edge<World, Camera, false>
// Each transform given to set(t1, t2, ...) is one edge's: World and Camera are two edges apart.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Camera>> tree;
  tree.set(rtf::Transform<Base, Camera>(), rtf::Transform<World, Camera>());
}
