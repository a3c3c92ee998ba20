// rtf/rtf.hpp: the umbrella header; includes every public rtf header and nothing else, but for
// <rtf/camera/batched.hpp> (the batched projection kernel; include it where Camera's batched
// project() is called: it is the one header that costs compile time).
#pragma once

#include "rtf/version.hpp"
#include "rtf/error.hpp"
#include "rtf/tolerance.hpp"
#include "rtf/frame.hpp"
#include "rtf/euler.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/transform.hpp"
#include "rtf/transform2.hpp"
#include "rtf/motion.hpp"
#include "rtf/compose.hpp"
#include "rtf/interpolation.hpp"
#include "rtf/projective/homogeneous.hpp"
#include "rtf/projective/line2.hpp"
#include "rtf/projective/affine.hpp"
#include "rtf/projective/projective.hpp"
#include "rtf/camera/pixel.hpp"
#include "rtf/camera/intrinsics.hpp"
#include "rtf/camera/distortion.hpp"
#include "rtf/camera/camera.hpp"
