#pragma once
#include "rtf/rotation.hpp"
