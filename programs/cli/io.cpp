#include "io.hpp"

#include "setplay/support/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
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

namespace {

// Reads all of `path` into a buffer that `grow(size)` enlarges (keeping what it holds)
// and returns the start of; the number of bytes read.
template <class Grow>
Result<std::size_t> read_all(const std::string& path, std::size_t max_bytes, Grow grow) {
  const std::string name = display_name(path);
  Descriptor input;
  if (path == "-") {
    input.fd = STDIN_FILENO;
  } else {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      return Failure{path + ": is a directory", name};
    }
    input.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (input.fd < 0) {
      return Failure{path + ": cannot open: " + std::strerror(errno), name};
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
      return Failure{too_large, name};
    }
    expected = static_cast<std::size_t>(info.st_size) + 1;
  }
  std::size_t capacity = std::min(expected, max_bytes + 1);
  char* buffer = grow(capacity);
  std::size_t used = 0;
  while (used <= max_bytes) {
    if (used == capacity) {
      capacity = std::min(std::max<std::size_t>(2 * capacity, 1 << 16), max_bytes + 1);
      buffer = grow(capacity);
    }
    const ssize_t got = ::read(input.fd, buffer + used, capacity - used);
    if (got < 0) {
      if (errno == EINTR) continue;
      return Failure{name + ": read failed: " + std::strerror(errno), name};
    }
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  if (used > max_bytes) {
    return Failure{too_large, name};
  }
  return used;
}

}  // namespace

Result<std::string> read_input(const std::string& path, std::size_t max_bytes) {
  std::string content;
  const Result<std::size_t> used = read_all(path, max_bytes, [&](std::size_t size) {
    content.resize(size);
    return content.data();
  });
  if (!used) return used.error();
  content.resize(*used);
  return content;
}

Result<InputBytes> read_input_bytes(const std::string& path, std::size_t max_bytes) {
  InputBytes bytes;
  const Result<std::size_t> used = read_all(path, max_bytes, [&](std::size_t size) {
    auto larger = std::make_unique_for_overwrite<char[]>(size);
    if (bytes.size_ > 0) std::memcpy(larger.get(), bytes.data_.get(), bytes.size_);
    bytes.data_ = std::move(larger);
    bytes.size_ = size;  // what it holds is only `used` bytes of it; read_all keeps count
    return bytes.data_.get();
  });
  if (!used) return used.error();
  bytes.size_ = *used;
  return bytes;
}

Result<void> write_file_atomically(const std::string& path, std::string_view content) {
  const auto written = support::write_file_atomically(path, content);
  if (!written) return written.error();
  return {};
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
  const Result<void> written = write_file_atomically(path, text);
  if (written) return true;
  std::cerr << "setplay " << command << ": " << written.error().message << '\n';
  return false;
}

}  // namespace setplay::cli
