// File access shared by the subcommands: `-` is stdin, writes are atomic.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "setplay/support/result.hpp"

namespace setplay::cli {

// The most any input may hold: the parser's own limit (ParseLimits::max_input_bytes).
inline constexpr std::size_t kMaxInputBytes = 64u << 20;

// Reads a whole file, or stdin for "-", stopping after max_bytes + 1 bytes: a larger
// input (or /dev/zero) fails with "FILE: input larger than 64 MiB" without being read in
// full. A Failure's message is "FILE: what failed".
Result<std::string> read_input(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// A whole input's bytes in a buffer that is never zero-filled first, as a std::string's
// is: `check` reads a 5 MB file without writing its memory twice.
class InputBytes {
 public:
  std::string_view view() const { return {data_.get(), size_}; }

 private:
  friend Result<InputBytes> read_input_bytes(const std::string& path, std::size_t max_bytes);
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};
// read_input() into InputBytes.
Result<InputBytes> read_input_bytes(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// support::write_file_atomically (setplay/support/files.hpp), the one the server uses too.
Result<void> write_file_atomically(const std::string& path, std::string_view content);

// A command's result: to stdout when `path` is empty or "-", else written atomically.
// On failure prints "setplay COMMAND: why" to stderr and returns false.
bool write_output(const std::string& path, std::string_view text, std::string_view command);

// Flushes stdout and tells whether everything written to it arrived: a full disk or a
// closed pipe must not end in exit status 0. On failure prints why to stderr.
bool flush_stdout();

// The name diagnostics show for an input: "<stdin>" for "-".
std::string display_name(const std::string& path);

}  // namespace setplay::cli
