// rtf/camera/batched.hpp: the batched projection kernel behind Camera::project of many points
// (Points, interleaved and structure-of-arrays buffers); include it where those calls are made.
#pragma once

#include <cstddef>

#include "rtf/camera/camera.hpp"
#include "rtf/camera/detail/project_kernel.hpp"

namespace rtf::detail {

/// Camera's batched calls, on the kernel of rtf/camera/detail/project_kernel.hpp (float
/// and double; the widest instruction set the CPU has, chosen at run time), for a camera's
/// rows: PinholeRows without a lens, LensRows with one of OpenCV's models (RadialTangential,
/// RationalThinPrism, Fisheye); and with Jacobians, JacobianRows of any of them.
template <class Scalar>
struct batched_kernel {
  static constexpr bool available = true;
  template <class Rows>
  static std::size_t interleaved(const Rows& m, const Scalar* xyz, std::size_t n, Scalar* uv) noexcept {
    return project_interleaved(m, xyz, n, uv);
  }
  template <class Rows>
  static std::size_t soa(const Rows& m, const Scalar* x, const Scalar* y, const Scalar* z, std::size_t n, Scalar* u,
                         Scalar* v) noexcept {
    return project_soa(m, x, y, z, n, u, v);
  }
  template <class Lens>
  static std::size_t jacobians(const JacobianRows<Scalar, Lens>& m, const Scalar* x, const Scalar* y, const Scalar* z,
                               std::size_t n, const JacobianOutputs<Scalar>& out) noexcept {
    return project_jacobians(m, x, y, z, n, out);
  }
};

template <>
struct batched_projection<float> : batched_kernel<float> {};
template <>
struct batched_projection<double> : batched_kernel<double> {};

}  // namespace rtf::detail
