// An example agent loop: how a team embeds setplay::exec (docs/engine.md).
//
//   agent SETPLAY_FILE
//
// Three robots run the thesis corner (setplays/thesis_corner.setplay). Each robot has its
// own Executor, its own view of the world (here every robot reads the same small world
// model; a real team would plug in its own perception), its own radio (a stand-in for the
// league's channel: messages are heard the next cycle) and its own skills, one function
// per action kind in a table. Nothing here is the preview's: no Box2D, no trace.
// Exit status: 0 when the setplay finished, 1 otherwise, 2 usage.
#include <cmath>
#include <tuple>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/exec/executor.hpp"
#include "setplay/core/setplay.hpp"

using namespace setplay;

namespace {

// ---- the team's world model (stand-in): positions, a rolling ball, the play mode.
struct Model {
  const FieldProfile& profile = *find_profile("rcss2d");
  std::vector<exec::PlayerState> players;
  Vec2 ball, ball_velocity;  // m, m/s
  std::string play_mode = "ck_our";
  std::uint32_t cycle = 0;

  exec::PlayerState* player(std::uint32_t number) {
    for (auto& p : players)
      if (p.number == number) return &p;
    return nullptr;
  }
  std::optional<exec::PlayerId> owner() const {
    const exec::PlayerState* best = nullptr;
    for (const auto& p : players)
      if (distance(p.position, ball) <= profile.kickable_distance &&
          (!best || distance(p.position, ball) < distance(best->position, ball)))
        best = &p;
    if (!best) return std::nullopt;
    return exec::PlayerId{best->team, best->number};
  }
};

// What one robot sees. Here: the model itself; a team adapts its own world model.
class RobotView final : public exec::WorldView {
 public:
  explicit RobotView(const Model& model) : model_(model) {}
  const FieldProfile& profile() const override { return model_.profile; }
  Vec2 ball() const override { return model_.ball; }
  Vec2 ball_velocity() const override { return model_.ball_velocity; }
  std::span<const exec::PlayerState> players() const override { return model_.players; }
  std::optional<exec::PlayerId> ball_owner() const override { return model_.owner(); }
  std::string_view play_mode() const override { return model_.play_mode; }
  std::uint32_t time() const override { return model_.cycle; }
  exec::Score score() const override { return {}; }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

 private:
  const Model& model_;
};

// ---- the radio (stand-in): a broadcast heard by every other robot one cycle later.
class Air {
 public:
  class Radio final : public exec::TeamChannel {
   public:
    Radio(Air& air, std::uint32_t number) : air_(air), number_(number) {}
    void send(std::string_view text) override { air_.outgoing_.push_back({std::string(text), number_}); }
    std::optional<exec::Heard> receive() override {
      if (inbox_.empty()) return std::nullopt;
      exec::Heard heard = inbox_.front();
      inbox_.erase(inbox_.begin());
      return heard;
    }

   private:
    friend class Air;
    Air& air_;
    std::uint32_t number_;
    std::vector<exec::Heard> inbox_;
  };
  Radio& radio(std::uint32_t number) { return *radios_.emplace_back(std::make_unique<Radio>(*this, number)); }
  void end_of_cycle() {  // this cycle's messages are heard at the start of the next
    for (const auto& message : outgoing_)
      for (auto& radio : radios_)
        if (radio->number_ != message.sender) radio->inbox_.push_back(message);
    outgoing_.clear();
  }

 private:
  std::vector<std::unique_ptr<Radio>> radios_;
  std::vector<exec::Heard> outgoing_;
};

// ---- skills (stand-ins): one function per action kind, in a table.
struct Body {
  Vec2 velocity;             // m/s wanted this cycle
  std::optional<Vec2> kick;  // ball velocity, if it can kick
  bool trap = false;
  bool done = false;
};
using Skill = std::function<Body(const Action&, exec::PlayerState&, Model&, const exec::Situation&)>;

Vec2 run_to(Vec2 from, Vec2 to, const FieldProfile& profile) {
  const Vec2 d = to - from;
  const double step = std::min(length(d), profile.player_speed_max * profile.cycle_seconds);
  return normalized(d) * (step / profile.cycle_seconds);
}

std::map<ActionKind, Skill> skill_table() {
  std::map<ActionKind, Skill> skills;
  skills[ActionKind::bto] = [](const Action& a, exec::PlayerState& me, Model& m, const exec::Situation& s) {
    Body body;
    const auto to = s.resolve_players(a.players);
    if (to.empty()) return body;
    if (!s.owns(&me)) return Body{run_to(me.position, m.ball, m.profile), std::nullopt, false, false};
    const double d = distance(m.ball, to.front()->position);
    body.kick = normalized(to.front()->position - m.ball) * s.pass_speed(d, a.type.value_or("normal"));
    body.done = true;
    return body;
  };
  auto get_ball = [](const Action&, exec::PlayerState& me, Model& m, const exec::Situation&) {
    Body body{run_to(me.position, m.ball, m.profile), std::nullopt, false, false};
    body.trap = true;
    return body;
  };
  skills[ActionKind::intercept] = get_ball;
  skills[ActionKind::receiveBall] = get_ball;
  skills[ActionKind::shoot] = [](const Action&, exec::PlayerState& me, Model& m, const exec::Situation& s) {
    Body body;
    if (!s.owns(&me)) return Body{run_to(me.position, m.ball, m.profile), std::nullopt, false, false};
    const Vec2 target = s.open_goal_point(m.ball).value_or(Vec2{m.profile.length / 2, 0});
    body.kick = normalized(target - m.ball) * m.profile.ball_speed_max;
    body.done = true;
    return body;
  };
  skills[ActionKind::pos] = [](const Action& a, exec::PlayerState& me, Model& m, const exec::Situation& s) {
    const Vec2 to = a.region ? centre(resolve_region(**a.region, s), me.position) : me.position;
    return Body{run_to(me.position, to, m.profile), {}, false, distance(me.position, to) < 0.5};
  };
  return skills;
}

std::string read_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// One robot: its executor, its view, and how far it is through its directive.
struct Robot {
  std::uint32_t number;
  std::unique_ptr<RobotView> view;
  std::unique_ptr<exec::Executor> executor;
  std::uint64_t serial = 0;
  std::size_t next_action = 0;
  std::string said;  // the belief printed last
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: agent SETPLAY_FILE\n");
    return 2;
  }
  const std::string text = read_file(argv[1]);
  ParseResult parsed = parse(text);
  if (parsed.document.setplays.empty()) {
    std::fprintf(stderr, "%s: no setplay\n", argv[1]);
    return 1;
  }
  const Setplay& setplay = parsed.document.setplays.front();

  Model model;
  model.ball = {52, 34};
  for (auto [number, x, y] : {std::tuple{10u, 52.0, 34.0}, {7u, 40.0, 25.0}, {11u, 36.0, 2.0}})
    model.players.push_back({Team::our, number, {x, y}, {}});
  Air air;
  std::vector<Robot> robots;
  for (const auto& p : model.players) {
    Robot robot{p.number, std::make_unique<RobotView>(model), nullptr, 0, 0, ""};
    robot.executor = std::make_unique<exec::Executor>(setplay, p.number, air.radio(p.number));
    robots.push_back(std::move(robot));
  }
  const auto skills = skill_table();

  // The robot at the ball starts the setplay: it picks the participants and sends S.
  const auto roles = exec::select_participants(setplay, *robots[0].view, {});
  if (!roles) {
    std::fprintf(stderr, "cannot staff %s: %s\n", setplay.name.c_str(), roles.error().message.c_str());
    return 1;
  }
  robots[0].executor->start(*roles, *robots[0].view);
  air.end_of_cycle();

  for (; model.cycle < 300; ++model.cycle) {
    std::vector<Body> bodies;
    for (Robot& robot : robots) {
      exec::Executor& executor = *robot.executor;
      executor.update(*robot.view);  // hear the radio, apply the setplay's rules
      for (const auto& event : executor.take_events())
        if (event.kind == exec::ExecEvent::Kind::sent)
          std::printf("%3u  robot %2u says <%s>\n", model.cycle, robot.number, event.text.c_str());
      const std::string belief = std::string(exec::phase_name(executor.phase())) + " step " +
                                 (executor.step() ? std::to_string(*executor.step()) : "-") + " lead " +
                                 std::to_string(executor.lead()) + " role " + executor.role();
      if (belief != robot.said) std::printf("%3u  robot %2u: %s\n", model.cycle, robot.number, belief.c_str());
      robot.said = belief;

      // The directive, action by action, through the skill table; else go to the place.
      exec::PlayerState& me = *model.player(robot.number);
      const exec::Situation situation(*robot.view, executor.roles());
      const exec::Directives& directives = executor.directives();
      if (directives.actions_serial != robot.serial) {
        robot.serial = directives.actions_serial;
        robot.next_action = 0;
      }
      Body body;
      if (robot.next_action < directives.actions.size()) {
        const Action& action = directives.actions[robot.next_action];
        auto skill = skills.find(action.kind);
        if (skill != skills.end()) body = skill->second(action, me, model, situation);
        else body.done = true;  // a skill this team does not have
        if (body.done) ++robot.next_action;
      } else if (const Region* place = executor.place()) {
        body.velocity = run_to(me.position, centre(resolve_region(*place, situation), me.position), model.profile);
      }
      bodies.push_back(body);
    }
    // The world moves (stand-in physics): robots run, kicks and traps, the ball rolls.
    const Vec2 ball_before = model.ball;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      exec::PlayerState& me = *model.player(robots[i].number);
      me.position = me.position + bodies[i].velocity * model.profile.cycle_seconds;
      if (bodies[i].kick && distance(me.position, model.ball) <= model.profile.kickable_distance + 1.0) {
        model.ball_velocity = *bodies[i].kick;
        model.play_mode = "play_on";
      }
    }
    model.ball = model.ball + model.ball_velocity * model.profile.cycle_seconds;
    model.ball_velocity = model.ball_velocity * model.profile.ball_decay;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      exec::PlayerState& me = *model.player(robots[i].number);
      if (bodies[i].trap && distance_to_segment(me.position, ball_before, model.ball) <= model.profile.kickable_distance) {
        model.ball = me.position + Vec2{0.3, 0};
        model.ball_velocity = {0, 0};
      }
    }
    air.end_of_cycle();
    bool anyone = false;
    for (const Robot& robot : robots) anyone = anyone || robot.executor->active();
    if (!anyone) break;
  }
  bool lead_finished = false;
  for (const Robot& robot : robots) lead_finished = lead_finished || robot.executor->phase() == exec::Phase::finished;
  std::printf("%s after %u cycles; the ball at (%.1f, %.1f)\n", lead_finished ? "finished" : "not finished",
              model.cycle, model.ball.x, model.ball.y);
  return lead_finished ? 0 : 1;
}
