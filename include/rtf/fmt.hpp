// rtf/fmt.hpp: fmt::formatter for every type of rtf that prints, so that fmt::format("{}", x)
// and fmt::print write what `std::cout << x` writes (the frames' names and the values):
//
//   fmt::print("{}\n", T_world_camera);   // Transform<World, Camera> and its matrix
//   spdlog::info("tool at {}", p);        // Point<World>(0.1, 0.2, 0.3)
//
// Optional: include it only with fmt (9 or later; Debian's libfmt-dev) on the include path;
// rtf.hpp does not. Each formatter is fmt's ostream_formatter over rtf's operator<<, so the
// two never disagree; fmt's fill, alignment and width apply to the whole text.
#pragma once

#include <fmt/ostream.h>

#include "rtf/rtf.hpp"

namespace fmt {

// Points, vectors and their batches.
template <class F, class S>
struct formatter<rtf::Point<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Vector<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Point2<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Vector2<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Points<F, S>> : ostream_formatter {};

// Rotations, their parameters, transforms and their tangents.
template <class S>
struct formatter<rtf::AxisAngle<S>> : ostream_formatter {};
template <class S, class Sequence>
struct formatter<rtf::EulerAngles<S, Sequence>> : ostream_formatter {};
template <class To, class From, class S>
struct formatter<rtf::Rotation<To, From, S>> : ostream_formatter {};
template <class To, class From, class S>
struct formatter<rtf::Rotation2<To, From, S>> : ostream_formatter {};
template <class To, class From, class S>
struct formatter<rtf::Transform<To, From, S>> : ostream_formatter {};
template <class To, class From, class S>
struct formatter<rtf::Transform2<To, From, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::RotationVector<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Twist<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::RotationAngle<F, S>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Twist2<F, S>> : ostream_formatter {};
template <class Out, class In, class S>
struct formatter<rtf::Jacobian<Out, In, S>> : ostream_formatter {};

// The projective plane and space.
template <class To, class From, class S, int Dim>
struct formatter<rtf::Affine<To, From, S, Dim>> : ostream_formatter {};
template <class To, class From, class S, int Dim>
struct formatter<rtf::Projective<To, From, S, Dim>> : ostream_formatter {};
template <class F, class S, int Dim>
struct formatter<rtf::Homogeneous<F, S, Dim>> : ostream_formatter {};
template <class F, class S>
struct formatter<rtf::Line2<F, S>> : ostream_formatter {};

// Cameras.
template <class S>
struct formatter<rtf::Intrinsics<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::NoDistortion<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::RadialTangential<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::RationalThinPrism<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::Fisheye<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::Unified<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::ExtendedUnified<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::DoubleSphere<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::FieldOfView<S>> : ostream_formatter {};
template <class Cam, class World, class Model>
struct formatter<rtf::Camera<Cam, World, Model>> : ostream_formatter {};
template <class S>
struct formatter<rtf::Pixel<S>> : ostream_formatter {};
template <class S>
struct formatter<rtf::Pixels<S>> : ostream_formatter {};

}  // namespace fmt
