// rtf/camera/detail/project_kernel_tiles.hpp: the batched projection kernel of one
// instruction set, read from its entry points at the end (soa_parallel splits across
// threads; soa_serial walks the regions and runs the tiles), written once against a vector interface
// `vec<Scalar>` (rtf/camera/detail/simd.hpp) and compiled once per instruction set:
// project_kernel.hpp includes this file inside one namespace per set, within that set's
// target region, with RTF_DETAIL_PROJECTION_TILES defined. Included any other way it is empty.
//
// No include guard: it is meant to be included several times.
#if defined(RTF_DETAIL_PROJECTION_TILES)

// The lens models' formulas, compiled for this instruction set's vectors.
#define RTF_DETAIL_LENS_FORMULAS 1
#include "rtf/camera/detail/lens_formulas.hpp"
#undef RTF_DETAIL_LENS_FORMULAS

template <class W, class Scalar>
struct LanePair;
template <class V>
struct is_lane_pair : std::false_type {};
template <class W, class Scalar>
struct is_lane_pair<LanePair<W, Scalar>> : std::true_type {};

/// The constant c, one vector, as the lanes V: itself, or a group of vectors that all read it.
template <class V, class C>
RTF_ALWAYS_INLINE typename V::type as_lanes(const C& c) noexcept {
  if constexpr (is_lane_pair<V>::value) {
    return V::lift(c);
  } else {
    return c;
  }
}

/// Two vectors of a lane type W as one lane type: every operation applied to the first, then
/// to the second. A lens model is a long chain of dependent operations (the lens rows, 1 / z, a
/// square root, an arctangent's two divisions for the fisheye: about 170 cycles of latency per
/// vector on AVX2), longer than the out-of-order window can overlap with the next vector's;
/// evaluated on a pair (or a pair of pairs), the independent chains are interleaved
/// instruction by instruction. Each vector gets the operations it would get alone: the same
/// bits.
template <class W, class Scalar>
struct LanePair {
  static constexpr std::size_t width = 2 * W::width;
  struct type {
    typename W::type a, b;
  };
  struct mask {
    typename W::mask a, b;
  };
  RTF_ALWAYS_INLINE static type set1(Scalar c) {
    const typename W::type w = W::set1(c);
    return {w, w};
  }
  RTF_ALWAYS_INLINE static type set1(int c) { return set1(static_cast<Scalar>(c)); }
  /// A constant broadcast once into one vector, used by every vector of the pair.
  RTF_ALWAYS_INLINE static type lift(const typename vec<Scalar>::type& c) { return {as_lanes<W>(c), as_lanes<W>(c)}; }
  RTF_ALWAYS_INLINE static type mul(type x, type y) { return {W::mul(x.a, y.a), W::mul(x.b, y.b)}; }
  RTF_ALWAYS_INLINE static type madd(type x, type y, type z) {
    return {W::madd(x.a, y.a, z.a), W::madd(x.b, y.b, z.b)};
  }
  RTF_ALWAYS_INLINE static type div(type x, type y) { return {W::div(x.a, y.a), W::div(x.b, y.b)}; }
  RTF_ALWAYS_INLINE static type add(type x, type y) { return {W::add(x.a, y.a), W::add(x.b, y.b)}; }
  RTF_ALWAYS_INLINE static type sqrt(type x) { return {W::sqrt(x.a), W::sqrt(x.b)}; }
  RTF_ALWAYS_INLINE static mask less(type x, type y) { return {W::less(x.a, y.a), W::less(x.b, y.b)}; }
  RTF_ALWAYS_INLINE static type select(mask m, type x, type y) {
    return {W::select(m.a, x.a, y.a), W::select(m.b, x.b, y.b)};
  }
  RTF_ALWAYS_INLINE static mask invalid(type inv_z, type u, type v) {
    return {W::invalid(inv_z.a, u.a, v.a), W::invalid(inv_z.b, u.b, v.b)};
  }
  RTF_ALWAYS_INLINE static type nan_where(mask m, type x) { return {W::nan_where(m.a, x.a), W::nan_where(m.b, x.b)}; }
  RTF_ALWAYS_INLINE static unsigned bits(mask m) { return W::bits(m.a) | (W::bits(m.b) << W::width); }
  RTF_ALWAYS_INLINE static type load(const Scalar* p) { return {W::load(p), W::load(p + W::width)}; }
  RTF_ALWAYS_INLINE static void store(Scalar* p, type x) {
    W::store(p, x.a);
    W::store(p + W::width, x.b);
  }
  RTF_ALWAYS_INLINE static void stream(Scalar* p, type x) {
    W::stream(p, x.a);
    W::stream(p + W::width, x.b);
  }
  RTF_ALWAYS_INLINE static void load_xyz(const Scalar* p, type& x, type& y, type& z) {
    W::load_xyz(p, x.a, y.a, z.a);
    W::load_xyz(p + 3 * W::width, x.b, y.b, z.b);
  }
  RTF_ALWAYS_INLINE static void store_uv(Scalar* p, type u, type v) {
    W::store_uv(p, u.a, v.a);
    W::store_uv(p + 2 * W::width, u.b, v.b);
  }
  RTF_ALWAYS_INLINE static void stream_uv(Scalar* p, type u, type v) {
    W::stream_uv(p, u.a, v.a);
    W::stream_uv(p + 2 * W::width, u.b, v.b);
  }
  /// Per-point rows, where W has them (the first vector's points, then the second's).
  template <class Half = W>
  RTF_ALWAYS_INLINE static auto store_rows(Scalar* p, std::size_t stride, type a, type b, type c, type d)
      -> decltype(Half::store_rows(p, stride, a.a, b.a, c.a, d.a)) {
    W::store_rows(p, stride, a.a, b.a, c.a, d.a);
    W::store_rows(p + W::width * stride, stride, a.b, b.b, c.b, d.b);
  }
  template <class Half = W>
  RTF_ALWAYS_INLINE static auto store_rows(Scalar* p, std::size_t stride, type a, type b)
      -> decltype(Half::store_rows(p, stride, a.a, b.a)) {
    W::store_rows(p, stride, a.a, b.a);
    W::store_rows(p + W::width * stride, stride, a.b, b.b);
  }
};

/// vec<Scalar>'s vectors taken `Vectors` (1, 2 or 4) at a time.
template <class Scalar, std::size_t Vectors>
struct VectorGroup {
  static_assert(Vectors == 2 || Vectors == 4, "rtf: a vector group is 1, 2 or 4 vectors");
  using type = LanePair<typename VectorGroup<Scalar, Vectors / 2>::type, Scalar>;
};
template <class Scalar>
struct VectorGroup<Scalar, 1> {
  using type = vec<Scalar>;
};

/// How many vectors a lens camera's tiles project at once: the fisheye's chain (an arctangent
/// after a square root after 1 / z) overlaps best four ways (on AVX-512 too: 10-16% faster in
/// double than two), the radial-tangential model's shorter one two ways (with four, AVX2 spills
/// its 22 constants and measured slower; AVX-512 measured 8% slower in cache, faster streamed).
template <class Lens>
inline constexpr std::size_t vectors_at_once = 2;
template <class Scalar>
inline constexpr std::size_t vectors_at_once<Fisheye<Scalar>> = 4;

/// The lanes a lens camera's tiles run on: vectors_at_once vectors, or as many as a lens tile
/// (lens_projection_tile) holds.
template <class Scalar, class Lens>
using lens_vectors = typename VectorGroup<Scalar, (lens_projection_tile / vec<Scalar>::width < vectors_at_once<Lens>
                                                       ? lens_projection_tile / vec<Scalar>::width
                                                       : vectors_at_once<Lens>)>::type;

/// The lanes a camera's Jacobian walk runs on: a lens camera's as its projection tiles', the
/// pinhole's (a short chain) one vector.
template <class Scalar, class Lens>
using jacobian_vectors =
    std::conditional_t<std::is_same_v<Lens, NoDistortion<Scalar>>, vec<Scalar>, lens_vectors<Scalar, Lens>>;

/// A camera without a lens: its rows and principal point broadcast once, and project_point's
/// operations lane by lane.
template <class Scalar>
struct PinholeLanes {
  using scalar_type = Scalar;
  using V = vec<Scalar>;
  using T = typename V::type;
  /// Points per tile (project_kernel.hpp).
  static constexpr std::size_t tile = projection_tile;
  /// It splits a projection at the division (front, back), for one_vector_ahead.
  static constexpr bool splits_at_division = true;
  /// Its tile loop projects vector after vector: with the next vector's front placed before
  /// the previous vector's back (as LensLanes' tiles do) the short pinhole chain measured
  /// slower (AVX2, Zen 3, N = 1e3: 1.06x in double, 1.15x in float; BENCH.md, "A lens tile's
  /// next steps first").
  static constexpr bool steps_one_vector_ahead = false;

  explicit PinholeLanes(const PinholeRows<Scalar>& m) noexcept : cx(V::set1(m.cx)), cy(V::set1(m.cy)) {
    for (int i = 0; i < 12; ++i) p[i] = V::set1(m.rows[i]);
  }

  /// project_point's first half on every lane: the three rows applied to the points and the
  /// reciprocal of z, the division that bounds the kernel in cache (see one_vector_ahead).
  struct Ahead {
    T a, b, inv_z;
  };
  RTF_ALWAYS_INLINE Ahead front(T x, T y, T z) const noexcept {
    const T a = V::madd(p[2], z, V::madd(p[1], y, V::madd(p[0], x, p[3])));
    const T b = V::madd(p[6], z, V::madd(p[5], y, V::madd(p[4], x, p[7])));
    const T w = V::madd(p[10], z, V::madd(p[9], y, V::madd(p[8], x, p[11])));
    return {a, b, V::div(V::set1(Scalar(1)), w)};
  }
  /// The second half: u and v by one multiply-add each; returns the lanes without a pixel
  /// (where u and v are not yet NaN).
  RTF_ALWAYS_INLINE typename V::mask back(const Ahead& f, T& u, T& v) const noexcept {
    u = V::madd(f.a, f.inv_z, cx);
    v = V::madd(f.b, f.inv_z, cy);
    return V::invalid(f.inv_z, u, v);
  }
  /// project_point on every lane, NaN where there is no pixel; returns those lanes.
  RTF_ALWAYS_INLINE typename V::mask project(T x, T y, T z, T& u, T& v) const noexcept {
    const typename V::mask invalid = back(front(x, y, z), u, v);
    u = V::nan_where(invalid, u);
    v = V::nan_where(invalid, v);
    return invalid;
  }

  T p[12];
  T cx, cy;
};

/// A lens model's coefficients broadcast once, and its distort lane by lane (lens_formulas.hpp),
/// on the lanes V (vec<Scalar>, or a group of its vectors). This one is the wide-angle models'
/// (rtf/camera/wide_angle.hpp): n' = s(r^2) n with the factor their `formula` names.
template <class Scalar, class Lens, class V = vec<Scalar>>
struct ModelLanes {
  using T = typename V::type;
  using C = typename vec<Scalar>::type;
  static constexpr std::size_t count =
      std::tuple_size<decltype(std::declval<const Lens&>().formula_coefficients())>::value;
  explicit ModelLanes(const Lens& m) noexcept {
    const std::array<Scalar, count> k = m.formula_coefficients();
    for (std::size_t i = 0; i < count; ++i) c[i] = vec<Scalar>::set1(k[i]);
  }
  RTF_ALWAYS_INLINE void distort(T x, T y, T& xd, T& yd) const noexcept {
    T k[count];
    for (std::size_t i = 0; i < count; ++i) k[i] = as_lanes<V>(c[i]);
    const T s = scaled_lens_factor<typename Lens::formula, V, Scalar>(k, V::madd(y, y, V::mul(x, x)));
    xd = V::mul(s, x);
    yd = V::mul(s, y);
  }
  /// distort and its Jacobian (row-major into j).
  RTF_ALWAYS_INLINE void distort_with_jacobian(T x, T y, T& xd, T& yd, T* j) const noexcept {
    T k[count];
    for (std::size_t i = 0; i < count; ++i) k[i] = as_lanes<V>(c[i]);
    using Formula = typename Lens::formula;
    const T r2 = V::madd(y, y, V::mul(x, x));
    const T s = scaled_lens_factor<Formula, V, Scalar>(k, r2);
    xd = V::mul(s, x);
    yd = V::mul(s, y);
    scaled_lens_jacobian<V>(s, scaled_lens_factor_derivative<Formula, V, Scalar>(k, r2, s), x, y, j);
  }
  C c[count];  // the model's parameters, one vector each, read by every vector of V
};
template <class Scalar, class V>
struct ModelLanes<Scalar, RadialTangential<Scalar>, V> {
  using T = typename V::type;
  using C = typename vec<Scalar>::type;
  explicit ModelLanes(const RadialTangential<Scalar>& m) noexcept
      : k1(vec<Scalar>::set1(m.k1)),
        k2(vec<Scalar>::set1(m.k2)),
        p1(vec<Scalar>::set1(m.p1)),
        p2(vec<Scalar>::set1(m.p2)),
        k3(vec<Scalar>::set1(m.k3)) {}
  RTF_ALWAYS_INLINE void distort(T x, T y, T& xd, T& yd) const noexcept {
    radial_tangential_distort<V>(as_lanes<V>(k1), as_lanes<V>(k2), as_lanes<V>(p1), as_lanes<V>(p2), as_lanes<V>(k3), x,
                                 y, xd, yd);
  }
  /// distort and its Jacobian (row-major into j).
  RTF_ALWAYS_INLINE void distort_with_jacobian(T x, T y, T& xd, T& yd, T* j) const noexcept {
    distort(x, y, xd, yd);
    radial_tangential_jacobian<V>(as_lanes<V>(k1), as_lanes<V>(k2), as_lanes<V>(p1), as_lanes<V>(p2), as_lanes<V>(k3),
                                  x, y, j);
  }
  C k1, k2, p1, p2, k3;  // one vector each, read by every vector of V
};
template <class Scalar, class V>
struct ModelLanes<Scalar, Fisheye<Scalar>, V> {
  using T = typename V::type;
  using C = typename vec<Scalar>::type;
  explicit ModelLanes(const Fisheye<Scalar>& m) noexcept
      : k1(vec<Scalar>::set1(m.k1)),
        k2(vec<Scalar>::set1(m.k2)),
        k3(vec<Scalar>::set1(m.k3)),
        k4(vec<Scalar>::set1(m.k4)) {}
  RTF_ALWAYS_INLINE void distort(T x, T y, T& xd, T& yd) const noexcept {
    fisheye_distort<V, Scalar>(as_lanes<V>(k1), as_lanes<V>(k2), as_lanes<V>(k3), as_lanes<V>(k4), x, y, xd, yd);
  }
  /// distort and its Jacobian (row-major into j), from the steps they share.
  RTF_ALWAYS_INLINE void distort_with_jacobian(T x, T y, T& xd, T& yd, T* j) const noexcept {
    const T c1 = as_lanes<V>(k1), c2 = as_lanes<V>(k2), c3 = as_lanes<V>(k3), c4 = as_lanes<V>(k4);
    const auto steps = fisheye_steps<V, Scalar>(c1, c2, c3, c4, x, y);
    xd = V::mul(steps.s, x);
    yd = V::mul(steps.s, y);
    fisheye_jacobian<V, Scalar>(c1, c2, c3, c4, x, y, steps, j);
  }
  C k1, k2, k3, k4;  // one vector each, read by every vector of V
};
template <class Scalar, class V>
struct ModelLanes<Scalar, RationalThinPrism<Scalar>, V> {
  using T = typename V::type;
  using C = typename vec<Scalar>::type;
  explicit ModelLanes(const RationalThinPrism<Scalar>& m) noexcept {
    const std::array<Scalar, 12> k = m.coefficients();
    for (std::size_t i = 0; i < 12; ++i) c[i] = vec<Scalar>::set1(k[i]);
  }
  RTF_ALWAYS_INLINE void distort(T x, T y, T& xd, T& yd) const noexcept {
    T k[12];
    for (int i = 0; i < 12; ++i) k[i] = as_lanes<V>(c[i]);
    rational_thin_prism_distort<V>(k, x, y, xd, yd);
  }
  /// distort and its Jacobian (row-major into j).
  RTF_ALWAYS_INLINE void distort_with_jacobian(T x, T y, T& xd, T& yd, T* j) const noexcept {
    T k[12];
    for (int i = 0; i < 12; ++i) k[i] = as_lanes<V>(c[i]);
    rational_thin_prism_distort<V>(k, x, y, xd, yd);
    rational_thin_prism_jacobian<V>(k, x, y, j);
  }
  C c[12];  // k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4, one vector each, read by every vector of V
};
/// No lens: nothing to broadcast (the Jacobian lanes of a pinhole hold one).
template <class Scalar, class V>
struct ModelLanes<Scalar, NoDistortion<Scalar>, V> {
  explicit ModelLanes(const NoDistortion<Scalar>&) noexcept {}
};

/// A camera with a lens (one of OpenCV's models): [R | t], K and the
/// model broadcast once, and project_through_lens with the model's distort lane by lane (the
/// same operations: the rows, one reciprocal, the normalized point by two products, the
/// model, then K). The model is computed for points behind the camera too, which the
/// single-point call skips: their pixel does not exist either way. The lanes V are vec<Scalar>
/// or, for the projection tiles, a group of its vectors (lens_vectors).
template <class Scalar, class Lens, class Lanes = vec<Scalar>>
struct LensLanes {
  using scalar_type = Scalar;
  using V = Lanes;
  using T = typename V::type;
  /// Points per tile: room for the group V (project_kernel.hpp).
  static constexpr std::size_t tile = lens_projection_tile;
  static constexpr bool splits_at_division = false;
  /// Its tile loop computes the next group's steps (the rows and 1 / z) before the lens model
  /// of the group before it (Tiles::soa).
  static constexpr bool steps_one_vector_ahead = true;

  using C = typename vec<Scalar>::type;

  explicit LensLanes(const LensRows<Scalar, Lens>& m) noexcept
      : fx(vec<Scalar>::set1(m.fx)),
        fy(vec<Scalar>::set1(m.fy)),
        cx(vec<Scalar>::set1(m.cx)),
        cy(vec<Scalar>::set1(m.cy)),
        skew(vec<Scalar>::set1(m.skew)),
        model(m.lens) {
    for (int i = 0; i < 12; ++i) rt[i] = vec<Scalar>::set1(m.rt[i]);
  }

  /// project_through_lens' steps before the model: X^c = [R | t] (x, y, z, 1), 1 / z^c and the
  /// normalized point.
  struct Steps {
    T xc, yc, zc, inv_z, nx, ny;
  };
  RTF_ALWAYS_INLINE Steps steps(T x, T y, T z) const noexcept {
    T r[12];
    for (int i = 0; i < 12; ++i) r[i] = as_lanes<V>(rt[i]);
    const T xc = V::madd(r[2], z, V::madd(r[1], y, V::madd(r[0], x, r[3])));
    const T yc = V::madd(r[6], z, V::madd(r[5], y, V::madd(r[4], x, r[7])));
    const T zc = V::madd(r[10], z, V::madd(r[9], y, V::madd(r[8], x, r[11])));
    const T inv_z = V::div(V::set1(Scalar(1)), zc);
    return {xc, yc, zc, inv_z, V::mul(xc, inv_z), V::mul(yc, inv_z)};
  }
  /// The pixel K (xd, yd, 1) of the distorted normalized point (normalized_to_pixel).
  RTF_ALWAYS_INLINE void to_pixel(T xd, T yd, T& u, T& v) const noexcept {
    u = V::madd(as_lanes<V>(fx), xd, V::madd(as_lanes<V>(skew), yd, as_lanes<V>(cx)));
    v = V::madd(as_lanes<V>(fy), yd, as_lanes<V>(cy));
  }

  /// project_through_lens' steps after those: the model, K and the pixel test; returns the
  /// lanes without a pixel (where u and v are not yet NaN).
  RTF_ALWAYS_INLINE typename V::mask back(const Steps& s, T& u, T& v) const noexcept {
    T xd, yd;
    model.distort(s.nx, s.ny, xd, yd);
    to_pixel(xd, yd, u, v);
    return V::invalid(s.inv_z, u, v);
  }
  /// project_through_lens on every lane, NaN where there is no pixel; returns those lanes.
  RTF_ALWAYS_INLINE typename V::mask project(T x, T y, T z, T& u, T& v) const noexcept {
    const typename V::mask invalid = back(steps(x, y, z), u, v);
    u = V::nan_where(invalid, u);
    v = V::nan_where(invalid, v);
    return invalid;
  }

  C rt[12];  // one vector each, read by every vector of V
  C fx, fy, cx, cy, skew;
  ModelLanes<Scalar, Lens, V> model;
};

/// The lanes that project with a camera's rows.
template <class Rows>
struct lanes_for;
template <class Scalar>
struct lanes_for<PinholeRows<Scalar>> {
  using type = PinholeLanes<Scalar>;
};
template <class Scalar, class Lens>
struct lanes_for<LensRows<Scalar, Lens>> {
  using type = LensLanes<Scalar, Lens, lens_vectors<Scalar, Lens>>;
};

template <class Rows>
using lanes_t = typename lanes_for<Rows>::type;

/// The tile loops of a camera's lanes: a tile of points through Lanes::project.
template <class Lanes>
struct Tiles : Lanes {
  using Scalar = typename Lanes::scalar_type;
  using V = typename Lanes::V;
  using T = typename V::type;
  using Lanes::tile;
  static_assert(tile % V::width == 0 && tile <= 32, "rtf: a tile is whole vectors, one bit a point in 32");
  template <class Rows>
  explicit Tiles(const Rows& m) noexcept : Lanes(m) {}

  // One vector of structure-of-arrays points, u and v each written with streaming or with
  // normal stores; returns one bit per point without a pixel.
  template <bool StreamU, bool StreamV>
  RTF_ALWAYS_INLINE unsigned soa_vector(const Scalar* RTF_RESTRICT x, const Scalar* RTF_RESTRICT y,
                                        const Scalar* RTF_RESTRICT z, Scalar* RTF_RESTRICT u,
                                        Scalar* RTF_RESTRICT v) const noexcept {
    T pu, pv;
    const auto invalid = this->project(V::load(x), V::load(y), V::load(z), pu, pv);
    put<StreamU>(u, pu);
    put<StreamV>(v, pv);
    return V::bits(invalid);
  }
  // One tile of them; returns one bit per point with a pixel. A lens camera's tile (of more
  // than one group) computes each group's steps (the rows and 1 / z) before the lens model of
  // the group before it: program order is the order in which the out-of-order core fills its
  // scheduler, and a lens's chain (the rows, the division, the model, K, each waiting on the
  // one before) is longer than the scheduler overlaps in program order, so the next division
  // now starts while the model runs. Same operations on each vector: same bits. Measured on
  // AVX2 (Zen 3; BENCH.md, "A lens tile's next steps first"): the radial-tangential SoA call
  // 0.85-0.91 of the vector-after-vector loop's time at N = 1e3. Written without a lambda (at
  // -O2 g++ called one that returned the steps, 1.5x slower: the layout's loads and stores are
  // forced-inline members of SoaTile and InterleavedTile). Interleaved input: see interleaved.
  template <bool StreamU, bool StreamV>
  std::uint32_t soa(const Scalar* RTF_RESTRICT x, const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z,
                    Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v) const noexcept {
    std::uint32_t invalid_bits = 0;
    if constexpr (Lanes::steps_one_vector_ahead && V::width < tile) {
      invalid_bits = next_steps_first(SoaTile<StreamU, StreamV>{x, y, z, u, v});
    } else {
      for (std::size_t i = 0; i < tile; i += V::width) {
        invalid_bits |= soa_vector<StreamU, StreamV>(x + i, y + i, z + i, u + i, v + i) << i;
      }
    }
    return ~invalid_bits & full_tile<tile>;
  }

  // One vector of interleaved points: split into x, y, z by shuffles in registers, and u, v
  // joined the same way; returns one bit per point without a pixel.
  template <bool Stream>
  RTF_ALWAYS_INLINE unsigned interleaved_vector(const Scalar* RTF_RESTRICT xyz,
                                                Scalar* RTF_RESTRICT uv) const noexcept {
    T x, y, z, pu, pv;
    V::load_xyz(xyz, x, y, z);
    const auto invalid = this->project(x, y, z, pu, pv);
    put_uv<Stream>(uv, pu, pv);
    return V::bits(invalid);
  }
  // One tile of them; returns one bit per point with a pixel. A lens camera's tile of more
  // than one group takes each group's steps first, as soa does, where the vectors have 32
  // registers (AVX-512): there the deinterleaved points and the steps of two groups fit, and
  // the radial-tangential interleaved call took 0.86-0.89 of the vector-after-vector loop's
  // time at N = 1e3-1e7 (0.93-0.95 at -O2; the other models with groups narrower than the tile
  // 0.86-0.96; Zen 5, BENCH.md "Interleaved input, next steps first"). With 16 registers (AVX2
  // on Zen 3) it measured 1.2x slower.
  template <bool Stream>
  std::uint32_t interleaved(const Scalar* RTF_RESTRICT xyz, Scalar* RTF_RESTRICT uv) const noexcept {
    std::uint32_t invalid_bits = 0;
    if constexpr (Lanes::steps_one_vector_ahead && V::width < tile && vec<Scalar>::registers >= 32) {
      invalid_bits = next_steps_first(InterleavedTile<Stream>{xyz, uv});
    } else {
      for (std::size_t i = 0; i < tile; i += V::width) {
        invalid_bits |= interleaved_vector<Stream>(xyz + 3 * i, uv + 2 * i) << i;
      }
    }
    return ~invalid_bits & full_tile<tile>;
  }

 private:
  // The tile of `points` (SoaTile or InterleavedTile: its layout's loads and stores), each
  // vector's steps taken before the previous vector's back (soa); returns one bit per point
  // without a pixel.
  template <class Points>
  RTF_ALWAYS_INLINE std::uint32_t next_steps_first(const Points& points) const noexcept {
    std::uint32_t invalid_bits = 0;
    auto steps = points.steps(*this, 0);
    for (std::size_t i = 0; i < tile; i += V::width) {
      auto next = steps;
      const std::size_t j = i + V::width;
      if (j < tile) next = points.steps(*this, j);
      T pu, pv;
      const auto invalid = this->back(steps, pu, pv);
      points.put(i, V::nan_where(invalid, pu), V::nan_where(invalid, pv));
      invalid_bits |= V::bits(invalid) << i;
      steps = next;
    }
    return invalid_bits;
  }
  // A tile's points and pixels, structure of arrays: the steps of the vector at point i, and its
  // pixels stored there.
  template <bool StreamU, bool StreamV>
  struct SoaTile {
    RTF_ALWAYS_INLINE auto steps(const Tiles& tiles, std::size_t i) const noexcept {
      return tiles.steps(V::load(x + i), V::load(y + i), V::load(z + i));
    }
    RTF_ALWAYS_INLINE void put(std::size_t i, T pu, T pv) const noexcept {
      Tiles::put<StreamU>(u + i, pu);
      Tiles::put<StreamV>(v + i, pv);
    }
    const Scalar* RTF_RESTRICT x;
    const Scalar* RTF_RESTRICT y;
    const Scalar* RTF_RESTRICT z;
    Scalar* RTF_RESTRICT u;
    Scalar* RTF_RESTRICT v;
  };
  // The same, interleaved.
  template <bool Stream>
  struct InterleavedTile {
    RTF_ALWAYS_INLINE auto steps(const Tiles& tiles, std::size_t i) const noexcept {
      T x, y, z;
      V::load_xyz(xyz + 3 * i, x, y, z);
      return tiles.steps(x, y, z);
    }
    RTF_ALWAYS_INLINE void put(std::size_t i, T pu, T pv) const noexcept { Tiles::put_uv<Stream>(uv + 2 * i, pu, pv); }
    const Scalar* RTF_RESTRICT xyz;
    Scalar* RTF_RESTRICT uv;
  };

  template <bool Stream>
  static void put(Scalar* to, T a) noexcept {
    if constexpr (Stream) {
      V::stream(to, a);
    } else {
      V::store(to, a);
    }
  }
  template <bool Stream>
  RTF_ALWAYS_INLINE static void put_uv(Scalar* to, T u, T v) noexcept {
    if constexpr (Stream) {
      V::stream_uv(to, u, v);
    } else {
      V::store_uv(to, u, v);
    }
  }
};

/// Streams an output whose cache lines start `shift` points (0 < shift < Tile, the points of a
/// tile) after the tiles do, for one region of consecutive tiles: each tile writes its values
/// into `stage`, after the previous tile's, and the vectors between the two that start on the
/// output's lines are streamed from there. The points before the first such vector and
/// after the last are stored normally. Structure-of-arrays outputs whose u and v have
/// different alignments (two std::vector<double>, three times in four) are streamed so.
template <class Scalar, std::size_t Tile>
struct ShiftedStream {
  using V = vec<Scalar>;
  static constexpr std::size_t tile = Tile;

  /// Where the tile that writes to `out` puts its values.
  Scalar* tile_values() noexcept { return stage + tile; }

  /// After the tile at `out` has written tile_values(): streams the vectors that the
  /// previous tile of the region (at `out` - tile) and this one complete.
  void tile_written(Scalar* out) noexcept {
    if (previous == nullptr) {
      for (std::size_t j = 0; j < shift; ++j) out[j] = stage[tile + j];
    } else {
      for (std::size_t k = 0; k < tile; k += V::width) V::stream(previous + shift + k, V::load(stage + shift + k));
    }
    for (std::size_t k = 0; k < tile; k += V::width) V::store(stage + k, V::load(stage + tile + k));
    previous = out;
  }

  /// After the last tile of the region: its values past the last streamed vector.
  void finish() noexcept {
    if (previous == nullptr) return;
    for (std::size_t j = shift; j < tile; ++j) previous[j] = stage[j];
  }

  std::size_t shift = 0;
  Scalar* previous = nullptr;          // the output of the region's previous tile
  alignas(64) Scalar stage[2 * tile];  // the previous tile's values, then this tile's
};

/// Streams an output `delay` tiles (of Tile points) after the tiles write it, for one region of
/// consecutive tiles: each tile writes its values into the oldest of `delay` staged tiles, once
/// that one has been streamed to where it belongs. For structure-of-arrays outputs whose v lies at u's
/// offset within a 4 KiB page, or near it (two large std::vector<double> do: each is mapped
/// at the same offset in its pages), so that the two streams of streaming stores are half a
/// page apart instead of side by side: on the Zen 3 machine side by side cost 1.8x the time
/// at 10^7 points (BENCH.md, "u and v at the same offset in their pages").
template <class Scalar, std::size_t Tile>
struct DelayedStream {
  using V = vec<Scalar>;
  static constexpr std::size_t tile = Tile;
  static constexpr std::size_t delay = page_bytes / 2 / (tile * sizeof(Scalar));

  /// Where the tile that writes to `out` puts its values: the oldest staged tile, streamed first.
  Scalar* tile_values() noexcept {
    flush(next);
    return staged[next];
  }
  /// After the tile at `out` has written tile_values().
  void tile_written(Scalar* out) noexcept {
    destination[next] = out;
    next = next + 1 == delay ? 0 : next + 1;
  }
  /// After the last tile of the region: streams the tiles still staged, oldest first.
  void finish() noexcept {
    for (std::size_t k = 0; k < delay; ++k) flush(next + k < delay ? next + k : next + k - delay);
  }

  void flush(std::size_t slot) noexcept {
    if (destination[slot] == nullptr) return;
    for (std::size_t k = 0; k < tile; k += V::width) V::stream(destination[slot] + k, V::load(staged[slot] + k));
    destination[slot] = nullptr;
  }

  std::size_t next = 0;  // the slot of the oldest staged tile
  Scalar* destination[delay] = {};
  alignas(64) Scalar staged[delay][tile];
};

/// Fewer than a tile of points (a prologue or a tail): the whole vectors among them projected
/// in place, the last count % width points through one vector padded with NaN (which has no
/// pixel and is not counted), by the same code, copied back.
/// They build their own Tiles: the callers' stays private to their loops, so that the
/// compiler keeps the camera's rows in registers there (a store to u or v could otherwise
/// overwrite an object whose address has escaped, as far as it knows).
template <class Rows, class Scalar>
std::size_t partial_soa(const Rows& m, const Scalar* x, const Scalar* y, const Scalar* z, std::size_t count, Scalar* u,
                        Scalar* v) noexcept {
  constexpr std::size_t width = Tiles<lanes_t<Rows>>::V::width;
  const Tiles<lanes_t<Rows>> tiles(m);
  const auto project = [&](const Scalar* px, const Scalar* py, const Scalar* pz, Scalar* pu, Scalar* pv) {
    return width - simd::popcount(tiles.template soa_vector<false, false>(px, py, pz, pu, pv));
  };
  std::size_t valid = 0;
  std::size_t i = 0;
  for (; i + width <= count; i += width) valid += project(x + i, y + i, z + i, u + i, v + i);
  if (i < count) {
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    alignas(64) Scalar tx[width], ty[width], tz[width], tu[width], tv[width];
    for (std::size_t j = 0; j < width; ++j) {
      tx[j] = i + j < count ? x[i + j] : nan;
      ty[j] = i + j < count ? y[i + j] : nan;
      tz[j] = i + j < count ? z[i + j] : nan;
    }
    valid += project(tx, ty, tz, tu, tv);
    for (std::size_t j = 0; i + j < count; ++j) {
      u[i + j] = tu[j];
      v[i + j] = tv[j];
    }
  }
  return valid;
}
template <class Rows, class Scalar>
std::size_t partial_interleaved(const Rows& m, const Scalar* xyz, std::size_t count, Scalar* uv) noexcept {
  constexpr std::size_t width = Tiles<lanes_t<Rows>>::V::width;
  const Tiles<lanes_t<Rows>> tiles(m);
  const auto project = [&](const Scalar* p, Scalar* q) {
    return width - simd::popcount(tiles.template interleaved_vector<false>(p, q));
  };
  std::size_t valid = 0;
  std::size_t i = 0;
  for (; i + width <= count; i += width) valid += project(xyz + 3 * i, uv + 2 * i);
  if (i < count) {
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    alignas(64) Scalar txyz[3 * width], tuv[2 * width];
    for (std::size_t j = 0; j < 3 * width; ++j) txyz[j] = 3 * i + j < 3 * count ? xyz[3 * i + j] : nan;
    valid += project(txyz, tuv);
    for (std::size_t j = 0; j < 2 * (count - i); ++j) uv[2 * i + j] = tuv[j];
  }
  return valid;
}

/// A camera (with or without a lens) projecting with its Jacobians: project_with_jacobians'
/// operations lane by lane (the pixel as Camera::project has it: project_point's without a
/// lens, project_through_lens' with one; then projection_jacobians). The lens lanes give the
/// steps (without a lens, LensLanes<NoDistortion> only for them), the pinhole lanes the pixel
/// without a lens.
template <class Scalar, class Lens, class Lanes = vec<Scalar>>
struct JacobianLanes : LensLanes<Scalar, Lens, Lanes> {
  using V = Lanes;
  using T = typename V::type;
  static constexpr bool with_lens = !std::is_same_v<Lens, NoDistortion<Scalar>>;
  static_assert(with_lens || !is_lane_pair<Lanes>::value, "rtf: the pinhole's Jacobian lanes are one vector");
  /// The values of a point: u, v, the distorted normalized point (dx, dy), J_pixel_point (6),
  /// J_pixel_pose (12), and the constants 1 and 0 of J_pixel_intrinsics; every one is to be
  /// written NaN where the point has no pixel (nan_where as it is stored: one "or" each).
  enum Entry : std::size_t { u, v, dx, dy, point, pose = point + 6, one = pose + 12, zero, entries };

  explicit JacobianLanes(const JacobianRows<Scalar, Lens>& m) noexcept
      : LensLanes<Scalar, Lens, Lanes>(m.camera), pinhole(m.pinhole) {}

  /// Every Entry of the points (x, y, z) into e (not yet NaN where there is no pixel); returns
  /// the lanes without a pixel.
  RTF_ALWAYS_INLINE typename V::mask project(T x, T y, T z, T* e) const noexcept {
    const typename LensLanes<Scalar, Lens, Lanes>::Steps s = this->steps(x, y, z);
    typename V::mask invalid;
    T d[4];
    if constexpr (with_lens) {
      this->model.distort_with_jacobian(s.nx, s.ny, e[dx], e[dy], d);
      this->to_pixel(e[dx], e[dy], e[u], e[v]);
      invalid = V::invalid(s.inv_z, e[u], e[v]);
    } else {
      invalid = pinhole.back(pinhole.front(x, y, z), e[u], e[v]);
      e[dx] = s.nx;
      e[dy] = s.ny;
    }
    T rows[12];
    for (int i = 0; i < 12; ++i) rows[i] = as_lanes<V>(this->rt[i]);
    projection_jacobians<with_lens, V>(rows, as_lanes<V>(this->fx), as_lanes<V>(this->fy), as_lanes<V>(this->skew),
                                       s.xc, s.yc, s.zc, s.inv_z, s.nx, s.ny, d, e + point, e + pose);
    e[one] = V::set1(Scalar(1));
    e[zero] = V::set1(Scalar(0));
    return invalid;
  }

  PinholeLanes<Scalar> pinhole;
};

/// The batched projection with Jacobians of one thread: whole vectors of points through
/// JacobianLanes, written to planes (Planes: structure-of-arrays input, each entry one vector
/// store) or to per-point blocks (interleaved input; the vectors staged and taken apart point
/// by point); the last partial vector padded with NaN (no pixel, not counted) and written
/// point by point.
template <bool Planes, class Scalar, class Lens>
struct JacobianWalk {
  using Lanes = JacobianLanes<Scalar, Lens, jacobian_vectors<Scalar, Lens>>;
  using V = typename Lanes::V;
  using T = typename V::type;
  static constexpr std::size_t width = V::width;
  // The entry of JacobianLanes that J_pixel_intrinsics' entry k is: [dx 0 1 0 dy; 0 dy 0 1 0].
  static constexpr std::size_t intrinsics_entry[10] = {Lanes::dx,   Lanes::zero, Lanes::one,  Lanes::zero, Lanes::dy,
                                                       Lanes::zero, Lanes::dy,   Lanes::zero, Lanes::one,  Lanes::zero};

  /// The vector of points at `at` (or `width` scalars of a padded copy), projected into e.
  RTF_ALWAYS_INLINE typename V::mask project(const Scalar* x, const Scalar* y, const Scalar* z, T* e) const noexcept {
    T xv, yv, zv;
    if constexpr (Planes) {
      xv = V::load(x);
      yv = V::load(y);
      zv = V::load(z);
    } else {
      V::load_xyz(x, xv, yv, zv);
    }
    return lanes.project(xv, yv, zv, e);
  }

  /// The entries into one array each, NaN where there is no pixel.
  RTF_ALWAYS_INLINE static void stage(typename V::mask invalid, const T* e, Scalar (*values)[width]) noexcept {
    for (std::size_t k = 0; k < Lanes::entries; ++k) V::store(values[k], V::nan_where(invalid, e[k]));
  }

  /// Writes the values of `count` points, staged one array per entry, from point `at` on.
  void write_points(const Scalar (*values)[width], std::size_t count, std::size_t at) const noexcept {
    constexpr std::size_t pixel_step = Planes ? 1 : 2;
    const auto put = [&](Scalar* base, std::size_t block, std::size_t k, std::size_t e, Scalar value) {
      *JacobianOutputs<Scalar>::entry(base, Planes ? out.planes : 0, block, at + k, e) = value;
    };
    for (std::size_t k = 0; k < count; ++k) {
      if (out.u != nullptr) out.u[pixel_step * (at + k)] = values[Lanes::u][k];
      if (out.v != nullptr) out.v[pixel_step * (at + k)] = values[Lanes::v][k];
      if (out.point != nullptr) {
        for (std::size_t e = 0; e < 6; ++e) put(out.point, 6, k, e, values[Lanes::point + e][k]);
      }
      if (out.pose != nullptr) {
        for (std::size_t e = 0; e < 12; ++e) put(out.pose, 12, k, e, values[Lanes::pose + e][k]);
      }
      if (out.intrinsics != nullptr) {
        for (std::size_t e = 0; e < 10; ++e) put(out.intrinsics, 10, k, e, values[intrinsics_entry[e]][k]);
      }
    }
  }

  /// A whole vector of points at `at`; returns those without a pixel.
  RTF_ALWAYS_INLINE std::size_t vector(const Scalar* x, const Scalar* y, const Scalar* z,
                                       std::size_t at) const noexcept {
    T e[Lanes::entries];
    const typename V::mask invalid = project(x, y, z, e);
    if constexpr (Planes) {
      const auto put = [&](Scalar* to, std::size_t entry) { V::store(to, V::nan_where(invalid, e[entry])); };
      if (out.u != nullptr) put(out.u + at, Lanes::u);
      if (out.v != nullptr) put(out.v + at, Lanes::v);
      if (out.point != nullptr) {
        for (std::size_t k = 0; k < 6; ++k) put(out.point + k * out.planes + at, Lanes::point + k);
      }
      if (out.pose != nullptr) {
        for (std::size_t k = 0; k < 12; ++k) put(out.pose + k * out.planes + at, Lanes::pose + k);
      }
      if (out.intrinsics != nullptr) {
        for (std::size_t k = 0; k < 10; ++k) put(out.intrinsics + k * out.planes + at, intrinsics_entry[k]);
      }
    } else if constexpr (has_row_stores) {
      write_blocks(invalid, e, at);
    } else {
      alignas(64) Scalar values[Lanes::entries][width];
      stage(invalid, e, values);
      write_points(values, width, at);
    }
    return simd::popcount(V::bits(invalid));
  }

  /// Whether the vectors store per-point rows (V::store_rows), which write_blocks needs.
  template <class Vec, class = void>
  struct row_stores : std::false_type {};
  template <class Vec>
  struct row_stores<Vec, decltype(Vec::store_rows(static_cast<Scalar*>(nullptr), 0, T(), T()))> : std::true_type {};
  static constexpr bool has_row_stores = row_stores<V>::value;

  /// The per-point blocks of a whole vector by row stores: entries in groups of four (then
  /// two), each group a transpose into the points' rows.
  RTF_ALWAYS_INLINE void write_blocks(typename V::mask invalid, const T* e, std::size_t at) const noexcept {
    const auto at_nan = [&](std::size_t entry) { return V::nan_where(invalid, e[entry]); };
    if (out.u != nullptr && out.v == out.u + 1) {
      V::store_rows(out.u + 2 * at, 2, at_nan(Lanes::u), at_nan(Lanes::v));
    } else {
      alignas(64) Scalar values[Lanes::entries][width];
      stage(invalid, e, values);
      const JacobianWalk pixels_only{lanes, {out.u, out.v, nullptr, nullptr, nullptr, 0}};
      pixels_only.write_points(values, width, at);
    }
    if (out.point != nullptr) {
      Scalar* const p = out.point + 6 * at;
      V::store_rows(p, 6, at_nan(Lanes::point), at_nan(Lanes::point + 1), at_nan(Lanes::point + 2),
                    at_nan(Lanes::point + 3));
      V::store_rows(p + 4, 6, at_nan(Lanes::point + 4), at_nan(Lanes::point + 5));
    }
    if (out.pose != nullptr) {
      for (std::size_t g = 0; g < 12; g += 4) {
        V::store_rows(out.pose + 12 * at + g, 12, at_nan(Lanes::pose + g), at_nan(Lanes::pose + g + 1),
                      at_nan(Lanes::pose + g + 2), at_nan(Lanes::pose + g + 3));
      }
    }
    if (out.intrinsics != nullptr) {
      Scalar* const p = out.intrinsics + 10 * at;
      const T one = at_nan(Lanes::one), zero = at_nan(Lanes::zero), dx = at_nan(Lanes::dx), dy = at_nan(Lanes::dy);
      V::store_rows(p, 10, dx, zero, one, zero);
      V::store_rows(p + 4, 10, dy, zero, dy, zero);
      V::store_rows(p + 8, 10, one, zero);
    }
  }

  /// The last count < width points from `at` on, through a copy padded with NaN; returns those
  /// without a pixel.
  std::size_t partial(const Scalar* x, const Scalar* y, const Scalar* z, std::size_t at,
                      std::size_t count) const noexcept {
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    alignas(64) Scalar padded[3 * width];  // planes: x, y, z; blocks: interleaved
    for (std::size_t k = 0; k < width; ++k) {
      for (std::size_t c = 0; c < 3; ++c) {
        if constexpr (Planes) {
          padded[c * width + k] = k < count ? (c == 0 ? x : c == 1 ? y : z)[at + k] : nan;
        } else {
          padded[3 * k + c] = k < count ? x[3 * (at + k) + c] : nan;
        }
      }
    }
    T e[Lanes::entries];
    const typename V::mask invalid = project(padded, padded + width, padded + 2 * width, e);
    alignas(64) Scalar values[Lanes::entries][width];
    stage(invalid, e, values);
    write_points(values, count, at);
    return simd::popcount(V::bits(invalid)) - (width - count);
  }

  const Lanes lanes;
  const JacobianOutputs<Scalar> out;
};

/// Projects n points with their Jacobians, one thread (JacobianWalk); returns the points with
/// a pixel.
template <bool Planes, class Scalar, class Lens>
std::size_t jacobians_serial(const JacobianRows<Scalar, Lens>& m, const Scalar* RTF_RESTRICT x,
                             const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z, std::size_t n,
                             const JacobianOutputs<Scalar>& out) noexcept {
  using Walk = JacobianWalk<Planes, Scalar, Lens>;
  constexpr std::size_t width = Walk::width;
  const Walk walk{typename Walk::Lanes(m), out};
  std::size_t invalid = 0;
  std::size_t i = 0;
  for (; i + width <= n; i += width) {
    if constexpr (Planes) {
      invalid += walk.vector(x + i, y + i, z + i, i);
    } else {
      invalid += walk.vector(x + 3 * i, nullptr, nullptr, i);
    }
  }
  if (i < n) invalid += walk.partial(x, y, z, i, n - i);
  return n - invalid;
}

/// jacobians_serial split across the OpenMP threads.
template <bool Planes, class Scalar, class Lens>
std::size_t jacobians_parallel(const JacobianRows<Scalar, Lens>& m, const Scalar* x, const Scalar* y, const Scalar* z,
                               std::size_t n, const JacobianOutputs<Scalar>& out) noexcept {
  return split_across_threads(n, [&](std::size_t begin, std::size_t end) {
    if constexpr (Planes) {
      return jacobians_serial<true>(m, x + begin, y + begin, z + begin, end - begin, out.from(begin));
    } else {
      return jacobians_serial<false>(m, x + 3 * begin, y, z, end - begin, out.from(begin));
    }
  });
}

/// Prefetches the `scalars` consecutive scalars per point of the tile (of `tile` points)
/// prefetch_ahead<tile> points after the one at `at`, when it lies before `n`. A macro, not a
/// function: g++ 12 deems a function whose only effect is a conditional prefetch free of side
/// effects (-fipa-pure-const) and deletes every call to it.
#define RTF_DETAIL_PREFETCH_AHEAD(p, scalars, at, n, tile)                    \
  do {                                                                        \
    if ((at) + prefetch_ahead<tile> + (tile) <= (n)) {                        \
      const std::size_t bytes = (tile) * (scalars) * sizeof(*(p));            \
      simd::prefetch((p) + (scalars) * ((at) + prefetch_ahead<tile>), bytes); \
    }                                                                         \
  } while (false)

/// Sums f(at, region) over the start `at` of every whole tile of Tile points in [begin, n) and sets
/// `end` to the first point after them. For streamed (large) batches: the tiles are taken
/// from `regions` (1 to max_streamed_regions) equal regions in turn (`region` 0 to regions - 1;
/// the tiles left after them follow the last region's, and belong to it), because on some
/// cores one sequential read stream is held back by the per-stream hardware prefetch; with the
/// regions and a software prefetch of each tile `prefetch_ahead` points early, both layouts
/// come within a few tenths of the memory floor (default_streamed_regions: how many, per maker).
template <std::size_t Tile, class F>
std::size_t sum_over_streamed_tiles(std::size_t begin, std::size_t n, std::size_t regions, std::size_t& end,
                                    F f) noexcept {
  constexpr std::size_t tile = Tile;
  const std::size_t per_region = (n - begin) / tile / regions * tile;
  std::size_t sum = 0;
  for (std::size_t t = 0; t < per_region; t += tile) {
    for (std::size_t r = 0; r < regions; ++r) sum += f(begin + r * per_region + t, r);
  }
  std::size_t i = begin + regions * per_region;
  for (; i + tile <= n; i += tile) sum += f(i, regions - 1);
  end = i;
  return sum;
}

/// The vectors of points of an in-cache batch, structure of arrays, for one_vector_ahead.
template <class Scalar>
struct SoaVectors {
  using V = vec<Scalar>;
  using Ahead = typename PinholeLanes<Scalar>::Ahead;
  RTF_ALWAYS_INLINE Ahead front(std::size_t at) const noexcept {
    return tiles.front(V::load(x + at), V::load(y + at), V::load(z + at));
  }
  // Returns the points without a pixel.
  RTF_ALWAYS_INLINE std::size_t back(const Ahead& ahead, std::size_t at) const noexcept {
    typename V::type pu, pv;
    const typename V::mask invalid = tiles.back(ahead, pu, pv);
    V::store_nan_where(u + at, invalid, pu);
    V::store_nan_where(v + at, invalid, pv);
    return simd::popcount(V::bits(invalid));
  }
  Tiles<PinholeLanes<Scalar>> tiles;
  const Scalar* RTF_RESTRICT x;
  const Scalar* RTF_RESTRICT y;
  const Scalar* RTF_RESTRICT z;
  Scalar* RTF_RESTRICT u;
  Scalar* RTF_RESTRICT v;
};
/// The same, interleaved.
template <class Scalar>
struct InterleavedVectors {
  using V = vec<Scalar>;
  using Ahead = typename PinholeLanes<Scalar>::Ahead;
  RTF_ALWAYS_INLINE Ahead front(std::size_t at) const noexcept {
    typename V::type x, y, z;
    V::load_xyz(xyz + 3 * at, x, y, z);
    return tiles.front(x, y, z);
  }
  RTF_ALWAYS_INLINE std::size_t back(const Ahead& ahead, std::size_t at) const noexcept {
    typename V::type pu, pv;
    const typename V::mask invalid = tiles.back(ahead, pu, pv);
    V::store_uv(uv + 2 * at, V::nan_where(invalid, pu), V::nan_where(invalid, pv));
    return simd::popcount(V::bits(invalid));
  }
  Tiles<PinholeLanes<Scalar>> tiles;
  const Scalar* RTF_RESTRICT xyz;
  Scalar* RTF_RESTRICT uv;
};

/// Projects the n points (whole vectors) of `vectors` in cache, calling each vector's
/// front one vector ahead of its back; returns the points with a pixel. In cache the
/// kernel is bound by the division, and program order is the order in which the
/// out-of-order core fills its scheduler: with the next vector's multiply-adds and division
/// placed before this vector's products, test and stores, the division's inputs are ready
/// sooner and the divider idles less. Two vectors per iteration, so that `even` and `odd`
/// keep their registers (handing the next vector's values to the current one would cost a
/// register copy each). Two vectors in flight and the camera's fourteen numbers take about
/// 24 registers: it runs where there are 32 (AVX-512); with 16 (AVX, SSE2) it would spill, and
/// those keep the tile loop (BENCH.md, "Kernel design"). Forced inline into its caller,
/// whose `vectors` is a local whose address never escapes: called out of line it reads the
/// camera's numbers through a reference, which the stores through u and v might alias (the
/// vector types may alias anything), so every vector reloads all fourteen after the previous
/// one's stores: at -O2 the SoA loop took 1.7-2.7x the inlined loop's time at N = 1e3
/// (BENCH.md, "The in-cache loop inlined").
template <class Vectors>
RTF_ALWAYS_INLINE std::size_t one_vector_ahead(const Vectors& vectors, std::size_t n) noexcept {
  constexpr std::size_t step = Vectors::V::width;
  if (n == 0) return 0;
  std::size_t invalid = 0;
  std::size_t at = 0;
  auto even = vectors.front(at);
  for (; at + 2 * step < n; at += 2 * step) {
    const auto odd = vectors.front(at + step);
    invalid += vectors.back(even, at);
    even = vectors.front(at + 2 * step);
    invalid += vectors.back(odd, at + step);
  }
  if (at + step < n) {  // an even count: one vector left after `even`
    const auto odd = vectors.front(at + step);
    invalid += vectors.back(even, at);
    even = odd;
    at += step;
  }
  invalid += vectors.back(even, at);
  return n - invalid;
}

/// Structure of arrays, one thread: x, y, z in, u, v out. With `regions` > 0 (project_kernel.hpp's
/// regions_to_stream), the batch is walked in that many regions and the outputs are
/// written with streaming stores after a prologue that aligns u to a cache line; v is
/// streamed directly when that aligns it too (DelayedStream when it also lies near u's offset
/// in a page), through ShiftedStream otherwise. (Normal stores are used when u or v is not
/// aligned to its scalar.)
template <class Rows, class Scalar>
std::size_t soa_serial(const Rows& m, const Scalar* RTF_RESTRICT x, const Scalar* RTF_RESTRICT y,
                       const Scalar* RTF_RESTRICT z, std::size_t n, Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v,
                       std::size_t regions) noexcept {
  using Lanes = lanes_t<Rows>;
  constexpr std::size_t tile = Lanes::tile;
  const Tiles<Lanes> tiles(m);  // its address never escapes: see partial_soa
  std::size_t valid = 0;
  std::size_t i = 0;
  const std::size_t prologue = regions > 0 ? points_until_aligned(u, 1, stream_alignment) : never;
  const std::size_t shift =
      prologue != never && prologue < n ? points_until_aligned(v + prologue, 1, stream_alignment) : never;
  if (shift != never && prologue > 0) valid += partial_soa(m, x, y, z, prologue, u, v);
  // The streamed tiles with v written through one stage per region (ShiftedStream, DelayedStream).
  const auto through_stages = [&](auto& stages) {
    valid += sum_over_streamed_tiles<tile>(prologue, n, regions, i, [=, &stages](std::size_t at, std::size_t region) {
      RTF_DETAIL_PREFETCH_AHEAD(x, 1, at, n, tile);
      RTF_DETAIL_PREFETCH_AHEAD(y, 1, at, n, tile);
      RTF_DETAIL_PREFETCH_AHEAD(z, 1, at, n, tile);
      auto& s = stages[region];
      const std::size_t count =
          simd::popcount(tiles.template soa<true, false>(x + at, y + at, z + at, u + at, s.tile_values()));
      s.tile_written(v + at);
      return count;
    });
    for (std::size_t r = 0; r < regions; ++r) stages[r].finish();
    simd::stream_fence();
  };
  if (shift == 0 && near_in_page(u, v)) {
    DelayedStream<Scalar, tile> delayed[max_streamed_regions];
    through_stages(delayed);
  } else if (shift == 0) {
    valid += sum_over_streamed_tiles<tile>(prologue, n, regions, i, [=](std::size_t at, std::size_t) {
      RTF_DETAIL_PREFETCH_AHEAD(x, 1, at, n, tile);
      RTF_DETAIL_PREFETCH_AHEAD(y, 1, at, n, tile);
      RTF_DETAIL_PREFETCH_AHEAD(z, 1, at, n, tile);
      return simd::popcount(tiles.template soa<true, true>(x + at, y + at, z + at, u + at, v + at));
    });
    simd::stream_fence();
  } else if (shift != never) {
    ShiftedStream<Scalar, tile> shifted[max_streamed_regions];
    for (auto& s : shifted) s.shift = shift;
    through_stages(shifted);
  } else if constexpr (vec<Scalar>::registers < 32 || !Lanes::splits_at_division) {  // see one_vector_ahead
    for (; i + tile <= n; i += tile) {
      valid += simd::popcount(tiles.template soa<false, false>(x + i, y + i, z + i, u + i, v + i));
    }
  } else {
    i = n / tile * tile;
    valid += one_vector_ahead(SoaVectors<Scalar>{tiles, x, y, z, u, v}, i);
  }
  if (i < n) valid += partial_soa(m, x + i, y + i, z + i, n - i, u + i, v + i);
  return valid;
}

/// Interleaved, one thread: x0 y0 z0 x1 ... in, u0 v0 u1 ... out; `regions` and streaming as above.
template <class Rows, class Scalar>
std::size_t interleaved_serial(const Rows& m, const Scalar* RTF_RESTRICT xyz, std::size_t n, Scalar* RTF_RESTRICT uv,
                               std::size_t regions) noexcept {
  using Lanes = lanes_t<Rows>;
  constexpr std::size_t tile = Lanes::tile;
  const Tiles<Lanes> tiles(m);  // its address never escapes: see partial_soa
  std::size_t valid = 0;
  std::size_t i = 0;
  const std::size_t prologue = regions > 0 ? points_until_aligned(uv, 2, stream_alignment) : never;
  if (prologue != never && prologue < n) {
    if (prologue > 0) valid += partial_interleaved(m, xyz, prologue, uv);
    valid += sum_over_streamed_tiles<tile>(prologue, n, regions, i, [=](std::size_t at, std::size_t) {
      RTF_DETAIL_PREFETCH_AHEAD(xyz, 3, at, n, tile);
      return simd::popcount(tiles.template interleaved<true>(xyz + 3 * at, uv + 2 * at));
    });
    simd::stream_fence();
  } else if constexpr (vec<Scalar>::registers < 32 || !Lanes::splits_at_division) {
    for (; i + tile <= n; i += tile) {
      valid += simd::popcount(tiles.template interleaved<false>(xyz + 3 * i, uv + 2 * i));
    }
  } else {
    i = n / tile * tile;
    valid += one_vector_ahead(InterleavedVectors<Scalar>{tiles, xyz, uv}, i);
  }
  if (i < n) valid += partial_interleaved(m, xyz + 3 * i, n - i, uv + 2 * i);
  return valid;
}

/// Structure of arrays on this instruction set, split across the OpenMP threads, each part
/// walked by soa_serial (the dispatch calls soa_serial itself for a serial call).
template <class Rows, class Scalar>
std::size_t soa_parallel(const Rows& m, const Scalar* x, const Scalar* y, const Scalar* z, std::size_t n, Scalar* u,
                         Scalar* v, std::size_t regions) noexcept {
  return split_across_threads<lanes_t<Rows>::tile>(n, [&](std::size_t begin, std::size_t end) {
    return soa_serial(m, x + begin, y + begin, z + begin, end - begin, u + begin, v + begin, regions);
  });
}

/// Interleaved on this instruction set, split across the threads, as soa_parallel.
template <class Rows, class Scalar>
std::size_t interleaved_parallel(const Rows& m, const Scalar* xyz, std::size_t n, Scalar* uv,
                                 std::size_t regions) noexcept {
  return split_across_threads<lanes_t<Rows>::tile>(n, [&](std::size_t begin, std::size_t end) {
    return interleaved_serial(m, xyz + 3 * begin, end - begin, uv + 2 * begin, regions);
  });
}

/// This instruction set's kernel as one type, for the dispatch (project_kernel.hpp's
/// on_kernel): each entry point serial or split across threads.
struct Kernel {
  template <class Rows, class Scalar>
  static std::size_t soa(const Rows& m, const Scalar* x, const Scalar* y, const Scalar* z, std::size_t n, Scalar* u,
                         Scalar* v, std::size_t regions, bool parallel) noexcept {
    return parallel ? soa_parallel(m, x, y, z, n, u, v, regions) : soa_serial(m, x, y, z, n, u, v, regions);
  }
  template <class Rows, class Scalar>
  static std::size_t interleaved(const Rows& m, const Scalar* xyz, std::size_t n, Scalar* uv, std::size_t regions,
                                 bool parallel) noexcept {
    return parallel ? interleaved_parallel(m, xyz, n, uv, regions) : interleaved_serial(m, xyz, n, uv, regions);
  }
  template <bool Planes, class Scalar, class Lens>
  static std::size_t jacobians(const JacobianRows<Scalar, Lens>& m, const Scalar* x, const Scalar* y, const Scalar* z,
                               std::size_t n, const JacobianOutputs<Scalar>& out, bool parallel) noexcept {
    return parallel ? jacobians_parallel<Planes>(m, x, y, z, n, out) : jacobians_serial<Planes>(m, x, y, z, n, out);
  }
};

#undef RTF_DETAIL_PREFETCH_AHEAD

#endif  // RTF_DETAIL_PROJECTION_TILES
