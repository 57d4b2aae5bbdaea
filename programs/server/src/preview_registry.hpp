// Prepared previews: POST /api/preview checks a request and keeps it under an id;
// GET /api/preview/{id}/events runs the engine on it (again on every request: the
// engine is deterministic, so a reconnect can resume by sequence number).
// What is kept is the checked request as compact JSON, not the parsed setplay: a parsed
// 8 MB text took about 125 MB, its request takes 8 MB. Each run prepares it again.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

namespace setplay::server {

class LibraryStore;

struct PreparedPreview;  // the setplay, scenario and options, ready to run (prepared_preview.hpp)

// Checks and prepares a preview request as PreviewRegistry::create does, without keeping
// it (POST /api/live runs it at once); throws ApiError for a bad one.
std::shared_ptr<PreparedPreview> prepare_preview(const nlohmann::json& request, const LibraryStore* library);

// One trace line for the stream: its kind (header|frame|event|summary) and the JSON line.
using TraceEmitter = std::function<bool(std::string_view kind, const std::string& line)>;

struct PreviewRunResult {
  bool summary_sent = false;
  bool stopped = false;  // the emitter returned false
  std::string error;     // why the engine could not run, when it sent no summary
};

class PreviewRegistry {
 public:
  // `library`: where a scenario's "strategy" file is read (none: a scenario that names one
  // is refused).
  PreviewRegistry(std::chrono::milliseconds expiry, std::size_t capacity = 256,
                  std::size_t max_bytes = 32u << 20, const LibraryStore* library = nullptr);
  ~PreviewRegistry();

  // Checks the request (text or document, setplay, scenario, seed, profile) and keeps it;
  // throws ApiError for a bad one. Returns the new id.
  std::string create(const nlohmann::json& request);
  // The prepared preview, or null when unknown or expired; refreshes its expiry.
  // Throws ApiError if it no longer prepares (it did when created: it should not).
  std::shared_ptr<const PreparedPreview> find(const std::string& id);
  static PreviewRunResult run(const PreparedPreview& preview, const TraceEmitter& emit);

  // Bytes of the kept requests, for tests and the docs' figures.
  std::size_t kept_bytes();

 private:
  // Drops expired entries, then the least recently used until `incoming` more bytes and
  // one more entry fit.
  void expire_locked(std::chrono::steady_clock::time_point now, std::size_t incoming);

  struct Entry {
    std::string request;  // the checked request, compact JSON
    std::chrono::steady_clock::time_point last_used;
  };
  std::chrono::milliseconds expiry_;
  std::size_t capacity_;
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;
  const LibraryStore* library_;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};


}  // namespace setplay::server
