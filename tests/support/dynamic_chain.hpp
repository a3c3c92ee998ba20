// tests/support/dynamic_chain.hpp: the frames of the tests' chains of dynamic edges, D0 -> D1
// -> ... -> D10, the FrameTree of such a chain, and its edge set by its index, for tests that
// fill a chain edge by edge in a loop.
#pragma once

#include <rtf/frame.hpp>
#include <rtf/time.hpp>
#include <rtf/transform.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <Eigen/Geometry>

#include <cstddef>
#include <tuple>
#include <utility>

namespace rtf_test {

RTF_FRAME(D0);
RTF_FRAME(D1);
RTF_FRAME(D2);
RTF_FRAME(D3);
RTF_FRAME(D4);
RTF_FRAME(D5);
RTF_FRAME(D6);
RTF_FRAME(D7);
RTF_FRAME(D8);
RTF_FRAME(D9);
RTF_FRAME(D10);

/// Frame Dk.
template <std::size_t K>
using chain_frame = std::tuple_element_t<K, std::tuple<D0, D1, D2, D3, D4, D5, D6, D7, D8, D9, D10>>;

namespace detail {
template <class Edges>
struct dynamic_chain;
template <std::size_t... K>
struct dynamic_chain<std::index_sequence<K...>> {
  using type = rtf::FrameTree<rtf::DynamicEdge<chain_frame<K>, chain_frame<K + 1>>...>;
};

template <class Chain, std::size_t... K>
bool set_chain_edge(Chain& chain, std::size_t edge, const Eigen::Isometry3d& pose, rtf::TimePoint stamp,
                    std::index_sequence<K...>) {
  bool kept = false;
  (void)((edge == K && (kept = chain.set(rtf::Transform<chain_frame<K>, chain_frame<K + 1>>(pose), stamp), true)) ||
         ...);
  return kept;
}
}  // namespace detail

/// The FrameTree of the `Edges` (1 to 10) dynamic edges D0 -> D1 -> ... -> D_Edges.
template <std::size_t Edges>
using DynamicChain = typename detail::dynamic_chain<std::make_index_sequence<Edges>>::type;

/// Inserts `pose` at `stamp` as edge `edge` (D_edge -> D_edge+1) of a FrameTree of the dynamic
/// edges D0 -> D1 -> ... (FrameTree::set's result: false where the edge keeps nothing, or
/// where the chain has no such edge).
template <class Chain>
bool set_chain_edge(Chain& chain, std::size_t edge, const Eigen::Isometry3d& pose, rtf::TimePoint stamp) {
  return detail::set_chain_edge(chain, edge, pose, stamp, std::make_index_sequence<Chain::frame_count - 1>());
}

}  // namespace rtf_test
