// Numbers as the files write them: the setplay printer, the scenario and the strategy
// edits all print a number the same way, so that a value dragged in one editor reads the
// same in another.
#pragma once

#include <string>

namespace setplay {

// The shortest plain decimal that reads back exactly: 52, -29.5; 0 for -0 and for a
// value that is not finite (no file can write it).
std::string print_number(double value);

}  // namespace setplay
