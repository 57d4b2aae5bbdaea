// POST /api/live (docs/api.md, "Live preview"): what an edit does to the play, at once.
// One run of a preview request to the setplay's end (its outcome and the paths of the
// ball and our players) and a quick estimate: trials of the scenario's variations until a
// time budget is spent. A newer request of the same `session` stops an older one between
// cycles and between trials, so runs never pile up.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace setplay::server {

class LibraryStore;

// The newest run of each session; an older run sees it is not and stops.
class LiveRuns {
 public:
  std::uint64_t begin(const std::string& session);
  bool current(const std::string& session, std::uint64_t run);

 private:
  std::mutex mutex_;
  std::map<std::string, std::uint64_t> newest_;
  std::uint64_t next_ = 0;
};

// The answer of POST /api/live for `request` (a preview request whose libraryScenario is
// already resolved into `scenario`); throws ApiError for a bad request, and 409
// {"error": "superseded"} when a newer request of its session came first.
nlohmann::json live_route(const nlohmann::json& request, const LibraryStore& library, LiveRuns& runs);

}  // namespace setplay::server
