// Tests for rtf/frame.hpp: frame tags, names, and the composition checks' logic.
#include <rtf/frame.hpp>

#include <string>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

struct PlainFrame {};
namespace robot {
struct Gripper {};
RTF_FRAME(Wrist);
RTF_NAMED_FRAME(BaseLink, "base_link");
}  // namespace robot

using namespace rtf_test;

TEST_CASE("frame: RTF_FRAME gives the name it was declared with") {
  CHECK(rtf::frame_name<World>() == "World");
  CHECK(rtf::frame_name<robot::Wrist>() == "Wrist");
}

TEST_CASE("frame: RTF_NAMED_FRAME gives the name it is given, not the type's") {
  CHECK(rtf::frame_name<robot::BaseLink>() == "base_link");
  static_assert(std::is_empty_v<robot::BaseLink>);
}

TEST_CASE("frame: a plain struct is named after its type, namespace included") {
  CHECK(rtf::frame_name<PlainFrame>() == "PlainFrame");
  CHECK(rtf::frame_name<robot::Gripper>() == "robot::Gripper");
  CHECK(rtf::frame_name<rtf::DefaultFrame>() == "DefaultFrame");
}

TEST_CASE("frame: frame_name is usable at compile time") {
  constexpr std::string_view name = rtf::frame_name<PlainFrame>();
  static_assert(name.size() == 10);
  CHECK(std::string(name) == "PlainFrame");
}

TEST_CASE("frame: tags are empty types") {
  STATIC_REQUIRE(std::is_empty_v<World>);
  STATIC_REQUIRE(std::is_empty_v<rtf::DefaultFrame>);
  STATIC_REQUIRE(std::is_empty_v<PlainFrame>);
}

TEST_CASE("frame: the chaining check accepts exactly X<A, B> * Y<B, C>") {
  STATIC_REQUIRE(rtf::detail::frames_must_chain<World, Body, Body, Camera>::value);
  STATIC_REQUIRE(rtf::detail::frames_must_chain<World, World, World, Body>::value);
  STATIC_REQUIRE(rtf::detail::frames_must_chain<World, Body, Body, Body>::value);
}

TEST_CASE("frame: a failed chain is classified by the shape of the mistake") {
  // pose<World, Body> * motion<World, World>: a fixed-frame motion on the wrong side.
  using fixed_on_right = rtf::detail::chain_diagnosis<World, Body, World, World>;
  STATIC_REQUIRE(fixed_on_right::fixed_motion_on_right);
  // motion<Body, Body> * pose<World, Body>: a current-frame motion on the wrong side.
  using current_on_left = rtf::detail::chain_diagnosis<Body, Body, World, Body>;
  STATIC_REQUIRE(current_on_left::current_motion_on_left);
  // <World, Body> * <Camera, World> chains the other way round.
  STATIC_REQUIRE(rtf::detail::chain_diagnosis<World, Body, Camera, World>::reversed);
  // Shared From frame, shared To frame, nothing in common.
  STATIC_REQUIRE(rtf::detail::chain_diagnosis<World, Body, Camera, Body>::share_from);
  STATIC_REQUIRE(rtf::detail::chain_diagnosis<World, Body, World, Camera>::share_to);
  STATIC_REQUIRE(rtf::detail::chain_diagnosis<World, Body, Camera, Link>::unrelated);
}
