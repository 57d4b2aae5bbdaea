// File access shared by the subcommands: `-` is stdin, writes are atomic.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace setplay::cli {

// Reads a whole file, or stdin for "-". On failure returns nullopt and sets `error`.
std::optional<std::string> read_input(const std::string& path, std::string& error);

// Replaces `path` with `content` so that a reader sees the old or the new file, never a
// mix: temp file beside it, fsync, rename, fsync of the folder. Keeps the file mode.
bool write_file_atomically(const std::string& path, std::string_view content, std::string& error);

// The name diagnostics show for an input: "<stdin>" for "-".
std::string display_name(const std::string& path);

}  // namespace setplay::cli
