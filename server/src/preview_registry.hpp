// Prepared previews: POST /api/preview checks a request and keeps it under an id;
// GET /api/preview/{id}/events runs the engine on it (again on every request: the
// engine is deterministic, so a reconnect can resume by sequence number).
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

struct PreparedPreview;  // the setplay, scenario and options, ready to run

// One trace line for the stream: its kind (header|frame|event|summary) and the JSON line.
using TraceEmitter = std::function<bool(std::string_view kind, const std::string& line)>;

struct PreviewRunResult {
  bool summary_sent = false;
  bool stopped = false;  // the emitter returned false
  std::string error;     // why the engine could not run, when it sent no summary
};

class PreviewRegistry {
 public:
  PreviewRegistry(std::chrono::milliseconds expiry, std::size_t capacity = 256);
  ~PreviewRegistry();

  // Checks the request (text or document, setplay, scenario, seed, profile) and keeps it;
  // throws ApiError for a bad one. Returns the new id.
  std::string create(const nlohmann::json& request);
  // The prepared preview, or null when unknown or expired; refreshes its expiry.
  std::shared_ptr<const PreparedPreview> find(const std::string& id);
  static PreviewRunResult run(const PreparedPreview& preview, const TraceEmitter& emit);

 private:
  void expire_locked(std::chrono::steady_clock::time_point now);

  struct Entry {
    std::shared_ptr<const PreparedPreview> preview;
    std::chrono::steady_clock::time_point last_used;
  };
  std::chrono::milliseconds expiry_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

// The kind of a trace line: its "type" field ("frame" when it has none).
std::string trace_line_kind(const std::string& line);

}  // namespace setplay::server
