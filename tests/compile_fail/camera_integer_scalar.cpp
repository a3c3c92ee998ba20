// expect: an integer is neither
// Camera<Cam, World, int> would truncate every pixel.
#include <rtf/rtf.hpp>
struct World {};
struct Cam {};
int main() {
  using Integer = rtf::Camera<Cam, World, int>;
  return static_cast<int>(sizeof(Integer));
}
