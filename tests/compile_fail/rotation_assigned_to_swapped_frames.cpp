// expect: rtf: frame mismatch
// expect: the value maps the other way round
// expect: add .inverse() to the value, or remove the one it has
// expect: frames_must_be_equal<B, A, A, B>
// Rotation<A, B> and Rotation<B, A> are inverses of each other, not the same thing.
#include <rtf/rtf.hpp>
struct A {};
struct B {};
int main() {
  const rtf::Rotation<A, B> r_ab = rtf::rot_z<A>(0.3).relabel<A, B>();
  rtf::Rotation<B, A> r_ba = r_ab;
  (void)r_ba;
}
