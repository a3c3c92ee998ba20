// expect: rtf: frame mismatch: the value maps the other way round
// get<To, From>() names the transform it returns; assigning it to the reverse is caught.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>
RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Camera);
int main() {
  rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Camera>> tree;
  rtf::Transform<Camera, World> t = tree.get<World, Camera>();
  (void)t;
}
