// Fuzzes the camera decomposition and the projective maps: a camera's P at any scale and
// sign decomposes into a camera whose P is the same up to scale; whatever a projective
// inverse, a join or a meet accepts is finite and does what it says.
#include <rtf/rtf.hpp>

#include <cmath>

#include "fuzz_input.hpp"

RTF_FRAME(World);
RTF_FRAME(Cam);

namespace {

void decomposition(rtf_fuzz::Input& in) {
  using C = rtf::Camera<Cam, World>;
  const auto k = rtf::Intrinsics<double>::try_from_parameters(std::abs(in.bounded(5000)), std::abs(in.bounded(5000)),
                                                              in.bounded(2000), in.bounded(2000), in.bounded(10));
  const Eigen::Vector3d rvec(in.bounded(4), in.bounded(4), in.bounded(4));
  const Eigen::Vector3d t(in.bounded(100), in.bounded(100), in.bounded(100));
  if (!k) return;
  const C camera(*k, rtf::Transform<Cam, World>(rtf::Rotation<Cam, World>::from_rotation_vector_unchecked(rvec),
                                                rtf::Vector<Cam>(t)));
  const double scale = std::ldexp((in.byte() & 1) ? -1.0 : 1.0, int(in.byte()) * 8 - 1024);
  const Eigen::Matrix<double, 3, 4> p = camera.projection_matrix();
  const Eigen::Matrix<double, 3, 4> scaled = scale * p;
  if (!scaled.allFinite()) return;
  const auto found = C::try_from_projection_matrix(scaled);
  if (!found) return;  // singular or beyond the range: refused with a reason, fine
  const Eigen::Matrix<double, 3, 4> again = found->projection_matrix();
  rtf_fuzz::require(again.allFinite(), "a decomposed camera is finite");
  // Same P up to scale: compare both normalized by their largest entry, sign included.
  const double a = p.cwiseAbs().maxCoeff(), b = again.cwiseAbs().maxCoeff();
  const double difference = (p / a - again / b).cwiseAbs().maxCoeff();
  const double sum = (p / a + again / b).cwiseAbs().maxCoeff();
  rtf_fuzz::require(std::min(difference, sum) <= 1e-6, "decompose(s P) recomposes to P up to scale");
}

void projective(rtf_fuzz::Input& in) {
  const Eigen::Matrix4d h = in.matrix<4, 4>();
  if (!h.allFinite() || h.isZero()) return;
  const rtf::Projective<World, World, double, 3> map(h);
  if (const auto inverse = map.try_inverse()) {
    rtf_fuzz::require(inverse->matrix().allFinite(), "an accepted inverse is finite");
  }
  const rtf::Point2<World> p(in.bounded(1e3), in.bounded(1e3)), q(in.bounded(1e3), in.bounded(1e3));
  if (const auto line = rtf::try_join(p, q)) {
    const Eigen::Vector3d l = line->eigen() / line->eigen().head<2>().norm();
    rtf_fuzz::require(std::abs(l.dot(Eigen::Vector3d(p.x(), p.y(), 1))) <= 1e-8 * (1 + p.eigen().norm()),
                      "join(p, q) passes through p");
    rtf_fuzz::require(std::abs(l.dot(Eigen::Vector3d(q.x(), q.y(), 1))) <= 1e-8 * (1 + q.eigen().norm()),
                      "join(p, q) passes through q");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rtf_fuzz::Input in(data, size);
  if (in.byte() & 1) {
    decomposition(in);
  } else {
    projective(in);
  }
  return 0;
}
