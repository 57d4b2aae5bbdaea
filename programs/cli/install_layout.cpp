#include "install_layout.hpp"

#include <system_error>

namespace setplay::cli {

namespace fs = std::filesystem;

fs::path program_dir() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path(error) : self.parent_path();
}

fs::path data_dir(std::string_view name) {
  return program_dir().parent_path() / "share" / "setplay" / name;
}

fs::path helper_program(std::string_view name) {
  const fs::path bin = program_dir();
  const fs::path installed = bin.parent_path() / "libexec" / "setplay" / name;
  std::error_code error;
  return fs::exists(installed, error) ? installed : bin / name;
}

}  // namespace setplay::cli
