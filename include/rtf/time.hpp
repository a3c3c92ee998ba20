// rtf/time.hpp: TimePoint, the stamp of a transform in rtf's frame trees and interop.
#pragma once

#include <chrono>

namespace rtf {

/// The stamp of a transform: nanoseconds of the system clock since its epoch, the type of
/// tf2::TimePoint (ROS 2) and the resolution of ROS's time stamps.
using TimePoint = std::chrono::time_point<std::chrono::system_clock, std::chrono::nanoseconds>;

}  // namespace rtf
