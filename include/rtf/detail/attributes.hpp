// rtf/detail/attributes.hpp: the two inlining decisions rtf makes for the compiler.
#pragma once

/// RTF_ALWAYS_INLINE: for the small steps of a hot function that g++ would otherwise leave
/// out of line (the forms of the rotation product inside rotation_product; the projection
/// kernel's per-vector steps), and for the constructors that only pass a product's factors
/// on to rotation_product (RotationFactors): there a call costs more than the arithmetic it
/// wraps, and its result would round-trip through memory. The hot functions themselves are
/// left to the compiler, which inlines them where it judges the growth worth it.
/// Without optimization (-O0, no __OPTIMIZE__) it is plain `inline`: a debug build gains no
/// speed from the forced inlining, only code to compile. Forced, every call of a step became
/// a copy of its body, and one unit of the kernel's tests took 1.6-1.8x the g++ -O0 time and
/// 4.2x the clang -O0 ASan time (tests/kernel, tests/unit/projection_consistency.cpp).
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__OPTIMIZE__)
#define RTF_ALWAYS_INLINE inline
#elif defined(__GNUC__) || defined(__clang__)
#define RTF_ALWAYS_INLINE __attribute__((always_inline)) inline
#elif defined(_MSC_VER)
#define RTF_ALWAYS_INLINE __forceinline
#else
#define RTF_ALWAYS_INLINE inline
#endif

/// RTF_COLD: for the functions that build and throw error messages, and for the rare repair
/// of a drifted rotation product. Kept out of line, so that the many callers do not each
/// carry a copy of that code, and laid out away from the hot path.
#if defined(__GNUC__) || defined(__clang__)
#define RTF_COLD __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define RTF_COLD __declspec(noinline)
#else
#define RTF_COLD
#endif
