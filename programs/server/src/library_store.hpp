// The setplay library on disk: DIR/NAME.setplay files (and NAME.strategy.json, docs/formations.md), strong content ETags, atomic
// writes, and a watcher (inotify; polling where that is unavailable) that turns changes
// made by anyone (a terminal editor, git, the API) into events for open browsers.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "setplay/support/result.hpp"

namespace setplay::server {

// "corner" or "corner.setplay" -> "corner"; a strategy file (docs/formations.md):
// "cambada", ".strategy" or ".strategy.json" after it -> "cambada.strategy". nullopt for
// anything that is not a plain library name ([A-Za-z0-9_-]{1,100}) with one of those
// suffixes, which keeps every request inside the folder.
std::optional<std::string> library_name(std::string_view requested);
// Whether a checked library name is a strategy file's ("NAME.strategy": DIR/NAME.strategy.json).
bool is_strategy_name(std::string_view name);

// Strong ETag of a content, quotes included: "h-<16 hex of FNV-1a 64>-<size>".
std::string content_etag(std::string_view content);

struct LibraryFileInfo {
  std::string name;  // without .setplay; a strategy file's is NAME.strategy
  std::string kind = "setplay";  // or "strategy"
  std::uint64_t size = 0;
  std::int64_t mtime_ms = 0;  // since the Unix epoch
  std::string etag;
  // Preview scenarios beside it: NAME.scenario.json -> "NAME", NAME.V.scenario.json -> "NAME.V".
  std::vector<std::string> scenarios;
};

// "corner" or "corner.blocked" (a library name and an optional variant); nullopt otherwise.
std::optional<std::string> scenario_name(std::string_view requested);

struct LibraryFile {
  LibraryFileInfo info;
  std::string text;
};

// One library file opened for a reply that is sent in chunks (GET /api/library/NAME), so
// that a slow reader holds a descriptor and a chunk, never a copy of the file. Closed with
// its last owner.
class LibraryFileReader {
 public:
  LibraryFileReader(int fd, LibraryFileInfo info, std::int64_t change_ns);
  ~LibraryFileReader();
  LibraryFileReader(const LibraryFileReader&) = delete;
  LibraryFileReader& operator=(const LibraryFileReader&) = delete;

  const LibraryFileInfo& info() const { return info_; }
  // Reads up to `length` bytes at `offset`; nullopt when the file was written in place
  // since its ETag was taken (the reply is then cut, never sent with a wrong ETag).
  std::optional<std::size_t> read_at(std::uint64_t offset, char* out, std::size_t length) const;

 private:
  int fd_;
  LibraryFileInfo info_;
  std::int64_t change_ns_;  // st_ctim when the ETag was taken
};

// Outcomes of a write that did not fail; the routes map them to status codes. A failed
// write (the disk, the permissions) is a Failure of the Result instead.
enum class WriteStatus { written, missing, exists, stale };

struct WriteOutcome {
  WriteStatus status = WriteStatus::written;
  LibraryFileInfo info;  // the new file when written, else the current one (if any)
};
using WriteResult = Result<WriteOutcome>;

class LibraryStore {
 public:
  // Symbolic links in the folder are followed only to files inside it (its real path):
  // one that leads outside is hidden, and no write goes through it (docs/api.md, "Security").
  explicit LibraryStore(std::filesystem::path dir);
  const std::filesystem::path& dir() const { return dir_; }

  std::vector<LibraryFileInfo> list() const;
  std::optional<LibraryFile> read(const std::string& name) const;
  // The file for a chunked reply; nullptr when there is none (or it is hidden).
  std::shared_ptr<const LibraryFileReader> open(const std::string& name) const;
  // The text of DIR/SCENARIO.scenario.json for a checked scenario_name().
  std::optional<std::string> read_scenario(const std::string& scenario) const;

  // Replace an existing file if its ETag is `if_match` ("*": any).
  WriteResult replace(const std::string& name, std::string_view text, const std::string& if_match);
  // Create a file that must not exist yet.
  WriteResult create(const std::string& name, std::string_view text);
  // Delete; `if_match` empty: unconditionally.
  WriteResult remove(const std::string& name, const std::string& if_match);

  // Deletes the temporary files (".NAME.setplay.tmp-PID-XXXXXX") that a killed writer left:
  // those of a process that is gone, of this process id (an earlier owner), or older
  // than `max_age`. Returns how many were removed. The listing never shows them.
  std::size_t remove_stale_temporaries(std::chrono::seconds max_age = std::chrono::hours(1));

 private:
  std::filesystem::path path_of(const std::string& name) const;
  struct Opened;
  // Opens `path` for reading if it is a regular file whose real path (of the open
  // descriptor: no window between the check and the use) lies inside the folder.
  std::optional<Opened> open_inside(const std::filesystem::path& path) const;
  // The folder entry a write of `name` replaces: the entry itself, or the file a link
  // leads to when that is another entry of the folder; a Failure for any other link.
  Result<std::filesystem::path> write_target(const std::string& name) const;
  std::string etag_of(const std::string& name, const Opened& file) const;
  WriteResult write_atomically(const std::string& name, std::string_view text, bool must_not_exist);

  std::filesystem::path dir_;
  std::filesystem::path root_;  // the folder's real path, the bound of every read and write
  std::mutex write_mutex_;  // check-and-write is one step for every writer of this process
  // ETags of unchanged files are not recomputed for listings: (size, mtime, inode) -> etag.
  struct CachedEtag {
    std::uint64_t size = 0;
    std::int64_t mtime_ns = 0;
    std::uint64_t inode = 0;
    std::string etag;
  };
  mutable std::mutex cache_mutex_;
  mutable std::map<std::string, CachedEtag> etag_cache_;
  friend class LibraryWatcher;
  std::optional<LibraryFileInfo> info_of(const std::string& name) const;
};

struct LibraryEvent {
  std::uint64_t sequence = 0;
  std::string kind;  // created | changed | deleted
  LibraryFileInfo info;  // only name for deleted
};

// Watches the folder and keeps the recent events; streams wait for ones after theirs.
// inotify reports the folder's changes (editors save by rename, so the folder is watched,
// not the files); a change triggers one scan. Without inotify the folder is polled.
class LibraryWatcher {
 public:
  LibraryWatcher(const LibraryStore& store, std::chrono::milliseconds interval);
  ~LibraryWatcher();
  void start();
  void stop();

  std::uint64_t latest_sequence() const;
  // Events with a sequence above `after`; waits up to `timeout` for one to come.
  std::vector<LibraryEvent> wait_for_events(std::uint64_t after, std::chrono::milliseconds timeout);
  void scan_now();  // one poll, also used by tests
  bool uses_inotify() const;  // after start()

 private:
  void loop();
  void poll_loop();
  void inotify_loop();

  const LibraryStore& store_;
  std::chrono::milliseconds interval_;
  std::map<std::string, LibraryFileInfo> known_;
  std::mutex scan_mutex_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<LibraryEvent> recent_;
  std::uint64_t sequence_ = 0;
  bool stopping_ = false;
  int inotify_fd_ = -1;
  int wake_fd_ = -1;  // an eventfd that stop() signals to end the inotify wait
  std::atomic<bool> inotify_active_{false};
  std::thread thread_;
};

}  // namespace setplay::server
