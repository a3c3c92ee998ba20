// rtf/rtf.hpp: the umbrella header; includes every public rtf header and nothing else.
#pragma once

#include "rtf/version.hpp"
#include "rtf/error.hpp"
#include "rtf/tolerance.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/transform.hpp"
#include "rtf/motion.hpp"
#include "rtf/compose.hpp"
#include "rtf/parameterize/axis_angle.hpp"
#include "rtf/parameterize/euler.hpp"
#include "rtf/parameterize/interpolation.hpp"
#include "rtf/parameterize/lecture_inverse.hpp"
#include "rtf/parameterize/quaternion.hpp"
