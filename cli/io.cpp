#include "io.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>

namespace setplay::cli {

namespace fs = std::filesystem;

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

namespace {

std::string size_text(std::size_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// Closes a descriptor we opened; stdin stays open.
struct Descriptor {
  int fd = -1;
  bool owned = false;
  ~Descriptor() {
    if (owned) ::close(fd);
  }
};

}  // namespace

std::optional<std::string> read_input(const std::string& path, std::string& error,
                                      std::size_t max_bytes) {
  const std::string name = display_name(path);
  Descriptor input;
  if (path == "-") {
    input.fd = STDIN_FILENO;
  } else {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      error = path + ": is a directory";
      return std::nullopt;
    }
    input.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (input.fd < 0) {
      error = path + ": cannot open: " + std::strerror(errno);
      return std::nullopt;
    }
    input.owned = true;
  }
  const std::string too_large = name + ": input larger than " + size_text(max_bytes);
  // One read into the final buffer for a regular file (its size + 1, to see the end);
  // a device or a pipe grows it by doubling. The limit holds while reading: a device or
  // a pipe without end (/dev/zero) stops one byte past it instead of filling memory.
  std::size_t expected = 1 << 16;
  struct stat info {};
  if (::fstat(input.fd, &info) == 0 && S_ISREG(info.st_mode)) {
    if (static_cast<std::uint64_t>(info.st_size) > max_bytes) {
      error = too_large;
      return std::nullopt;
    }
    expected = static_cast<std::size_t>(info.st_size) + 1;
  }
  std::string content(std::min(expected, max_bytes + 1), '\0');
  std::size_t used = 0;
  while (used <= max_bytes) {
    if (used == content.size())
      content.resize(std::min(std::max<std::size_t>(2 * content.size(), 1 << 16), max_bytes + 1));
    const ssize_t got = ::read(input.fd, content.data() + used, content.size() - used);
    if (got < 0) {
      if (errno == EINTR) continue;
      error = name + ": read failed: " + std::strerror(errno);
      return std::nullopt;
    }
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  if (used > max_bytes) {
    error = too_large;
    return std::nullopt;
  }
  content.resize(used);
  return content;
}

namespace {

bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t written = ::write(fd, content.data(), content.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    content.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

// Our temp files: ".NAME.tmp-PID-XXXXXX", where XXXXXX are mkstemp's six characters.
std::string temp_prefix(const std::string& file_name) { return "." + file_name + ".tmp-"; }

// The writer's PID when `entry` is one of our temp files for `file_name`, else 0.
pid_t temp_writer(const std::string& entry, const std::string& file_name) {
  const std::string prefix = temp_prefix(file_name);
  if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string_view rest = std::string_view(entry).substr(prefix.size());
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string_view::npos || dash > 9 || rest.size() != dash + 7) return 0;
  pid_t pid = 0;
  for (char c : rest.substr(0, dash)) {
    if (c < '0' || c > '9') return 0;
    pid = pid * 10 + (c - '0');
  }
  for (char c : rest.substr(dash + 1))
    if (!std::isalnum(static_cast<unsigned char>(c))) return 0;
  return pid;
}

// A writer killed between mkstemp and rename leaves its temp file behind. Remove those
// of this file whose writer is no longer running, or that are over an hour old (a PID
// can be reused; no write takes that long). Nothing else is touched.
void remove_stale_temps(const fs::path& folder, const std::string& file_name) {
  std::error_code ec;
  const std::time_t now = std::time(nullptr);
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    const pid_t writer = temp_writer(entry, file_name);
    if (writer <= 0) continue;
    struct stat info {};
    if (::lstat(it->path().c_str(), &info) != 0 || !S_ISREG(info.st_mode)) continue;
    const bool writer_gone =
        writer == ::getpid() || (::kill(writer, 0) != 0 && errno == ESRCH);
    const bool old = now - info.st_mtime > 3600;
    if (writer_gone || old) ::unlink(it->path().c_str());
  }
}

}  // namespace

bool write_file_atomically(const std::string& path, std::string_view content, std::string& error) {
  fs::path target(path);
  std::error_code ec;
  // Replacing a symlink by a regular file would cut the link and leave its target old.
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    fs::path resolved = fs::canonical(target, ec);
    if (ec) {
      error = path + ": cannot follow the symbolic link: " + ec.message();
      return false;
    }
    target = std::move(resolved);
  }
  struct stat existing {};
  const bool exists = ::stat(target.c_str(), &existing) == 0;
  if (exists) {
    if (!S_ISREG(existing.st_mode)) {
      error = path + ": not a regular file";
      return false;
    }
    // As editors do: a file without write permission is not replaced behind the
    // owner's back (root passes access(), so the mode bits are checked too).
    if ((existing.st_mode & 0222) == 0 || ::access(target.c_str(), W_OK) != 0) {
      error = path + ": is read-only (no write permission); not rewritten";
      return false;
    }
  }
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string file_name = target.filename().string();
  remove_stale_temps(folder, file_name);
  std::string temp_name = temp_prefix(file_name);
  temp_name += std::to_string(::getpid());
  temp_name += "-XXXXXX";
  std::string temp = (folder / temp_name).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    error = path + ": cannot create a temporary file: " + std::strerror(errno);
    return false;
  }
  const mode_t mode = exists ? (existing.st_mode & 07777) : 0644;
  const bool ok = write_all(fd, content) && ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
  const int saved_errno = errno;
  ::close(fd);
  if (!ok || ::rename(temp.c_str(), target.c_str()) != 0) {
    error = path + ": write failed: " + std::strerror(ok ? errno : saved_errno);
    ::unlink(temp.c_str());
    return false;
  }
  const int folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (folder_fd >= 0) {
    ::fsync(folder_fd);
    ::close(folder_fd);
  }
  return true;
}

bool flush_stdout() {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int saved_errno = errno;
  if (flushed && std::cout.good() && !std::ferror(stdout)) return true;
  std::cerr << "setplay: writing the output failed";
  if (saved_errno != 0) std::cerr << ": " << std::strerror(saved_errno);
  std::cerr << '\n';
  return false;
}

bool write_output(const std::string& path, std::string_view text, std::string_view command) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return true;
  }
  std::string error;
  if (write_file_atomically(path, text, error)) return true;
  std::cerr << "setplay " << command << ": " << error << '\n';
  return false;
}

}  // namespace setplay::cli
