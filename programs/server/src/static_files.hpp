// The editor's static files (share/setplay/web), read once and kept in memory with their ETag.
// The bundler writes compressed copies beside each file (`app.js.br`, `app.js.gz`); one
// is served to a browser that accepts its coding, so nothing is compressed while a
// request waits.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace setplay::server {

struct StaticFile {
  std::filesystem::path path;  // the file served (index.html for a folder)
  std::string body;
  std::string etag;
  struct Encoded {
    std::string_view coding;  // "br", "gzip": a Content-Encoding
    std::string body;
    std::string etag;
  };
  std::vector<Encoded> encoded;  // the fresh copies found, best first
};

// The content codings of the copies, best first, with their file suffix.
struct ContentCoding {
  std::string_view name;
  std::string_view suffix;
};
inline constexpr ContentCoding kStaticCodings[] = {{"br", ".br"}, {"gzip", ".gz"}};

class StaticFiles {
 public:
  explicit StaticFiles(std::filesystem::path root) : root_(std::move(root)) {}

  // `relative` is already free of `..`; null when no such regular file exists. A file
  // is read again only when its size or modification time changed on disk.
  std::shared_ptr<const StaticFile> get(const std::filesystem::path& relative) const;

 private:
  struct Stamp {
    std::uintmax_t size = 0;
    std::int64_t mtime_ns = 0;
    std::vector<std::int64_t> copy_mtime_ns;  // per kStaticCodings; -1: no fresh copy
    bool operator==(const Stamp&) const = default;
  };
  struct Entry {
    Stamp stamp;
    std::shared_ptr<const StaticFile> file;
  };

  std::filesystem::path root_;
  mutable std::mutex mutex_;  // a cache: get() is const to its callers
  mutable std::unordered_map<std::string, Entry> entries_;
};

}  // namespace setplay::server
