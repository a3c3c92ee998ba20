// bench/streaming_copy.hpp: the memory floor's copy, written once against rtf's vector
// interface `vec<S>` and included by projection.cpp inside one namespace per instruction
// set (within that set's target region), like the kernel's tiles. No include guard.
//
// It reads the same 3N scalars a projection reads and writes the 2N it writes, computing
// nothing but one multiply-add per vector so that no load is dead. The fastest such copy we
// know on the reference machine: stores that bypass the cache, starting on a cache line;
// four regions walked at once (one sequential read stream is slower there, see BENCH.md);
// a software prefetch as far ahead as the kernel's (rtf::detail::prefetch_ahead points).
template <class S>
void streaming_copy(const S* in, std::size_t n, S* out) {
  using V = vec<S>;
  constexpr std::size_t w = V::width, regions = 4, ahead = rtf::detail::prefetch_ahead<>;
  std::size_t i = 0;
  for (; i < n && reinterpret_cast<std::uintptr_t>(out + 2 * i) % rtf::detail::stream_alignment != 0; ++i) {
    out[2 * i] = in[3 * i], out[2 * i + 1] = in[3 * i + 1];
  }
  const std::size_t per_region = (n - i) / w / regions * w;
  for (std::size_t t = 0; t < per_region; t += w) {
    for (std::size_t r = 0; r < regions; ++r) {
      const std::size_t at = i + r * per_region + t;
      if (at + ahead + w <= n) rtf::detail::simd::prefetch(in + 3 * (at + ahead), 3 * w * sizeof(S));
      const auto a = V::load(in + 3 * at), b = V::load(in + 3 * at + w), c = V::load(in + 3 * at + 2 * w);
      V::stream(out + 2 * at, V::madd(a, b, c));
      V::stream(out + 2 * at + w, V::madd(c, b, a));
    }
  }
  i += regions * per_region;
  for (; i < n; ++i) out[2 * i] = in[3 * i], out[2 * i + 1] = in[3 * i + 1];
  rtf::detail::simd::stream_fence();
}
