// eigen.cpp: the Eigen code rtf's compositions replace, measured by rtf_instructions
// (measured.hpp).
#include "measured.hpp"

void compose_transform_eigen_matrix_vector(const RawPose* a, const RawPose* b, RawPose* out) {
  for (std::size_t i = 0; i < measured_count; ++i) {
    out[i].r.noalias() = a[i].r * b[i].r;
    out[i].t.noalias() = a[i].r * b[i].t + a[i].t;
  }
}

void compose_transform_eigen_isometry(const Eigen::Isometry3d* a, const Eigen::Isometry3d* b, Eigen::Isometry3d* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i] = a[i] * b[i];
}

void compose_rotation_eigen(const Eigen::Matrix3d* a, const Eigen::Matrix3d* b, Eigen::Matrix3d* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i].noalias() = a[i] * b[i];
}

void transform_point_eigen_matrix_vector(const RawPose* t, const Eigen::Vector3d* p, Eigen::Vector3d* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i].noalias() = t[i].r * p[i] + t[i].t;
}

void transform_point_eigen_isometry(const Eigen::Isometry3d* t, const Eigen::Vector3d* p, Eigen::Vector3d* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i] = t[i] * p[i];
}
