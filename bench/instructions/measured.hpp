// measured.hpp: the functions rtf_instructions measures, each in a translation unit of its
// own (rtf.cpp, eigen.cpp), so that the compiler's choices for one (inlining is decided over
// a whole unit) cannot change the code of another; main.cpp builds the inputs and calls one.
#pragma once

#include <rtf/rtf.hpp>

#include <Eigen/Geometry>

#include <cstddef>

RTF_FRAME(World);
RTF_FRAME(Body);
RTF_FRAME(Tool);

/// How many operations each measured function performs.
inline constexpr std::size_t measured_count = 4096;

/// The hand-written pair a user keeps instead of a transform class (as in bench/core.cpp).
struct RawPose {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
};

// C linkage, so that callgrind's --toggle-collect names them plainly.
extern "C" {
void compose_transform_rtf(const rtf::Transform<World, Body>* a, const rtf::Transform<Body, Tool>* b,
                           rtf::Transform<World, Tool>* out);
void compose_rotation_rtf(const rtf::Rotation<World, Body>* a, const rtf::Rotation<Body, Tool>* b,
                          rtf::Rotation<World, Tool>* out);
void compose_transform_eigen_matrix_vector(const RawPose* a, const RawPose* b, RawPose* out);
void compose_transform_eigen_isometry(const Eigen::Isometry3d* a, const Eigen::Isometry3d* b, Eigen::Isometry3d* out);
void compose_rotation_eigen(const Eigen::Matrix3d* a, const Eigen::Matrix3d* b, Eigen::Matrix3d* out);
void transform_point_rtf(const rtf::Transform<World, Body>* t, const rtf::Point<Body>* p, rtf::Point<World>* out);
void transform_point_eigen_matrix_vector(const RawPose* t, const Eigen::Vector3d* p, Eigen::Vector3d* out);
void transform_point_eigen_isometry(const Eigen::Isometry3d* t, const Eigen::Vector3d* p, Eigen::Vector3d* out);
}
