#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "rcss_process.hpp"
#include "rcss_modes.hpp"
#include "rcss_trainer.hpp"
#include "sexpr.hpp"
#include "setplay/eval/rcss.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::eval::rcss {
namespace fs = std::filesystem;
namespace {

// An opponent this near the ball, and nearer than all of ours, has it (rcss's kickable
// area is 1.085 m for the default type; heterogeneous types reach a little further).
constexpr double kOpponentReach = 1.2;
// After our `finish`, the trial watches this many cycles more for the goal.
constexpr std::uint32_t kCyclesAfterFinish = 50;

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------- one trial
std::string tail(const fs::path& path, std::size_t bytes = 600) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.size() > bytes) s = "..." + s.substr(s.size() - bytes);
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

struct Process {
  pid_t pid = 0;
  std::string what;
  fs::path log;
};

// Reads new JSON lines from our players' logs as they grow.
class LogReader {
 public:
  explicit LogReader(fs::path path) : path_(std::move(path)) {}
  template <class F>
  void read(F&& each) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return;
    in.seekg(static_cast<std::streamoff>(offset_));
    std::string line;
    while (std::getline(in, line)) {
      if (in.eof()) break;  // a line still being written: read it next time
      offset_ += line.size() + 1;
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_object()) each(j);
    }
  }

 private:
  fs::path path_;
  std::size_t offset_ = 0;
};

class Trial {
 public:
  Trial(const Options& options, const EvalCase& c, std::uint64_t seed, std::uint64_t trial, std::uint32_t worker)
      : options_(options), case_(c), seed_(seed), trial_(trial), worker_(worker) {}
  ~Trial() { stop_everything(); }

  TrialResult run();

 private:
  TrialResult error(const std::string& why) {
    TrialResult r;
    r.trial = trial_;
    r.outcome = preview::Outcome::error;
    r.failure = FailureKey{"error", std::nullopt, why};
    return r;
  }
  bool start(const std::vector<std::string>& argv, const std::string& what, std::string& why);
  std::optional<std::string> dead_process();
  // Reads the server until a new see_global (answering think); false on timeout.
  bool next_cycle(double seconds);
  void stop_everything();

  const Options& options_;
  const EvalCase& case_;
  std::uint64_t seed_, trial_;
  std::uint32_t worker_;
  fs::path dir_;
  std::vector<Process> processes_;
  std::unique_ptr<Trainer> trainer_;
  ServerState state_;
};

bool Trial::start(const std::vector<std::string>& argv, const std::string& what, std::string& why) {
  const fs::path log = dir_ / (what + ".log");
  const std::string lib = (options_.stack.server.parent_path().parent_path() / "lib").string();
  const auto pid = spawn(argv, dir_, log, lib, why);
  if (!pid) return false;
  processes_.push_back({*pid, what, log});
  return true;
}

std::optional<std::string> Trial::dead_process() {
  for (const Process& p : processes_) {
    int status = 0;
    if (!running(p.pid, &status))
      return p.what + " (pid " + std::to_string(p.pid) + ") " + describe_status(status) + "; its log " +
             p.log.string() + ": " + tail(p.log);
  }
  return std::nullopt;
}

bool Trial::next_cycle(double seconds) { return await_cycle(*trainer_, state_, seconds, options_.cancel); }

void Trial::stop_everything() {
  // Players first, then the server (SIGINT: it writes out its logs and leaves).
  for (auto it = processes_.rbegin(); it != processes_.rend(); ++it)
    if (it->what != "server") stop(it->pid, SIGTERM, 1.0);
  for (const Process& p : processes_)
    if (p.what == "server") stop(p.pid, SIGINT, 3.0);
  processes_.clear();
}

TrialResult Trial::run() {
  const preview::Scenario scenario = trial_scenario(case_.scenario, case_.variations, seed_, trial_);
  if (scenario.profile != "rcss2d") return error("rcssserver plays the rcss2d profile, not " + scenario.profile);
  const std::string mode = rcss_mode(scenario.play_mode);
  if (mode.empty()) return error("no rcss play mode for " + scenario.play_mode + " on our side");

  std::error_code ec;
  dir_ = options_.work_dir / ("trial-" + std::to_string(trial_) + "-w" + std::to_string(worker_));
  fs::remove_all(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) return error(dir_.string() + ": " + ec.message());
  {
    std::ofstream out(dir_ / "play.setplay");
    out << print(*case_.setplay);
    if (!out) return error((dir_ / "play.setplay").string() + ": cannot write");
  }

  // Three ports of this worker's own: players, trainer, online coach.
  std::uint16_t port = options_.first_port ? static_cast<std::uint16_t>(options_.first_port + worker_ * 3)
                                           : free_port_triple(20000 + worker_ * 300);
  if (!port) return error("no free port triple for rcssserver");
  const std::string P = std::to_string(port);
  std::string why;
  const std::vector<std::string> server_args = server_argv(options_.stack.server, port, dir_);
  if (!start(server_args, "server", why)) return error(why);

  trainer_ = std::make_unique<Trainer>(static_cast<std::uint16_t>(port + 1));
  if (!trainer_->ok()) return error("cannot open the trainer's socket");
  const auto connect_until = Clock::now() + std::chrono::duration<double>(options_.connect_seconds);
  while (!state_.init_ok) {
    if (Clock::now() > connect_until) return error("the server did not answer the trainer: " + tail(dir_ / "server.log"));
    if (auto dead = dead_process()) return error(*dead);
    if (options_.cancel && options_.cancel->load()) return error("interrupted");
    trainer_->send("(init (version 19))");
    if (auto m = trainer_->receive(0.2)) absorb(*m, state_, *trainer_);
  }
  trainer_->send("(eye on)");
  trainer_->send("(ear on)");

  // Our players: the goalkeeper first (rcss numbers in the order of connection), then the
  // others in the scenario's order; then the opponents, a keeper first.
  std::vector<preview::ScenarioPlayer> ours = scenario.our_players;
  std::stable_sort(ours.begin(), ours.end(), [&](const auto& a, const auto& b) {
    return scenario.goalkeeper && a.number == *scenario.goalkeeper && b.number != *scenario.goalkeeper;
  });
  const bool our_keeper = scenario.goalkeeper && !ours.empty() && ours.front().number == *scenario.goalkeeper;
  std::vector<preview::ScenarioOpponent> theirs = scenario.opponents;
  std::stable_sort(theirs.begin(), theirs.end(), [](const auto& a, const auto& b) {
    return a.behaviour == preview::OpponentBehaviour::keeper && b.behaviour != preview::OpponentBehaviour::keeper;
  });
  const bool their_keeper = !theirs.empty() && theirs.front().behaviour == preview::OpponentBehaviour::keeper;
  if (ours.size() > 11 || theirs.size() > 11) return error("more than 11 players a side");
  const std::string conf = (options_.stack.helios_bin / "player.conf").string();
  const std::string formations = (options_.stack.helios_bin / "formations-dt").string();
  auto wait_players = [&](std::size_t our_count, std::size_t their_count) -> std::optional<std::string> {
    while (true) {
      if (Clock::now() > connect_until) return "the players did not all connect in time";
      if (auto dead = dead_process()) return *dead;
      if (!next_cycle(options_.cycle_seconds)) {
        if (options_.cancel && options_.cancel->load()) return "interrupted";
        continue;
      }
      std::size_t o = 0, t = 0;
      for (const SeenPlayer& p : state_.seen.players) (p.ours ? o : t) += 1;
      if (o >= our_count && t >= their_count) return std::nullopt;
    }
  };
  for (std::size_t k = 0; k < ours.size(); ++k) {
    std::vector<std::string> args = {options_.stack.player.string(), "--setplay-file", (dir_ / "play.setplay").string(),
                                     "--setplay-log", (dir_ / ("our-" + std::to_string(k + 1) + ".jsonl")).string(),
                                     "--goalie", our_keeper ? "1" : "0", "-t", kOurTeam, "-h", "127.0.0.1", "-p", P,
                                     "--player-config", conf, "--config_dir", formations};
    if (k == 0 && our_keeper) args.push_back("-g");
    if (options_.cbr_file) args.insert(args.begin() + 1, {"--cbr", options_.cbr_file->string()});
    if (!start(args, "our-" + std::to_string(k + 1), why)) return error(why);
    // One at a time: the server numbers players in the order they connect.
    if (auto problem = wait_players(k + 1, 0)) return error(*problem);
  }
  for (std::size_t k = 0; k < theirs.size(); ++k) {
    std::vector<std::string> args = {options_.stack.opponent.string(), "-t", kTheirTeam, "-h", "127.0.0.1", "-p", P,
                                     "--player-config", conf, "--config_dir", formations};
    if (k == 0 && their_keeper) args.push_back("-g");
    if (!start(args, "their-" + std::to_string(k + 1), why)) return error(why);
    if (auto problem = wait_players(ours.size(), k + 1)) return error(*problem);
  }

  // The scenario: the play mode, then everyone where it says (rcss number k+1 is the
  // k-th of the order above), facing the ball; the ball last.
  auto place_everyone = [&] {
    auto facing = [&](double x, double y) {
      return std::atan2(scenario.ball.y - y, scenario.ball.x - x) * 180 / 3.14159265358979323846;
    };
    std::ostringstream cmd;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      cmd.str("");
      cmd << "(move (player " << kOurTeam << ' ' << k + 1 << ") " << ours[k].x << ' ' << ours[k].y << ' '
          << facing(ours[k].x, ours[k].y) << " 0 0)";
      trainer_->send(cmd.str());
    }
    for (std::size_t k = 0; k < theirs.size(); ++k) {
      cmd.str("");
      cmd << "(move (player " << kTheirTeam << ' ' << k + 1 << ") " << theirs[k].x << ' ' << theirs[k].y << ' '
          << facing(theirs[k].x, theirs[k].y) << " 0 0)";
      trainer_->send(cmd.str());
    }
    cmd.str("");
    cmd << "(move (ball) " << scenario.ball.x << ' ' << scenario.ball.y << " 0 0 0)";
    trainer_->send(cmd.str());
    trainer_->send("(recover)");
  };
  trainer_->send("(change_mode " + mode + ")");
  place_everyone();
  if (!next_cycle(options_.cycle_seconds)) return error("the server stopped stepping after the set-up");
  place_everyone();  // again: a player's own move of the set-up cycle goes first
  state_.referee.clear();

  const std::uint32_t limit = std::min<std::uint32_t>(options_.max_cycles, scenario.time_limit);
  // Who is who and when it started, for the trial's trace (rcss_trace.cpp): rcss numbers
  // each side in the order of connection, and the server's time of cycle 0.
  {
    nlohmann::json roster = {{"version", 1}, {"startTime", state_.seen.time}, {"playMode", scenario.play_mode},
                             {"setplay", case_.setplay->name}, {"seed", static_cast<std::int64_t>(seed_)},
                             {"trial", trial_}, {"timeLimit", limit}};
    if (case_.setplay->id) roster["setplayId"] = *case_.setplay->id;
    roster["ours"] = nlohmann::json::array();
    for (const auto& p : ours) roster["ours"].push_back(p.number);
    roster["theirs"] = nlohmann::json::array();
    for (const auto& p : theirs) roster["theirs"].push_back(p.number);
    std::ofstream out(dir_ / "roster.json");
    out << roster.dump() << '\n';
  }
  std::ofstream events(dir_ / "events.jsonl");

  // Watch until the outcome.
  TrialResult result;
  result.trial = trial_;
  std::vector<LogReader> logs;
  for (std::size_t k = 0; k < ours.size(); ++k) logs.emplace_back(dir_ / ("our-" + std::to_string(k + 1) + ".jsonl"));
  std::set<std::uint32_t> steps;
  std::optional<std::uint32_t> step;
  bool started = false, finished = false, lead_aborted = false;
  std::optional<FailureKey> ball_lost, ball_out, abort;
  std::optional<Vec2> lost_at, out_at, abort_at;
  std::string not_started;
  std::uint32_t cycles = 0, finished_at = 0;
  std::map<int, bool> active;  // our players' executors: started and not ended
  bool kicked_off = false;     // the ball has been played (play_on)
  double last_ball_speed = 0;
  auto opp_has_ball = [&](const Seen& seen) -> std::optional<std::string> {
    double ours_d = 1e9, theirs_d = 1e9;
    const SeenPlayer* near = nullptr;
    for (const SeenPlayer& p : seen.players) {
      const double d = distance(p.position, seen.ball);
      if (p.ours) ours_d = std::min(ours_d, d);
      else if (d < theirs_d) theirs_d = d, near = &p;
    }
    if (!near) return std::nullopt;
    if (near->tackled && theirs_d < 2.5) return std::string("tackle");
    if (theirs_d <= kOpponentReach && theirs_d < ours_d && (near->kicked || length(seen.ball_velocity) < 0.5))
      return std::string(last_ball_speed > 1.0 ? "interception" : "tackle");
    return std::nullopt;
  };

  for (;;) {
    if (!next_cycle(options_.cycle_seconds)) {
      if (options_.cancel && options_.cancel->load()) return error("interrupted");
      if (auto dead = dead_process()) return error(*dead);
      return error("the server did not step for " + std::to_string(options_.cycle_seconds) + " s: " +
                   tail(dir_ / "server.log"));
    }
    ++cycles;
    if (auto dead = dead_process()) return error(*dead);
    const Seen& seen = state_.seen;
    for (LogReader& log : logs)
      log.read([&](const nlohmann::json& e) {
        nlohmann::json timed = e;
        timed["trialCycle"] = cycles;
        events << timed.dump() << '\n';
        const std::string event = e.value("event", "");
        const int player = e.value("player", 0);
        if (event == "started") started = true, active[player] = true;
        else if (event == "not_started" && not_started.empty()) not_started = e.value("why", "");
        else if (event == "step") {
          const auto s = e.value("step", 0u);
          steps.insert(s);
          step = s;
          active[player] = true;
          started = true;
        } else if (event == "heard" && e.value("text", "").starts_with("S")) {
          active[player] = true;
        } else if (event == "transition") {
          if (e.value("leads", true))
            result.transitions.push_back({e.value("step", 0u), e.value("kind", "nextStep"),
                                          e.contains("next") && !e["next"].is_null()
                                              ? std::optional<std::uint32_t>(e.value("next", 0u))
                                              : std::nullopt});
        } else if (event == "finished") {
          active[player] = false;
          if (!finished) finished = true, finished_at = cycles;
        } else if (event == "aborted") {
          active[player] = false;
          const bool leads = e.value("leads", false);
          if (!abort || leads)
            abort = FailureKey{e.value("cause", "aborted"), e.contains("step") ? std::optional(e.value("step", 0u)) : step, ""},
            abort_at = seen.ball;
          lead_aborted = lead_aborted || leads;
        }
      });
    for (const std::string& ref : state_.referee) {
      if (ref.starts_with("goal_l")) ++result.our_goals;
      if (ref == "play_on") kicked_off = true;
      const bool out = ref.starts_with("kick_in") || ref.starts_with("corner_kick") || ref.starts_with("goal_kick");
      if (out && kicked_off && !ball_out) ball_out = FailureKey{"ballOut", step, ""}, out_at = seen.ball;
      if ((ref.starts_with("goalie_catch_ball_r") || ref == "free_kick_r") && kicked_off && !ball_lost)
        ball_lost = FailureKey{"ballLost", step, "keeper"}, lost_at = seen.ball;
      if ((ref.starts_with("foul") || ref.starts_with("offside_l") || ref.starts_with("back_pass_l") ||
           ref.starts_with("free_kick_fault_l")) && !ball_lost)
        ball_lost = FailureKey{"ballLost", step, "foul"}, lost_at = seen.ball;
    }
    const bool goal = !state_.referee.empty() &&
                      std::any_of(state_.referee.begin(), state_.referee.end(),
                                  [](const std::string& r) { return r.starts_with("goal_l") || r.starts_with("goal_r"); });
    state_.referee.clear();
    if (kicked_off && !ball_lost)
      if (auto how = opp_has_ball(seen)) ball_lost = FailureKey{"ballLost", step, *how}, lost_at = seen.ball;
    last_ball_speed = length(seen.ball_velocity);

    // The outcome.
    if (finished) {
      if (goal || ball_out || ball_lost || cycles >= finished_at + kCyclesAfterFinish || cycles >= limit) {
        result.outcome = preview::Outcome::finished;
        break;
      }
      continue;
    }
    const bool anyone = std::any_of(active.begin(), active.end(), [](const auto& a) { return a.second; });
    // Aborted: the lead said so, or no player of ours is in the setplay any more.
    if (ball_lost || ball_out || goal || lead_aborted || (started && !anyone && abort)) {
      result.outcome = preview::Outcome::aborted;
      break;
    }
    // The starter looks for 30 cycles (docs/rcss.md); a play not started by then never is.
    if (!started && (!not_started.empty() || cycles > 50)) {
      result.outcome = preview::Outcome::error;
      result.failure = FailureKey{"error", std::nullopt,
                                  "not started: " + (not_started.empty() ? "no player of ours started it" : not_started)};
      result.failure_ball = seen.ball;
      break;
    }
    if (cycles >= limit) {
      result.outcome = preview::Outcome::timeout;
      break;
    }
  }
  events << nlohmann::json{{"event", "end"}, {"trialCycle", cycles}}.dump() << '\n';
  events.close();
  result.cycles = finished ? finished_at : cycles;
  result.steps_reached.assign(steps.begin(), steps.end());
  if (result.outcome == preview::Outcome::aborted || result.outcome == preview::Outcome::timeout) {
    if (ball_lost) result.failure = ball_lost, result.failure_ball = lost_at;
    else if (ball_out) result.failure = ball_out, result.failure_ball = out_at;
    else if (abort) result.failure = abort, result.failure_ball = abort_at;
    else if (result.outcome == preview::Outcome::aborted) result.failure = FailureKey{"aborted", step, ""};
    else result.failure = FailureKey{"timeout", step, ""};
  }
  if (result.outcome == preview::Outcome::aborted && result.failure && result.failure->cause == "goal")
    result.failure.reset();
  // Every one of ours must be alive at the end: a death is the trial's error.
  if (auto dead = dead_process()) return error(*dead);
  return result;
}

}  // namespace

TrialResult run_trial(const Options& options, const EvalCase& c, std::uint64_t seed, std::uint64_t trial,
                      std::uint32_t worker) {
  TrialResult result;
  {
    Trial t(options, c, seed, trial, worker);
    result = t.run();
    // ~Trial stops the processes; the files are kept or removed after.
  }
  const fs::path dir = options.work_dir / ("trial-" + std::to_string(trial) + "-w" + std::to_string(worker));
  std::error_code ec;
  {
    // The server's random seed (it takes none: it prints the one it drew), for the record.
    nlohmann::json j = trial_json(result);
    std::istringstream log(tail(dir / "server.log", 1u << 20));
    const std::string text = log.str();
    if (const auto at = text.find("Random Seed: "); at != std::string::npos)
      j["serverSeed"] = std::strtoll(text.c_str() + at + 13, nullptr, 10);
    std::ofstream out(dir / "result.json");
    out << j.dump() << '\n';
  }
  if (options.keep_rcg) {
    fs::create_directories(*options.keep_rcg, ec);
    const fs::path to = *options.keep_rcg / ("trial-" + std::to_string(trial));
    fs::remove_all(to, ec);
    fs::rename(dir, to, ec);
    if (ec) {
      fs::copy(dir, to, fs::copy_options::recursive, ec);
      fs::remove_all(dir, ec);
    }
  } else if (result.outcome != preview::Outcome::error) {
    fs::remove_all(dir, ec);
  }
  return result;
}

nlohmann::json trial_json(const TrialResult& result) {
  nlohmann::json j = {{"trial", result.trial}, {"outcome", std::string(preview::outcome_name(result.outcome))},
                      {"cycles", result.cycles}, {"ourGoals", result.our_goals}};
  j["stepsReached"] = result.steps_reached;
  if (result.failure) {
    j["cause"] = result.failure->cause;
    j["detail"] = result.failure->detail;
    if (result.failure->step) j["step"] = *result.failure->step;
  }
  return j;
}

Result<fs::path> make_work_folder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = (fs::path(tmp && *tmp ? tmp : "/tmp") / "setplay-rcss-XXXXXX").string();
  if (!mkdtemp(pattern.data())) return Failure{"cannot make a work folder " + pattern + ": " + std::strerror(errno), pattern};
  return fs::path(pattern);
}

Result<Stack> find_stack(const fs::path& player) {
  const char* env = std::getenv("SETPLAY_RCSS_PREFIX");
  const char* home = std::getenv("HOME");
  fs::path prefix = env && *env ? fs::path(env) : fs::path(home ? home : "/") / ".cache/setplay-rcss";
  const fs::path env_file = prefix / "rcss.env";
  std::ifstream in(env_file);
  if (!in)
    return Failure{"--engine rcssserver: " + env_file.string() +
                       " not found: run tools/scripts/setup-rcss.sh (or set SETPLAY_RCSS_PREFIX to its prefix)",
                   env_file.string()};
  std::map<std::string, std::string> vars;
  std::string line;
  while (std::getline(in, line))
    if (const auto eq = line.find('='); eq != std::string::npos) vars[line.substr(0, eq)] = line.substr(eq + 1);
  Stack stack;
  stack.server = fs::path(vars["RCSS_PREFIX"]) / "bin" / "rcssserver";
  stack.helios_bin = vars["HELIOS_BIN"];
  stack.opponent = stack.helios_bin / "sample_player";
  stack.player = player;
  for (const fs::path& p : {stack.server, stack.opponent})
    if (access(p.c_str(), X_OK) != 0)
      return Failure{"--engine rcssserver: " + p.string() + " is missing: run tools/scripts/setup-rcss.sh", p.string()};
  if (!stack.player.empty() && access(stack.player.c_str(), X_OK) != 0)
    return Failure{"--engine rcssserver: " + stack.player.string() +
                       " is missing: this build has no librcsc (configure with -DSETPLAY_WITH_RCSS=ON "
                       "-DSETPLAY_RCSS_PREFIX=" + prefix.string() + ", as `make test-rcss` does)",
                   stack.player.string()};
  return stack;
}

}  // namespace setplay::eval::rcss
