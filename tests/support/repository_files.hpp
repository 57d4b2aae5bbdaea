// Test helper: reads a file of this repository (fixtures, docs, the setplays library);
// the core and terminal tests include it from tests/support.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace setplay::test_support {

// `relative` is a path from the repository root, e.g. "tests/fixtures/thesis_corner.setplay".
inline std::string read_repository_file(const std::string& relative) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace setplay::test_support
