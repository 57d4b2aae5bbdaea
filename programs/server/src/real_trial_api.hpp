// Real trials in the preview player (docs/api.md, "A real trial"): POST /api/preview with
// "engine": "rcssserver" and a "trial" runs that trial of the evaluation in a real
// rcssserver (setplay::eval::rcss) when the event stream opens, and streams its trace,
// the .rcg turned into frames, as a preview's. Run once per preview id and kept, so a
// reconnect resumes the same game; one real trial at a time, since one takes the cores.
#pragma once

#include <atomic>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "prepared_preview.hpp"
#include "setplay/eval/rcss.hpp"
#include "setplay/support/result.hpp"

namespace setplay::server {

using RealTrace = std::vector<preview::TraceRecord>;

class RealTrials {
 public:
  // `player`: our setplay-helios-player (empty: this server runs no real trials).
  explicit RealTrials(std::filesystem::path player) : player_(std::move(player)) {}

  // The programs a real trial needs, or why they are not there.
  Result<eval::rcss::Stack> stack() const;
  // GET /api/profiles's "engines": the preview, and rcssserver when it can run.
  nlohmann::json engines_json() const;
  // The trace of the real preview `id`, run now or kept from its first run.
  Result<std::shared_ptr<const RealTrace>> trace(const std::string& id, const PreparedPreview& preview,
                                                 const std::atomic<bool>& stop);

 private:
  std::filesystem::path player_;
  std::mutex run_mutex_;    // one trial at a time
  std::mutex cache_mutex_;  // the kept traces, the newest 8
  std::map<std::string, std::shared_ptr<const RealTrace>> kept_;
  std::deque<std::string> order_;
};

}  // namespace setplay::server
