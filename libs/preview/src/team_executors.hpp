// One setplay::exec executor per robot of ours on the simulated team channel, and what
// they say turned into trace events, the team's step and the run's end (docs/preview.md,
// "Steps, transitions and timing").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "channel.hpp"
#include "setplay/preview/preview.hpp"

namespace setplay::preview {

class WorldState;
class TraceWriter;

// How far the run has got, and how it ended.
struct RunProgress {
  PreviewSummary summary;
  bool started = false;
  bool finishing = false;  // a finish fired: its directives play out
  std::uint32_t finish_cycle = 0;
  bool ball_event_since_finish = false;
  bool ended = false;
  // Ends the run once; an abort is also an event, with its cause and where the ball was
  // (setplay eval counts them, docs/eval.md).
  void end(Outcome outcome, std::string reason, TraceWriter& trace, exec::EndCause cause = exec::EndCause::none,
           std::optional<Vec2> ball = std::nullopt);
};

class TeamExecutors {
 public:
  TeamExecutors(const Setplay& setplay, WorldState& world, TraceWriter& trace, RunProgress& progress);

  // An executor for each robot of ours, on a channel of these settings.
  void join(const Comms& comms, std::uint64_t seed, exec::ExecutorOptions options = {});
  // The executor of robot `number` (nullptr: none).
  const exec::Executor* executor_of(std::uint32_t number) const;
  // Each starter (a robot of ours, else a coach) tells its staffing; the first is the
  // team's lead until step 0 is entered. Several: rival starts (fcportugal).
  void start(const std::vector<exec::Start>& starts);
  // One cycle: messages due are heard, every robot applies its rules, what they sent
  // goes out; the agents take their directives. Ends the run when nobody follows it.
  void run_cycle();

  std::optional<std::uint32_t> team_step() const { return team_step_; }
  std::uint32_t team_lead() const { return team_lead_; }

 private:
  void take_events(exec::Executor& executor);
  void report_losses(const std::vector<SimulatedChannel::Loss>& losses);
  void listen_all();
  void sync_agents();

  const Setplay& setplay_;
  WorldState& world_;
  TraceWriter& trace_;
  RunProgress& progress_;
  std::unique_ptr<SimulatedChannel> channel_;
  exec::ExecutorOptions options_;
  std::vector<std::unique_ptr<exec::Executor>> executors_;  // ours in agent order, then a coach if needed
  // the team's step, as the furthest-advanced executor believes it
  std::optional<std::uint32_t> team_step_;
  std::uint32_t team_lead_ = 0;
  std::size_t team_progress_ = 0;  // steps entered
};

}  // namespace setplay::preview
