// The plane geometry lives in core (setplay/geometry.hpp), shared with the executor.
#pragma once

#include "setplay/geometry.hpp"
