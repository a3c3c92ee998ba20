// Explicit instantiation of every class template of rtf in float, so that every member compiles
// (the generic group suite, group_axioms.cpp, instantiates only what it calls). One
// translation unit per scalar: the instantiations are the slowest part of the property tests
// to compile, and apart they build in parallel.
#include "instantiate_all.hpp"
#include "rtf_test.hpp"

RTF_INSTANTIATE_EVERY_CLASS(float, rtf_test::World, rtf_test::Body, rtf_test::Camera)
