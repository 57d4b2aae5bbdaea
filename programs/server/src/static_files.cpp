#include "static_files.hpp"

#include <sys/stat.h>

#include <optional>

#include "library_store.hpp"
#include "setplay/support/files.hpp"

namespace setplay::server {

namespace {

std::optional<struct stat> stat_regular(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  return st;
}

std::int64_t mtime_ns(const struct stat& st) {
  return static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
}

// The bundle's files are small (the page weighs under 600 KB); anything past this is not ours.
constexpr std::size_t kMaxStaticBytes = std::size_t{64} << 20;

std::optional<std::string> read_whole(const std::filesystem::path& path) {
  auto text = support::read_file(path, kMaxStaticBytes);
  if (!text) return std::nullopt;
  return std::move(*text);
}

}  // namespace

std::shared_ptr<const StaticFile> StaticFiles::get(const std::filesystem::path& relative) const {
  std::filesystem::path path = root_ / relative;
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) path /= "index.html";
  const auto st = stat_regular(path);
  if (!st) return nullptr;
  Stamp stamp{static_cast<std::uintmax_t>(st->st_size), mtime_ns(*st), {}};
  for (const auto& coding : kStaticCodings) {
    const auto copy = stat_regular(std::filesystem::path(path) += coding.suffix);
    // A copy older than its file is stale (a bundle rebuilt by hand): it is not served.
    stamp.copy_mtime_ns.push_back(copy && mtime_ns(*copy) >= stamp.mtime_ns ? mtime_ns(*copy) : -1);
  }

  const std::string key = path.string();
  {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(key);
    if (it != entries_.end() && it->second.stamp == stamp) return it->second.file;
  }
  auto file = std::make_shared<StaticFile>();
  auto body = read_whole(path);
  if (!body) return nullptr;
  file->path = path;
  file->body = std::move(*body);
  file->etag = content_etag(file->body);
  for (std::size_t i = 0; i < std::size(kStaticCodings); ++i) {
    if (stamp.copy_mtime_ns[i] < 0) continue;
    auto packed = read_whole(std::filesystem::path(path) += kStaticCodings[i].suffix);
    if (!packed) continue;
    // Another representation, another tag (RFC 9110 8.8.3): a cache must not mix them.
    std::string etag = file->etag.substr(0, file->etag.size() - 1) + "-" + std::string(kStaticCodings[i].name) + "\"";
    file->encoded.push_back({kStaticCodings[i].name, std::move(*packed), std::move(etag)});
  }
  std::lock_guard lock(mutex_);
  entries_[key] = Entry{stamp, file};
  return file;
}

}  // namespace setplay::server
