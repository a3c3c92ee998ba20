// rtf/rtf.hpp: the umbrella header; includes every public rtf header and nothing else, but for
// two that cost compile time to every file that includes them: <rtf/camera/batched.hpp> (the
// batched projection kernel; include it where Camera's batched project() is called) and
// <rtf/tree/frame_tree.hpp> (frame trees, with <chrono> and the stamped histories; include it
// where a FrameTree is declared).
#pragma once

// Foundation: version, errors, tolerances, frame tags, Euler-angle sequences.
#include "rtf/error.hpp"
#include "rtf/euler.hpp"
#include "rtf/frame.hpp"
#include "rtf/tolerance.hpp"
#include "rtf/version.hpp"

// Values: points and vectors, rotations and rigid transforms of space and of the plane.
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/tangent.hpp"
#include "rtf/tangent2.hpp"
#include "rtf/transform.hpp"
#include "rtf/transform2.hpp"

// Operations: basic motions, textbook sequences, Denavit-Hartenberg links, interpolation.
#include "rtf/compose.hpp"
#include "rtf/dh.hpp"
#include "rtf/interpolation.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/lie/jacobians.hpp"
#include "rtf/lie/plus_minus.hpp"
#include "rtf/lie/se2.hpp"
#include "rtf/lie/se3.hpp"
#include "rtf/lie/so2.hpp"
#include "rtf/lie/so3.hpp"
#include "rtf/motion.hpp"

// Projective geometry: homogeneous points, lines, affine and projective maps.
#include "rtf/projective/affine.hpp"
#include "rtf/projective/homogeneous.hpp"
#include "rtf/projective/line2.hpp"
#include "rtf/projective/projective.hpp"

// Cameras: pixels, intrinsics, lens models, the pinhole camera.
#include "rtf/camera/camera.hpp"
#include "rtf/camera/distortion.hpp"
#include "rtf/camera/intrinsics.hpp"
#include "rtf/camera/pixel.hpp"
#include "rtf/camera/wide_angle.hpp"
