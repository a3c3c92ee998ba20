// rtf.cpp: rtf's compositions, measured by rtf_instructions (measured.hpp).
#include "measured.hpp"

void compose_transform_rtf(const rtf::Transform<World, Body>* a, const rtf::Transform<Body, Tool>* b,
                           rtf::Transform<World, Tool>* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i] = a[i] * b[i];
}

void compose_rotation_rtf(const rtf::Rotation<World, Body>* a, const rtf::Rotation<Body, Tool>* b,
                          rtf::Rotation<World, Tool>* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i] = a[i] * b[i];
}

void transform_point_rtf(const rtf::Transform<World, Body>* t, const rtf::Point<Body>* p, rtf::Point<World>* out) {
  for (std::size_t i = 0; i < measured_count; ++i) out[i] = t[i] * p[i];
}
