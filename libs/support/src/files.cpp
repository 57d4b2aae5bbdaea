#include "setplay/support/files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace setplay::support {

namespace fs = std::filesystem;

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

void fsync_folder(const fs::path& folder) { sync_folder(folder); }

std::string why(int error_number) { return std::strerror(error_number); }

}  // namespace

bool sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

Result<std::string> read_file(const fs::path& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return Failure{path.string() + ": cannot read: " + why(errno), path.string()};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Failure{path.string() + ": not a file", path.string()};
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return Failure{path.string() + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                       std::to_string(max_bytes) + " read",
                   path.string()};
  }
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t done = 0;
  while (true) {
    if (done == text.size()) {
      // A file that grew since fstat: read on, within the bound.
      char more = 0;
      if (text.size() >= max_bytes) {
        if (::read(fd, &more, 1) <= 0) break;
        ::close(fd);
        return Failure{path.string() + ": more than the " + std::to_string(max_bytes) + " bytes read", path.string()};
      }
      text.resize(std::min<std::size_t>(max_bytes, text.size() + 65536));
    }
    const ssize_t got = ::read(fd, text.data() + done, text.size() - done);
    if (got < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      return Failure{path.string() + ": cannot read: " + why(error), path.string()};
    }
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  ::close(fd);
  text.resize(done);
  return text;
}

std::optional<TemporaryFile> parse_temporary_name(std::string_view entry) {
  // ".NAME.tmp-PID-XXXXXX"
  constexpr std::string_view marker = ".tmp-";
  if (entry.size() < 2 || entry.front() != '.') return std::nullopt;
  const std::size_t at = entry.rfind(marker);
  if (at == std::string_view::npos || at < 2) return std::nullopt;
  const std::string_view rest = entry.substr(at + marker.size());
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string_view::npos || dash > 9 || rest.size() != dash + 7) return std::nullopt;
  long pid = 0;
  for (char c : rest.substr(0, dash)) {
    if (c < '0' || c > '9') return std::nullopt;
    pid = pid * 10 + (c - '0');
  }
  for (char c : rest.substr(dash + 1))
    if (!std::isalnum(static_cast<unsigned char>(c))) return std::nullopt;
  return TemporaryFile{pid, std::string(entry.substr(1, at - 1))};
}

std::size_t remove_stale_temporaries(const fs::path& folder, std::chrono::seconds max_age,
                                     std::string_view target_name) {
  std::size_t removed = 0;
  std::error_code ec;
  const std::time_t now = std::time(nullptr);
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const auto temporary = parse_temporary_name(it->path().filename().string());
    if (!temporary || temporary->writer <= 0) continue;
    if (!target_name.empty() && temporary->target_name != target_name) continue;
    struct stat info {};
    if (::lstat(it->path().c_str(), &info) != 0 || !S_ISREG(info.st_mode)) continue;
    // kill(pid, 0) fails with ESRCH only for a process that does not exist: a live
    // writer's file stays (another process may be saving the same file now).
    const auto pid = static_cast<pid_t>(temporary->writer);
    const bool writer_gone = pid == ::getpid() || (::kill(pid, 0) != 0 && errno == ESRCH);
    const bool old = now - info.st_mtime > max_age.count();
    if ((writer_gone || old) && ::unlink(it->path().c_str()) == 0) ++removed;
  }
  return removed;
}

Result<WriteStatus> write_file_atomically(const fs::path& path, std::string_view content,
                                          const AtomicWriteOptions& options) {
  const std::string shown = path.string();
  fs::path target = path;
  std::error_code ec;
  // Replacing a symlink by a regular file would cut the link and leave its target old.
  if (options.follow_links && fs::is_symlink(fs::symlink_status(target, ec))) {
    fs::path resolved = fs::canonical(target, ec);
    if (ec) {
      return Failure{shown + ": cannot follow the symbolic link: " + ec.message(), shown};
    }
    target = std::move(resolved);
  }
  struct stat existing {};
  const bool exists = (options.follow_links ? ::stat(target.c_str(), &existing)
                                            : ::lstat(target.c_str(), &existing)) == 0;
  if (exists) {
    if (options.create_only) return WriteStatus::exists;
    if (S_ISLNK(existing.st_mode)) {
      return Failure{shown + ": is a symbolic link; not followed", shown};
    }
    if (!S_ISREG(existing.st_mode)) {
      return Failure{shown + ": not a regular file", shown};
    }
    // As editors do: a file without write permission is not replaced behind the
    // owner's back (root passes access(), so the mode bits are checked too).
    if ((existing.st_mode & 0222) == 0 || ::access(target.c_str(), W_OK) != 0) {
      return Failure{shown + ": is read-only (no write permission); not rewritten", shown};
    }
  }
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string file_name = target.filename().string();
  remove_stale_temporaries(folder, std::chrono::hours(1), file_name);
  std::string temp = (folder / ("." + file_name + ".tmp-" + std::to_string(::getpid()) + "-XXXXXX")).string();
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) {
    return Failure{shown + ": cannot create a temporary file: " + why(errno), shown};
  }
  const mode_t mode = exists ? (existing.st_mode & 07777) : 0644;
  bool ok = write_all(fd, content) && ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
  int saved_errno = errno;
  // close() reports a delayed write error (NFS, quota): the data is not safe without it.
  if (::close(fd) != 0 && ok) {
    ok = false;
    saved_errno = errno;
  }
  if (!ok) {
    ::unlink(temp.c_str());
    return Failure{shown + ": write failed: " + why(saved_errno), shown};
  }
  if (options.create_only) {
    const int linked = ::link(temp.c_str(), target.c_str());
    saved_errno = errno;
    ::unlink(temp.c_str());
    if (linked != 0) {
      if (saved_errno == EEXIST) return WriteStatus::exists;
      return Failure{shown + ": cannot create: " + why(saved_errno), shown};
    }
  } else if (::rename(temp.c_str(), target.c_str()) != 0) {
    Failure failure{shown + ": write failed: " + why(errno), shown};
    ::unlink(temp.c_str());
    return failure;
  }
  fsync_folder(folder);
  return WriteStatus::written;
}

}  // namespace setplay::support
