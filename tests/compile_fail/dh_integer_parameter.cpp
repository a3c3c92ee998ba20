// expect: rtf: Denavit-Hartenberg parameters are floating-point
// The joint angle gives the scalar type; an integer literal would make it int.
#include <rtf/rtf.hpp>
RTF_FRAME(L0);
RTF_FRAME(L1);
int main() {
  const auto t01 = rtf::dh<L0, L1>(0, 0.1, 0.2, 0.3);
  (void)t01;
}
