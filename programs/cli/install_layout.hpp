// Where the program finds its data: relative to its own executable, never a path compiled
// in. The build tree has the install layout (build/bin, build/share/setplay, ...), so the
// same rule serves `build/bin/setplay` and `PREFIX/bin/setplay` (docs/architecture.md).
#pragma once

#include <filesystem>
#include <string_view>

namespace setplay::cli {

// The folder of the running executable (/proc/self/exe, symlinks resolved).
std::filesystem::path program_dir();

// PREFIX/share/setplay/NAME, PREFIX being the folder above program_dir().
std::filesystem::path data_dir(std::string_view name);

// A helper program of ours: PREFIX/libexec/setplay/NAME when installed, else NAME beside
// the executable (the build tree).
std::filesystem::path helper_program(std::string_view name);

}  // namespace setplay::cli
