#pragma once
#include "rtf/camera/camera.hpp"
