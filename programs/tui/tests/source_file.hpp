// The tui tests' read of a file of the source tree (the library's setplays and
// strategies), by its path from the repository's root.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace setplay::tui {

inline std::string read_source(const std::string& relative) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace setplay::tui
