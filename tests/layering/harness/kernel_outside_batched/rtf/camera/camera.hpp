#pragma once
#include "rtf/camera/detail/simd.hpp"
