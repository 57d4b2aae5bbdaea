// Files: atomic replacement, the one helper both the CLI (`fmt -w`, `-o FILE`) and the
// server's library store use, so that a save behaves the same from either; a bounded
// whole-file read and a folder's fsync, for every layer that reads or syncs by itself.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "setplay/support/result.hpp"

namespace setplay::support {

enum class WriteStatus : std::uint8_t {
  written,
  exists,  // create_only and the target exists: nothing written
};

struct AtomicWriteOptions {
  // Create a new file, never replace one (link(2) refuses an existing target, so a file
  // created meanwhile by someone else is never overwritten).
  bool create_only = false;
  // `fmt -w` follows a symbolic link on purpose (its target is replaced, the link stays).
  // The library store must not (a link may point outside the library): false writes the
  // folder entry itself, and an entry that is a link is refused.
  bool follow_links = true;
};

// Replaces `path` with `content` so that a reader sees the old or the new file, never a
// mix: a temp file beside it (O_CLOEXEC), write, fchmod, fsync, close (checked), rename,
// fsync of the folder. Keeps the file's mode (0644 for a new file). A symlink is
// followed: its target is replaced and the link stays. A file without write permission
// is refused, as editors do. Stale temp files of the same name (their writer gone, or an
// hour old) are removed first. A Failure's message is "PATH: what failed: why", its
// `where` the path.
Result<WriteStatus> write_file_atomically(const std::filesystem::path& path,
                                          std::string_view content,
                                          const AtomicWriteOptions& options = {});

// The whole of the regular file `path`, if it has at most `max_bytes`; a Failure "PATH:
// cannot read: why", "PATH: not a file" or "PATH: N bytes, more than the M read" (where:
// the path). Reads what it opened: the size is checked on the open descriptor.
Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes);

// fsync(2) of a folder, so that a rename or unlink in it is on disk; false if it could not.
bool sync_folder(const std::filesystem::path& folder);

// Temp files are ".NAME.tmp-PID-XXXXXX" (XXXXXX from mkostemp). For a folder entry of
// that shape, the writer's PID and NAME; otherwise nullopt.
struct TemporaryFile {
  long writer = 0;
  std::string target_name;
};
std::optional<TemporaryFile> parse_temporary_name(std::string_view entry_name);

// Removes the temp files in `folder` whose writer is gone or that are older than
// `max_age` (a PID can be reused; no write takes that long); only those of `target_name`
// when it is given. Nothing else is touched. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& folder,
                                     std::chrono::seconds max_age = std::chrono::hours(1),
                                     std::string_view target_name = {});

}  // namespace setplay::support
