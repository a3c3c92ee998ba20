// expect: rtf: scalar mismatch
// expect: .cast<Scalar>()
// float and double never mix silently.
#include <rtf/rtf.hpp>
struct A {};
struct B {};
struct C {};
int main() {
  const rtf::Rotation<A, B, float> r_float;
  const rtf::Rotation<B, C, double> r_double;
  auto r = r_float * r_double;
  (void)r;
}
