// The plane geometry lives in core (setplay/core/geometry.hpp), shared with the executor.
#pragma once

#include "setplay/core/geometry.hpp"
