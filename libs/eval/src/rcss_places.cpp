// Where helios-base puts its players for a ball at each point of a grid, measured in one
// rcssserver with helios-base's eleven alone on the field and the trainer holding the ball
// (docs/calibration.md, "helios-base's places"). The preview's helios opponents stand
// where these say (libs/preview/data/helios_places.json).
#include <signal.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "rcss_process.hpp"
#include "rcss_trainer.hpp"
#include "setplay/eval/rcss.hpp"

namespace setplay::eval::rcss {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// In play the player that goes to the ball stands at it, not at its place: a player this
// near the held ball is not measured there.
constexpr double kAtTheBall = 3.0;
// Settled: no measured player moved more than this in a cycle, for kSettledCycles cycles.
constexpr double kStill = 0.03;
constexpr int kSettledCycles = 3;
constexpr int kMinCycles = 8;

class Session {
 public:
  Session(const Options& options, const fs::path& dir) : options_(options), dir_(dir) {}
  ~Session() {
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) stop(*it, it + 1 == pids_.rend() ? SIGINT : SIGTERM, 2.0);
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  Result<void> start() {
    const std::uint16_t port = options_.first_port ? options_.first_port : free_port_triple(20000);
    if (!port) return Failure{"no free port triple for rcssserver", ""};
    std::vector<std::string> args = server_argv(options_.stack.server, port, dir_);
    args.push_back("server::half_time=-1");  // no half time, no end: the measure is long
    if (!spawn_(args, "server")) return Failure{why_, ""};
    trainer_ = std::make_unique<Trainer>(static_cast<std::uint16_t>(port + 1));
    const auto until = Clock::now() + std::chrono::duration<double>(options_.connect_seconds);
    while (!state_.init_ok) {
      if (Clock::now() > until) return Failure{"the server did not answer the trainer", (dir_ / "server.log").string()};
      trainer_->send("(init (version 19))");
      if (auto m = trainer_->receive(0.2)) absorb(*m, state_, *trainer_);
    }
    trainer_->send("(eye on)");
    // Our side first, so that helios-base is the right team as in a trial: one player that
    // stands by our goal and only answers the server (synch mode waits for it).
    ours_ = std::make_unique<Trainer>(port);
    while (!ours_ready_) {
      if (Clock::now() > until) return Failure{"the server did not take our idle player", (dir_ / "server.log").string()};
      ours_->send(std::string("(init ") + kOurTeam + " (version 19))");
      if (auto m = ours_->receive(0.2)) ours_ready_ = m->starts_with("(init l");
    }
    trainer_->send(std::string("(move (player ") + kOurTeam + " 1) -51 0 0 0 0)");
    const std::string conf = (options_.stack.helios_bin / "player.conf").string();
    const std::string formations = (options_.stack.helios_bin / "formations-dt").string();
    for (int unum = 1; unum <= 11; ++unum) {
      std::vector<std::string> player = {options_.stack.opponent.string(), "-t", kTheirTeam, "-h", "127.0.0.1",
                                         "-p", std::to_string(port), "--player-config", conf, "--config_dir", formations};
      if (unum == 1) player.push_back("-g");
      if (!spawn_(player, "their-" + std::to_string(unum))) return Failure{why_, ""};
      // One at a time: the server numbers players in the order they connect.
      while (state_.seen.players.size() < static_cast<std::size_t>(unum) + 1) {
        if (Clock::now() > until) return Failure{"helios-base's players did not all connect in time", dir_.string()};
        if (!cycle()) return Failure{"the server stopped stepping", (dir_ / "server.log").string()};
      }
    }
    return {};
  }

  // Holds the ball at `ball` in `mode` until helios-base's players stand still; their
  // places (index unum-1), null for one at the ball in play.
  Result<nlohmann::json> places(const std::string& mode, Vec2 ball, std::uint32_t max_cycles) {
    std::ostringstream move;
    move << "(move (ball) " << ball.x << ' ' << ball.y << " 0 0 0)";
    trainer_->send("(change_mode " + mode + ")");
    std::vector<Vec2> last(11);
    int still = 0;
    for (std::uint32_t c = 0; c < max_cycles; ++c) {
      trainer_->send(move.str());
      if (!cycle()) return Failure{"the server stopped stepping", (dir_ / "server.log").string()};
      double moved = 0;
      for (const SeenPlayer& p : state_.seen.players) {
        if (p.ours || p.unum < 1 || p.unum > 11) continue;
        Vec2& before = last[static_cast<std::size_t>(p.unum - 1)];
        if (distance(p.position, ball) > kAtTheBall) moved = std::max(moved, distance(before, p.position));
        before = p.position;
      }
      still = moved < kStill ? still + 1 : 0;
      if (c + 1 >= kMinCycles && still >= kSettledCycles) break;
    }
    nlohmann::json out = nlohmann::json::array();
    for (int unum = 1; unum <= 11; ++unum) out.push_back(nullptr);
    for (const SeenPlayer& p : state_.seen.players) {
      if (p.ours || p.unum < 1 || p.unum > 11 || distance(p.position, ball) <= kAtTheBall) continue;
      out[static_cast<std::size_t>(p.unum - 1)] = {std::round(p.position.x * 10) / 10, std::round(p.position.y * 10) / 10};
    }
    return out;
  }

 private:
  bool spawn_(const std::vector<std::string>& argv, const std::string& what) {
    const std::string lib = (options_.stack.server.parent_path().parent_path() / "lib").string();
    const auto pid = spawn(argv, dir_, dir_ / (what + ".log"), lib, why_);
    if (!pid) return false;
    pids_.insert(what == "server" ? pids_.begin() : pids_.end(), *pid);
    return true;
  }
  bool cycle() { return await_cycle(*trainer_, state_, options_.cycle_seconds, options_.cancel, ours_.get()); }

  const Options& options_;
  fs::path dir_;
  std::vector<pid_t> pids_;  // the server first
  std::string why_;
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<Trainer> ours_;  // our idle player's socket (a Trainer's will do: UDP on loopback)
  bool ours_ready_ = false;
  ServerState state_;
};

}  // namespace

Result<nlohmann::json> measure_helios_places(const Options& options, const PlacesGrid& grid) {
  std::error_code ec;
  const fs::path dir = options.work_dir / "places";
  fs::create_directories(dir, ec);
  if (ec) return Failure{dir.string() + ": " + ec.message(), dir.string()};
  Session session(options, dir);
  if (auto started = session.start(); !started) return started.error();
  nlohmann::json out = {{"version", 1}, {"grid", {{"x", grid.x}, {"y", grid.y}}}};
  // Row by row, every other row backwards: the players walk a grid step between points.
  // helios-base stops short of its place (by a tenth of its distance to the ball): walked
  // forwards and backwards (`repeats` times each), the mean of all is the place.
  const std::size_t nx = grid.x.size(), ny = grid.y.size();
  std::vector<std::pair<std::size_t, std::size_t>> order;
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t n = 0; n < ny; ++n) order.emplace_back(i, i % 2 ? ny - 1 - n : n);
  struct Sum {
    double x = 0, y = 0;
    int n = 0;
  };
  const std::pair<const char*, const char*> situations[] = {{"setPiece", "free_kick_l"}, {"playOn", "play_on"}};
  for (const auto& [name, mode] : situations) {
    std::vector<std::array<Sum, 11>> sums(nx * ny);
    for (std::uint32_t pass = 0; pass < 2 * std::max<std::uint32_t>(1, grid.repeats); ++pass)
      for (std::size_t k = 0; k < order.size(); ++k) {
        const auto [i, j] = pass % 2 == 0 ? order[k] : order[order.size() - 1 - k];
        auto places = session.places(mode, {grid.x[i], grid.y[j]}, grid.max_settle_cycles);
        if (!places) return places.error();
        for (std::size_t u = 0; u < 11; ++u)
          if (const nlohmann::json& p = (*places)[u]; !p.is_null()) {
            Sum& sum = sums[i * ny + j][u];
            sum.x += p[0].get<double>();
            sum.y += p[1].get<double>();
            ++sum.n;
          }
      }
    nlohmann::json table = nlohmann::json::array();
    for (std::size_t i = 0; i < nx; ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (std::size_t j = 0; j < ny; ++j) {
        nlohmann::json point = nlohmann::json::array();
        for (const Sum& sum : sums[i * ny + j])
          if (sum.n == 0) point.push_back(nullptr);
          else point.push_back({std::round(sum.x / sum.n * 10) / 10, std::round(sum.y / sum.n * 10) / 10});
        row.push_back(std::move(point));
      }
      table.push_back(std::move(row));
    }
    out[name] = std::move(table);
  }
  return out;
}

}  // namespace setplay::eval::rcss
