// expect: rtf: frame mismatch
// expect: the value maps the other way round (X<B, A> where X<A, B> is declared)
// expect: or remove the one it has
// The value already has an .inverse(): the message must not only say "call .inverse()".
#include <rtf/rtf.hpp>
struct A {};
struct B {};
int main() {
  const rtf::Transform<A, B> t_ab;
  const rtf::Transform<A, B> x = t_ab.inverse();
  (void)x;
}
