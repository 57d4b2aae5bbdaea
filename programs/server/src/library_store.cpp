#include "library_store.hpp"

#include "setplay/support/files.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <climits>
#include <utility>
#include <vector>

namespace setplay::server {

namespace {

constexpr std::string_view extension = ".setplay";
// A strategy file DIR/NAME.strategy.json is the library file "NAME.strategy".
constexpr std::string_view strategy_kind = ".strategy";
constexpr std::string_view strategy_extension = ".strategy.json";
constexpr std::size_t max_name_length = 100;

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

struct FileStat {
  std::uint64_t size = 0;
  std::int64_t mtime_ns = 0;
  std::uint64_t inode = 0;
  mode_t mode = 0644;
};

FileStat stat_of(const struct stat& st) {
  FileStat result;
  result.size = static_cast<std::uint64_t>(st.st_size);
  result.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
  result.inode = static_cast<std::uint64_t>(st.st_ino);
  result.mode = st.st_mode & 07777;
  return result;
}

std::int64_t change_ns_of(const struct stat& st) {
  return static_cast<std::int64_t>(st.st_ctim.tv_sec) * 1'000'000'000 + st.st_ctim.tv_nsec;
}

constexpr std::size_t chunk_size = 64 * 1024;

// pread until `length` bytes or the end; -1 on an error.
ssize_t read_fully_at(int fd, char* out, std::size_t length, std::uint64_t offset) {
  std::size_t done = 0;
  while (done < length) {
    const ssize_t got = ::pread(fd, out + done, length - done, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  return static_cast<ssize_t>(done);
}

std::optional<std::string> read_whole(int fd, std::uint64_t size_hint) {
  std::string content;
  content.resize(static_cast<std::size_t>(size_hint));
  const ssize_t got = read_fully_at(fd, content.data(), content.size(), 0);
  if (got < 0) return std::nullopt;
  content.resize(static_cast<std::size_t>(got));
  // A file that grew since the stat: the rest too.
  char buffer[chunk_size];
  for (std::uint64_t offset = content.size();;) {
    const ssize_t more = read_fully_at(fd, buffer, sizeof buffer, offset);
    if (more < 0) return std::nullopt;
    if (more == 0) break;
    content.append(buffer, static_cast<std::size_t>(more));
    offset += static_cast<std::uint64_t>(more);
  }
  return content;
}

// content_etag() of what `fd` reads, a chunk at a time; nullopt on a read error.
std::optional<std::string> etag_by_chunks(int fd) {
  std::uint64_t hash = 14695981039346656037ull, size = 0;
  std::vector<char> buffer(chunk_size);
  while (true) {
    const ssize_t got = read_fully_at(fd, buffer.data(), buffer.size(), size);
    if (got < 0) return std::nullopt;
    if (got == 0) break;
    for (ssize_t i = 0; i < got; ++i) {
      hash ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)]);
      hash *= 1099511628211ull;
    }
    size += static_cast<std::uint64_t>(got);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return "\"h-" + std::string(hex) + "-" + std::to_string(size) + "\"";
}

// Whether `path` is `root` or lies under it (both real paths).
bool lies_inside(const std::filesystem::path& path, const std::filesystem::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

// An If-Match header is "*" or a comma-separated list of entity tags.
bool if_match_accepts(const std::string& header, const std::string& etag) {
  std::size_t pos = 0;
  while (pos <= header.size()) {
    std::size_t comma = header.find(',', pos);
    if (comma == std::string::npos) comma = header.size();
    std::string tag = header.substr(pos, comma - pos);
    auto first = tag.find_first_not_of(" \t");
    auto last = tag.find_last_not_of(" \t");
    if (first != std::string::npos) {
      tag = tag.substr(first, last - first + 1);
      if (tag == "*" || tag == etag) return true;  // weak tags never match: strong comparison
    }
    pos = comma + 1;
  }
  return false;
}

}  // namespace

std::optional<std::string> library_name(std::string_view requested) {
  auto strip = [&](std::string_view suffix) {
    const bool has = requested.size() > suffix.size() && requested.substr(requested.size() - suffix.size()) == suffix;
    if (has) requested.remove_suffix(suffix.size());
    return has;
  };
  const bool strategy = strip(strategy_extension) || strip(strategy_kind);
  if (!strategy) strip(extension);
  if (requested.empty() || requested.size() > max_name_length) return std::nullopt;
  for (char c : requested) {
    if (!is_name_char(c)) return std::nullopt;
  }
  return std::string(requested) + (strategy ? std::string(strategy_kind) : std::string());
}

bool is_strategy_name(std::string_view name) {
  return name.size() > strategy_kind.size() && name.substr(name.size() - strategy_kind.size()) == strategy_kind;
}

std::optional<std::string> scenario_name(std::string_view requested) {
  const auto dot = requested.find('.');
  auto base = library_name(requested.substr(0, dot));
  if (!base || requested.substr(0, dot).size() != base->size()) return std::nullopt;  // no .setplay here
  if (dot == std::string_view::npos) return base;
  const std::string_view variant = requested.substr(dot + 1);
  if (variant.empty() || variant.size() > max_name_length) return std::nullopt;
  for (char c : variant) {
    if (!is_name_char(c)) return std::nullopt;
  }
  return std::string(requested);
}

std::string content_etag(std::string_view content) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : content) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return "\"h-" + std::string(hex) + "-" + std::to_string(content.size()) + "\"";
}

struct LibraryStore::Opened {
  int fd = -1;
  struct stat st {};
  std::filesystem::path real;  // where the descriptor really is
  Opened() = default;
  Opened(Opened&& other) noexcept : fd(std::exchange(other.fd, -1)), st(other.st), real(std::move(other.real)) {}
  Opened& operator=(Opened&&) = delete;
  ~Opened() {
    if (fd >= 0) ::close(fd);
  }
  int release() { return std::exchange(fd, -1); }
};

LibraryStore::LibraryStore(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code error;
  root_ = std::filesystem::canonical(dir_, error);
  if (error) root_ = std::filesystem::absolute(dir_, error).lexically_normal();
}

std::optional<LibraryStore::Opened> LibraryStore::open_inside(const std::filesystem::path& path) const {
  Opened file;
  // O_NONBLOCK: a FIFO named like a library file must not hang the open.
  file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (file.fd < 0) return std::nullopt;
  if (::fstat(file.fd, &file.st) != 0 || !S_ISREG(file.st.st_mode)) return std::nullopt;
  // Where the descriptor really is, whatever links and renames led there.
  char real[PATH_MAX + 1];
  const std::string proc = "/proc/self/fd/" + std::to_string(file.fd);
  const ssize_t length = ::readlink(proc.c_str(), real, PATH_MAX);
  if (length <= 0) return std::nullopt;
  real[length] = '\0';
  file.real = real;
  if (file.real == root_ || !lies_inside(file.real, root_)) return std::nullopt;
  return file;
}

Result<std::filesystem::path> LibraryStore::write_target(const std::string& name) const {
  const auto path = path_of(name);
  struct stat entry {};
  if (::lstat(path.c_str(), &entry) != 0 || !S_ISLNK(entry.st_mode)) return path;
  // A link: written through only to another file of this folder, checked on the open file.
  const std::string shown = path.string();
  const auto file = open_inside(path);
  if (!file) {
    return Failure{shown + ": is a symbolic link to a file outside the library (or to nothing); not written",
                   shown};
  }
  if (file->real.parent_path() != root_) {
    return Failure{shown + ": is a symbolic link into a sub-folder of the library; not written", shown};
  }
  return dir_ / file->real.filename();
}

std::string LibraryStore::etag_of(const std::string& name, const Opened& file) const {
  const FileStat before = stat_of(file.st);
  {
    std::lock_guard lock(cache_mutex_);
    auto it = etag_cache_.find(name);
    if (it != etag_cache_.end() && it->second.size == before.size && it->second.mtime_ns == before.mtime_ns &&
        it->second.inode == before.inode)
      return it->second.etag;
  }
  auto etag = etag_by_chunks(file.fd);
  if (!etag) return {};
  struct stat after {};
  // Cache only what was read from a file that did not change meanwhile.
  if (::fstat(file.fd, &after) == 0 && change_ns_of(after) == change_ns_of(file.st)) {
    std::lock_guard lock(cache_mutex_);
    etag_cache_[name] = CachedEtag{before.size, before.mtime_ns, before.inode, *etag};
  }
  return *etag;
}

LibraryFileReader::LibraryFileReader(int fd, LibraryFileInfo info, std::int64_t change_ns)
    : fd_(fd), info_(std::move(info)), change_ns_(change_ns) {}

LibraryFileReader::~LibraryFileReader() { ::close(fd_); }

std::optional<std::size_t> LibraryFileReader::read_at(std::uint64_t offset, char* out, std::size_t length) const {
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || change_ns_of(st) != change_ns_) return std::nullopt;
  const ssize_t got = read_fully_at(fd_, out, length, offset);
  if (got < 0) return std::nullopt;
  return static_cast<std::size_t>(got);
}

std::shared_ptr<const LibraryFileReader> LibraryStore::open(const std::string& name) const {
  auto file = open_inside(path_of(name));
  if (!file) return nullptr;
  LibraryFileInfo info;
  info.name = name;
  info.kind = is_strategy_name(name) ? "strategy" : "setplay";
  info.etag = etag_of(name, *file);
  if (info.etag.empty()) return nullptr;
  const FileStat st = stat_of(file->st);
  info.size = st.size;
  info.mtime_ms = st.mtime_ns / 1'000'000;
  const std::int64_t change = change_ns_of(file->st);
  return std::make_shared<const LibraryFileReader>(file->release(), std::move(info), change);
}

std::filesystem::path LibraryStore::path_of(const std::string& name) const {
  if (is_strategy_name(name)) return dir_ / (name + ".json");
  return dir_ / (name + std::string(extension));
}

std::optional<LibraryFileInfo> LibraryStore::info_of(const std::string& name) const {
  auto file = open_inside(path_of(name));
  if (!file) return std::nullopt;
  LibraryFileInfo info;
  info.name = name;
  info.kind = is_strategy_name(name) ? "strategy" : "setplay";
  info.etag = etag_of(name, *file);
  if (info.etag.empty()) return std::nullopt;
  const FileStat st = stat_of(file->st);
  info.size = st.size;
  info.mtime_ms = st.mtime_ns / 1'000'000;
  return info;
}

std::vector<LibraryFileInfo> LibraryStore::list() const {
  std::vector<std::string> names, scenario_files;
  std::error_code error;
  constexpr std::string_view scenario_suffix = ".scenario.json";
  for (const auto& entry : std::filesystem::directory_iterator(dir_, error)) {
    const std::string file_name = entry.path().filename().string();
    auto ends_with = [&](std::string_view suffix) {
      return file_name.size() > suffix.size() &&
             file_name.compare(file_name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (ends_with(scenario_suffix)) {
      auto scenario = scenario_name(std::string_view(file_name).substr(0, file_name.size() - scenario_suffix.size()));
      if (scenario && open_inside(entry.path())) scenario_files.push_back(*scenario);  // hidden: links out
    } else if (ends_with(extension) || ends_with(strategy_extension)) {
      if (auto name = library_name(file_name)) names.push_back(*name);
    }
  }
  std::sort(scenario_files.begin(), scenario_files.end());
  std::vector<LibraryFileInfo> files;
  for (const auto& name : names) {
    auto info = info_of(name);
    if (!info) continue;
    if (info->kind == "strategy") {
      files.push_back(std::move(*info));
      continue;
    }
    for (const auto& scenario : scenario_files) {
      if (scenario == name || scenario.rfind(name + ".", 0) == 0) info->scenarios.push_back(scenario);
    }
    files.push_back(std::move(*info));
  }
  std::sort(files.begin(), files.end(),
            [](const LibraryFileInfo& a, const LibraryFileInfo& b) { return a.name < b.name; });
  return files;
}

std::optional<std::string> LibraryStore::read_scenario(const std::string& scenario) const {
  auto file = open_inside(dir_ / (scenario + ".scenario.json"));
  if (!file) return std::nullopt;
  return read_whole(file->fd, static_cast<std::uint64_t>(file->st.st_size));
}

std::optional<LibraryFile> LibraryStore::read(const std::string& name) const {
  auto file = open_inside(path_of(name));
  if (!file) return std::nullopt;
  auto content = read_whole(file->fd, static_cast<std::uint64_t>(file->st.st_size));
  if (!content) return std::nullopt;
  LibraryFile result;
  result.info.name = name;
  result.info.kind = is_strategy_name(name) ? "strategy" : "setplay";
  result.info.size = content->size();
  result.info.mtime_ms = stat_of(file->st).mtime_ns / 1'000'000;
  result.info.etag = content_etag(*content);
  result.text = std::move(*content);
  return result;
}

// support::write_file_atomically, as `setplay fmt -w` but never through a link (a new
// file is created with link(2), so a file created meanwhile is never replaced; an
// existing entry is replaced by rename(2), which replaces the entry, not a link's target).
WriteResult LibraryStore::write_atomically(const std::string& name, std::string_view text,
                                           bool must_not_exist) {
  Result<std::filesystem::path> resolved = must_not_exist ? Result<std::filesystem::path>(path_of(name))
                                                          : write_target(name);
  if (!resolved) return resolved.error();
  const auto target = *resolved;
  const auto status =
      support::write_file_atomically(target, text, {.create_only = must_not_exist, .follow_links = false});
  if (!status) return status.error();
  WriteOutcome result;
  if (*status == support::WriteStatus::exists) {
    result.status = WriteStatus::exists;
    if (auto info = info_of(name)) result.info = *info;
    return result;
  }
  result.status = WriteStatus::written;
  result.info.name = name;
  result.info.size = text.size();
  result.info.etag = content_etag(text);
  struct stat st {};
  if (::lstat(target.c_str(), &st) == 0) result.info.mtime_ms = stat_of(st).mtime_ns / 1'000'000;
  return result;
}

std::size_t LibraryStore::remove_stale_temporaries(std::chrono::seconds max_age) {
  return support::remove_stale_temporaries(dir_, max_age);
}

WriteResult LibraryStore::replace(const std::string& name, std::string_view text,
                                  const std::string& if_match) {
  std::lock_guard lock(write_mutex_);
  auto current = read(name);
  if (!current) return WriteOutcome{WriteStatus::missing, {}};
  if (!if_match_accepts(if_match, current->info.etag)) return WriteOutcome{WriteStatus::stale, current->info};
  return write_atomically(name, text, false);
}

WriteResult LibraryStore::create(const std::string& name, std::string_view text) {
  std::lock_guard lock(write_mutex_);
  if (auto existing = info_of(name)) return WriteOutcome{WriteStatus::exists, *existing};
  return write_atomically(name, text, true);
}

WriteResult LibraryStore::remove(const std::string& name, const std::string& if_match) {
  std::lock_guard lock(write_mutex_);
  auto current = read(name);
  if (!current) return WriteOutcome{WriteStatus::missing, {}};
  if (!if_match.empty() && !if_match_accepts(if_match, current->info.etag))
    return WriteOutcome{WriteStatus::stale, current->info};
  const std::string path = path_of(name).string();
  if (::unlink(path.c_str()) != 0)
    return Failure{"cannot delete " + path + ": " + std::strerror(errno), path};
  support::sync_folder(dir_);
  return WriteOutcome{WriteStatus::written, current->info};
}

// ------------------------------------------------------------------------------ watcher

LibraryWatcher::LibraryWatcher(const LibraryStore& store, std::chrono::milliseconds interval)
    : store_(store), interval_(interval) {}

LibraryWatcher::~LibraryWatcher() { stop(); }

void LibraryWatcher::start() {
  std::lock_guard lock(mutex_);
  if (thread_.joinable()) return;
  // Watch before the baseline scan, so that nothing changed in between goes unseen.
  inotify_fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (inotify_fd_ >= 0) {
    constexpr std::uint32_t mask = IN_CREATE | IN_DELETE | IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_FROM |
                                   IN_MOVED_TO | IN_ATTRIB | IN_DELETE_SELF | IN_MOVE_SELF;
    wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (wake_fd_ < 0 || ::inotify_add_watch(inotify_fd_, store_.dir().c_str(), mask) < 0) {
      ::close(inotify_fd_);
      inotify_fd_ = -1;
      if (wake_fd_ >= 0) ::close(wake_fd_);
      wake_fd_ = -1;
    }
  }
  inotify_active_ = inotify_fd_ >= 0;
  {
    std::lock_guard scan(scan_mutex_);
    known_.clear();
    for (auto& info : store_.list()) known_[info.name] = info;  // the baseline: no events
  }
  stopping_ = false;
  thread_ = std::thread([this] { loop(); });
}

bool LibraryWatcher::uses_inotify() const { return inotify_active_; }

void LibraryWatcher::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    if (wake_fd_ >= 0) {
      std::uint64_t one = 1;
      [[maybe_unused]] auto ignored = ::write(wake_fd_, &one, sizeof one);
    }
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  if (inotify_fd_ >= 0) ::close(inotify_fd_);
  if (wake_fd_ >= 0) ::close(wake_fd_);
  inotify_fd_ = wake_fd_ = -1;
  inotify_active_ = false;
}

void LibraryWatcher::loop() {
  if (inotify_active_) inotify_loop();
  else poll_loop();
}

void LibraryWatcher::inotify_loop() {
  alignas(inotify_event) char buffer[16 * 1024];
  // Reads what is queued; true if any event may concern a listed file.
  auto drain = [&] {
    bool relevant = false;
    while (true) {
      ssize_t n = ::read(inotify_fd_, buffer, sizeof buffer);
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        // Dot files are our own (and editors') temporaries; their rename to the real name counts.
        if ((event->mask & (IN_Q_OVERFLOW | IN_DELETE_SELF | IN_MOVE_SELF | IN_IGNORED)) || event->len == 0 ||
            event->name[0] != '.') {
          relevant = true;
        }
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      }
    }
    return relevant;
  };
  while (true) {
    pollfd fds[2] = {{inotify_fd_, POLLIN, 0}, {wake_fd_, POLLIN, 0}};
    // A slow rescan as well, in case the folder was replaced (the watch then ends).
    int ready = ::poll(fds, 2, 10'000);
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    if (ready < 0 && errno != EINTR) return;
    if (ready > 0 && !(fds[0].revents & POLLIN)) continue;
    if (ready > 0 && !drain()) continue;
    // A save is often several events (create, write, rename): let them settle into one scan.
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    drain();
    scan_now();
  }
}

void LibraryWatcher::poll_loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    changed_.wait_for(lock, interval_, [this] { return stopping_; });
    if (stopping_) break;
    lock.unlock();
    scan_now();
    lock.lock();
  }
}

void LibraryWatcher::scan_now() {
  std::lock_guard scan(scan_mutex_);
  std::map<std::string, LibraryFileInfo> now;
  for (auto& info : store_.list()) now[info.name] = info;
  std::vector<LibraryEvent> events;
  for (const auto& [name, info] : now) {
    auto old = known_.find(name);
    if (old == known_.end()) {
      events.push_back({0, "created", info});
    } else if (old->second.etag != info.etag) {
      events.push_back({0, "changed", info});
    }
  }
  for (const auto& [name, info] : known_) {
    if (!now.count(name)) {
      LibraryEvent deleted{0, "deleted", {}};
      deleted.info.name = name;
      events.push_back(std::move(deleted));
    }
  }
  known_ = std::move(now);
  if (events.empty()) return;
  {
    std::lock_guard lock(mutex_);
    for (auto& event : events) {
      event.sequence = ++sequence_;
      recent_.push_back(std::move(event));
    }
    while (recent_.size() > 1000) recent_.pop_front();
  }
  changed_.notify_all();
}

std::uint64_t LibraryWatcher::latest_sequence() const {
  std::lock_guard lock(mutex_);
  return sequence_;
}

std::vector<LibraryEvent> LibraryWatcher::wait_for_events(std::uint64_t after,
                                                          std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return stopping_ || sequence_ > after; });
  std::vector<LibraryEvent> events;
  for (const auto& event : recent_) {
    if (event.sequence > after) events.push_back(event);
  }
  return events;
}

}  // namespace setplay::server
