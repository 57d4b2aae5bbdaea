#include "real_trial_api.hpp"

#include <nlohmann/json.hpp>

#include "setplay/eval/rcss_trace.hpp"

namespace setplay::server {
namespace fs = std::filesystem;

Result<eval::rcss::Stack> RealTrials::stack() const {
  if (player_.empty()) return Failure{"this server runs no real trials (no setplay-helios-player given)"};
  return eval::rcss::find_stack(player_);
}

nlohmann::json RealTrials::engines_json() const {
  nlohmann::json engines = nlohmann::json::array({{{"name", "preview"}, {"available", true}}});
  const auto found = stack();
  nlohmann::json real = {{"name", "rcssserver"}, {"available", found.ok()}};
  if (!found) real["why"] = found.error().message;
  engines.push_back(std::move(real));
  return engines;
}

Result<std::shared_ptr<const RealTrace>> RealTrials::trace(const std::string& id, const PreparedPreview& preview,
                                                           const std::atomic<bool>& stop) {
  {
    std::lock_guard lock(cache_mutex_);
    if (auto k = kept_.find(id); k != kept_.end()) return k->second;
  }
  if (!preview.real) return Failure{"not a real trial's preview"};
  std::lock_guard run(run_mutex_);
  {
    // Another stream of the same id may have run it while this one waited.
    std::lock_guard lock(cache_mutex_);
    if (auto k = kept_.find(id); k != kept_.end()) return k->second;
  }
  auto found = stack();
  if (!found) return found.error();
  eval::rcss::Options options;
  options.stack = std::move(*found);
  options.max_cycles = std::min<std::uint32_t>(options.max_cycles, preview.real->scenario.time_limit);
  options.cancel = &stop;
  SETPLAY_TRY(folder, eval::rcss::make_work_folder());
  options.work_dir = std::move(folder);
  const eval::EvalCase c{"", "", &preview.setplay, preview.real->scenario, preview.real->variations};
  eval::TrialResult result;
  auto records = eval::rcss::run_trial_trace(options, c, preview.real->seed, preview.real->trial, result);
  eval::rcss::stop_all();
  std::error_code ec;
  fs::remove(options.work_dir, ec);  // only when empty: an error trial's folder stays, named in its detail
  if (!records) return records.error();
  auto trace = std::make_shared<const RealTrace>(std::move(*records));
  std::lock_guard lock(cache_mutex_);
  kept_[id] = trace;
  order_.push_back(id);
  while (order_.size() > 8) {
    kept_.erase(order_.front());
    order_.pop_front();
  }
  return std::shared_ptr<const RealTrace>(trace);
}

}  // namespace setplay::server
