// tests/support/instantiate_all.hpp: explicit instantiation of every class template of rtf,
// so that every member compiles (tests/property/instantiate_every_class_*.cpp with exceptions,
// one scalar each; tests/no_exceptions/main.cpp without them). No Catch: the latter builds without it.
#pragma once

#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>

/// Every class template for scalar S, maps from frame B to frame A, cameras of frame Cam in A.
#define RTF_INSTANTIATE_EVERY_CLASS(S, A, B, Cam)                \
  template class rtf::detail::RotationBase<A, B, S, 3>;          \
  template class rtf::detail::RotationBase<A, B, S, 2>;          \
  template class rtf::Rotation<A, B, S>;                         \
  template class rtf::Rotation2<A, B, S>;                        \
  template class rtf::detail::TransformBase<A, B, S, 3>;         \
  template class rtf::detail::TransformBase<A, B, S, 2>;         \
  template class rtf::Transform<A, B, S>;                        \
  template class rtf::Transform2<A, B, S>;                       \
  template class rtf::Vector<A, S>;                              \
  template class rtf::Point<A, S>;                               \
  template class rtf::Vector2<A, S>;                             \
  template class rtf::Point2<A, S>;                              \
  template class rtf::Points<A, S>;                              \
  template class rtf::Affine<A, B, S, 2>;                        \
  template class rtf::Affine<A, B, S, 3>;                        \
  template class rtf::Projective<A, B, S, 2>;                    \
  template class rtf::Projective<A, B, S, 3>;                    \
  template class rtf::Homogeneous<A, S, 2>;                      \
  template class rtf::Homogeneous<A, S, 3>;                      \
  template class rtf::Line2<A, S>;                               \
  template class rtf::Pixel<S>;                                  \
  template class rtf::Pixels<S>;                                 \
  template class rtf::Intrinsics<S>;                             \
  template class rtf::Camera<Cam, A, S>;                         \
  template class rtf::Camera<Cam, A, rtf::RadialTangential<S>>;  \
  template class rtf::Camera<Cam, A, rtf::RationalThinPrism<S>>; \
  template class rtf::Camera<Cam, A, rtf::Fisheye<S>>;           \
  template class rtf::Camera<Cam, A, rtf::Unified<S>>;           \
  template class rtf::Camera<Cam, A, rtf::ExtendedUnified<S>>;   \
  template class rtf::Camera<Cam, A, rtf::DoubleSphere<S>>;      \
  template class rtf::Camera<Cam, A, rtf::FieldOfView<S>>;
