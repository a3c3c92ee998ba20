// expect: rtf: frame mismatch: the operands chain the other way round
// expect: frames_must_chain<L1, L2, L0, L1>
// Links compose in chain order, T_0_1 * T_1_2; the reversed product does not compile.
#include <rtf/rtf.hpp>
RTF_FRAME(L0);
RTF_FRAME(L1);
RTF_FRAME(L2);
int main() {
  const auto t01 = rtf::dh<L0, L1>(0.3, 0.089159, 0.0, 1.5707963267948966);
  const auto t12 = rtf::dh<L1, L2>(-0.4, 0.0, -0.425, 0.0);
  const auto t02 = t12 * t01;
  (void)t02;
}
