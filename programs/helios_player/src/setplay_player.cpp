#include "setplay_player.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <rcsc/common/say_message_parser.h>
#include <rcsc/game_time.h>
#include <rcsc/common/say_message.h>
#include <rcsc/common/server_param.h>
#include <rcsc/player/world_model.h>

#include "on_air.hpp"
#include "rcsc_view.hpp"
#include "setplay/core/diagnostics.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay/support/files.hpp"
#include "skills.hpp"

namespace setplay::helios {
namespace {

// Our set pieces: where the player at the ball may start a setplay.
bool our_set_piece(std::string_view mode) {
  for (std::string_view m : {"ko_our", "ki_our", "fk_our", "ifk_our", "ck_our", "gk_our"})
    if (mode == m) return true;
  return false;
}

// The player at the ball starts: within this distance of it (FC Portugal's bowner) and
// no teammate it knows nearer.
constexpr double kStarterReach = 2.0;
// The starter tries this many cycles of a set piece to find a play it can staff (the
// numbers of teammates beyond 20 m come slowly), holding the ball; then it leaves the
// set piece to helios-base.
constexpr std::uint32_t kStartCycles = 30;

// librcsc's say parser for our 9-character messages (header '9').
class AirParser final : public rcsc::SayMessageParser {
 public:
  explicit AirParser(SetplayPlayer& player) : player_(player) {}
  char header() const override { return kAirHeader; }
  int parse(const int sender, const double&, const char* msg, const rcsc::GameTime&) override {
    if (*msg != kAirHeader) return 0;
    const std::string_view body(msg + 1);
    if (body.size() < kAirLength) return -1;
    player_.heard(sender, body.substr(0, kAirLength));
    return static_cast<int>(1 + kAirLength);
  }

 private:
  SetplayPlayer& player_;
};

// One of our messages as librcsc says it: the header and the 9 characters. (librcsc's
// own FreeMessage template no longer matches its SayMessage interface.)
class AirMessage final : public rcsc::SayMessage {
 public:
  explicit AirMessage(std::string air) : air_(std::move(air)) {}
  char header() const override { return kAirHeader; }
  int length() const override { return static_cast<int>(1 + kAirLength); }
  bool appendTo(std::string& to) const override {
    if (to.size() + 1 + kAirLength > static_cast<std::size_t>(rcsc::ServerParam::i().playerSayMsgSize())) return false;
    to += kAirHeader;
    to += air_;
    return true;
  }
  std::ostream& printDebug(std::ostream& os) const override { return os << "[Setplay:" << air_ << ']'; }

 private:
  std::string air_;
};

std::string read_text(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void AirChannel::send(std::string_view text) {
  // One say a cycle goes out; a message already waiting is not queued twice (the
  // executor's re-send rule says it again later).
  if (std::find(outbox_.begin(), outbox_.end(), text) == outbox_.end()) outbox_.emplace_back(text);
}

std::optional<exec::Heard> AirChannel::receive() {
  if (inbox_.empty()) return std::nullopt;
  exec::Heard heard = inbox_.front();
  inbox_.pop_front();
  return heard;
}

SetplayPlayer::SetplayPlayer(PlayerOptions options) : options_(std::move(options)) {
  addSayMessageParser(new AirParser(*this));
}

bool SetplayPlayer::load() {
  bool ok = false;
  const std::string text = read_text(options_.setplay_file, ok);
  if (!ok) {
    std::cerr << options_.setplay_file << ": error: cannot read the file\n";
    return false;
  }
  ParseResult parsed = setplay::parse(text);
  Diagnostics findings = parsed.diagnostics;
  for (Diagnostic& d : validate(parsed.document, {})) findings.push_back(std::move(d));
  const SourceMap source(text);
  for (const Diagnostic& d : findings)
    if (d.severity == Severity::error) std::cerr << format_diagnostic(d, options_.setplay_file, source) << '\n';
  if (has_errors(findings) || parsed.document.setplays.empty()) {
    if (parsed.document.setplays.empty()) std::cerr << options_.setplay_file << ": error: no setplay\n";
    return false;
  }
  document_ = std::move(parsed.document);
  if (!options_.log_file.empty()) {
    log_.open(options_.log_file, std::ios::app);
    if (!log_) {
      std::cerr << options_.log_file << ": error: cannot write the log\n";
      return false;
    }
  }
  if (!options_.cbr_file.empty()) {
    const std::string cases = read_text(options_.cbr_file, ok);
    if (const auto case_base = eval::parse_case_base(cases); ok && !case_base) {
      std::cerr << options_.cbr_file << ':' << case_base.error().where << ": error: " << case_base.error().message << '\n';
      return false;
    }
  }
  for (const Setplay& setplay : document_.setplays) {
    Play play;
    play.setplay = &setplay;
    play.channel = std::make_unique<AirChannel>(outbox_);
    plays_.push_back(std::move(play));
  }
  return true;
}

void SetplayPlayer::reset_executors() {
  const std::uint32_t me = world().self().unum() > 0 ? static_cast<std::uint32_t>(world().self().unum()) : 0;
  for (Play& play : plays_) {
    play.channel->clear();
    play.executor = std::make_unique<exec::Executor>(*play.setplay, me, *play.channel);
  }
  outbox_.clear();
  started_.reset();
  doing_ = {};
}

void SetplayPlayer::heard(int sender, std::string_view air) {
  const auto text = from_air(air);
  nlohmann::json line = {{"cycle", cycle_}, {"player", world().self().unum()}, {"event", "air"},
                         {"sender", sender}, {"air", std::string(air)}};
  if (text) line["text"] = *text;
  log(line.dump());
  if (text && sender > 0 && sender != world().self().unum())
    heard_this_cycle_.push_back({*text, static_cast<std::uint32_t>(sender)});
}

std::uint32_t SetplayPlayer::goalie() const {
  const int known = world().ourGoalieUnum();
  return known > 0 ? static_cast<std::uint32_t>(known) : options_.goalie;
}

void SetplayPlayer::log(const std::string& json_line) {
  if (log_.is_open()) log_ << json_line << '\n' << std::flush;
}

void SetplayPlayer::log_events(Play& play) {
  for (const exec::ExecEvent& e : play.executor->take_events()) {
    nlohmann::json line = {{"cycle", cycle_}, {"player", world().self().unum()}, {"setplay", play.setplay->name}};
    switch (e.kind) {
      case exec::ExecEvent::Kind::sent: line["event"] = "sent"; line["text"] = e.text; break;
      case exec::ExecEvent::Kind::resent: line["event"] = "resent"; line["text"] = e.text; break;
      case exec::ExecEvent::Kind::heard: line["event"] = "heard"; line["text"] = e.text; line["sender"] = e.sender; break;
      case exec::ExecEvent::Kind::ignored: line["event"] = "ignored"; line["text"] = e.text; line["reason"] = e.reason; break;
      case exec::ExecEvent::Kind::step_entered: line["event"] = "step"; line["step"] = e.step; line["lead"] = e.lead; break;
      case exec::ExecEvent::Kind::transition_fired:
        // Named as the preview's trace names them (the eval's step funnel).
        line["event"] = "transition";
        line["step"] = e.step;
        line["kind"] = e.transition == TransitionKind::next_step ? "nextStep"
                       : e.transition == TransitionKind::finish  ? "finish"
                                                                 : "abort";
        if (e.transition == TransitionKind::next_step) line["next"] = e.next;
        {
          // The opponents it judged the transition on (docs/calibration.md: what our player
          // sees is not all there is).
          const RcscView view(world(), cycle_);
          nlohmann::json known = nlohmann::json::array();
          for (const exec::PlayerState& p : view.players())
            if (p.team == Team::opp) known.push_back({p.number, std::round(p.position.x * 10) / 10, std::round(p.position.y * 10) / 10});
          line["opponentsKnown"] = std::move(known);
        }
        break;
      case exec::ExecEvent::Kind::finished: line["event"] = "finished"; line["step"] = e.step; break;
      case exec::ExecEvent::Kind::aborted:
        line["event"] = "aborted";
        line["step"] = e.step;
        line["cause"] = std::string(exec::end_cause_name(e.cause));
        line["leads"] = e.leads;
        line["reason"] = e.reason;
        break;
      case exec::ExecEvent::Kind::unsupported_condition: line["event"] = "unsupported_condition"; line["text"] = e.text; break;
    }
    if (e.kind == exec::ExecEvent::Kind::finished || e.kind == exec::ExecEvent::Kind::aborted)
      line["role"] = play.executor->role();
    log(line.dump());
  }
}

void SetplayPlayer::maybe_start(const exec::WorldView& view) {
  if (tried_this_set_piece_ || !our_set_piece(view.play_mode())) return;
  const rcsc::WorldModel& wm = world();
  if (wm.self().goalie()) return;  // the goalie is never staffed, so never the starter
  const double mine = distance(view.players().front().position, view.ball());
  if (mine > kStarterReach) return;
  for (const exec::PlayerState& p : view.players())
    if (p.team == Team::our && p.number != view.players().front().number && distance(p.position, view.ball()) < mine)
      return;
  if (++start_tries_ >= kStartCycles) tried_this_set_piece_ = true;

  const eval::Features features = eval::features_at(view.profile(), view.ball(), view.play_mode(), "any");
  std::optional<eval::CaseBase> base;
  if (!options_.cbr_file.empty()) {
    bool ok = false;
    const std::string text = read_text(options_.cbr_file, ok);
    auto parsed = ok ? eval::parse_case_base(text) : Result<eval::CaseBase>(eval::CaseBase{});
    base = parsed ? std::move(*parsed) : eval::CaseBase{};
  }
  struct Candidate {
    std::size_t play;
    exec::RoleTable roles;
    double score;
  };
  std::vector<Candidate> candidates;
  const exec::SelectionOptions selection{exec::Assignment::optimal, goalie()};
  for (std::size_t i = 0; i < plays_.size(); ++i) {
    const Setplay& setplay = *plays_[i].setplay;
    nlohmann::json skip = {{"cycle", cycle_}, {"player", wm.self().unum()}, {"event", "not_started"},
                           {"setplay", setplay.name}};
    auto roles = exec::select_participants(setplay, view, selection);
    if (!roles) {
      skip["why"] = roles.error().message;
      if (tried_this_set_piece_) log(skip.dump());  // once, when the starter gives up
      continue;
    }
    const exec::Situation situation(view, *roles);
    if (!setplay.steps.empty() && setplay.steps.front().condition && !situation.evaluate(*setplay.steps.front().condition)) {
      skip["why"] = "step 0's condition does not hold";
      if (tried_this_set_piece_) log(skip.dump());  // once, when the starter gives up
      continue;
    }
    if (!to_air(exec::encode_message(exec::start_message(setplay, *roles)))) {
      skip["why"] = "its start message does not fit in a say";
      if (tried_this_set_piece_) log(skip.dump());  // once, when the starter gives up
      continue;
    }
    candidates.push_back({i, std::move(*roles), 0});
  }
  if (candidates.empty()) return;
  if (base) {
    double total = 0;
    for (const Candidate& c : candidates) total += eval::weighted_tries(*base, plays_[c.play].setplay->name, features);
    for (Candidate& c : candidates) c.score = eval::rank_setplay(*base, plays_[c.play].setplay->name, features, total).score;
  }
  const Candidate& best = *std::max_element(candidates.begin(), candidates.end(),
                                            [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  Play& play = plays_[best.play];
  tried_this_set_piece_ = true;
  play.executor->start(best.roles, view);
  started_ = best.play;
  started_at_ = features;
  nlohmann::json roles = nlohmann::json::object();
  for (const auto& [role, number] : best.roles) roles[role] = number;
  log(nlohmann::json{{"cycle", cycle_}, {"player", wm.self().unum()}, {"event", "started"},
                     {"setplay", play.setplay->name}, {"roles", roles}, {"score", best.score}}
          .dump());
  log_events(play);
}

void SetplayPlayer::record_outcome(const Play& play) {
  if (options_.cbr_file.empty() || !started_at_) return;
  bool ok = false;
  const std::string text = read_text(options_.cbr_file, ok);
  auto base = ok ? eval::parse_case_base(text) : Result<eval::CaseBase>(eval::CaseBase{});
  if (!base) {
    std::cerr << options_.cbr_file << ':' << base.error().where << ": error: " << base.error().message << '\n';
    return;
  }
  const bool failed = play.executor->phase() != exec::Phase::finished;
  eval::record_trials(*base, play.setplay->name, *started_at_, 1, failed ? 1 : 0);
  const auto written = support::write_file_atomically(options_.cbr_file, eval::print_case_base(*base));
  if (!written) std::cerr << written.error().message << '\n';
}

bool SetplayPlayer::act(const exec::WorldView& view, Play& play) {
  exec::Executor& executor = *play.executor;
  if (executor.role().empty()) return false;  // following without a role: our own game
  const exec::Situation situation(view, executor.roles());
  const exec::Directives& directives = executor.directives();
  if (directives.actions_serial != doing_.serial) {
    doing_ = {};
    doing_.serial = directives.actions_serial;
    doing_.actions = flatten(directives.actions);
  }
  while (doing_.next < doing_.actions.size()) {
    const Action& action = doing_.actions[doing_.next];
    const SkillResult result = perform(action, this, situation, doing_.state);
    if (result == SkillResult::running) return true;
    if (result == SkillResult::unsupported && reported_.insert(action.name).second) {
      std::cerr << "player " << world().self().unum() << ": cannot do `" << action.name << "`; going on\n";
      log(nlohmann::json{{"cycle", cycle_}, {"player", world().self().unum()}, {"event", "unsupported_action"},
                         {"action", action.name}}
              .dump());
    }
    ++doing_.next;
    doing_.state = {};
  }
  if (world().self().isKickable()) {
    // The ball at its feet and nothing to do with it yet (a lead waiting for its
    // transition): keep it rather than run to the place without it.
    keep_ball(this);
    return true;
  }
  if (const Region* place = executor.place()) {
    const Vec2 me = view.players().front().position;
    go_to(this, centre(resolve_region(*place, situation), me));
    return true;
  }
  return false;
}

void SetplayPlayer::actionImpl() {
  ++cycle_;
  // The executors need our number, which the server gives at the connection.
  if (!plays_.empty() && (!plays_.front().executor ||
                          plays_.front().executor->number() != static_cast<std::uint32_t>(world().self().unum())))
    reset_executors();
  const RcscView view(world(), cycle_);
  const std::string mode(view.play_mode());
  if (mode != last_mode_) {
    log(nlohmann::json{{"cycle", cycle_}, {"player", world().self().unum()}, {"event", "mode"}, {"mode", mode},
                       {"time", world().time().cycle()}}
            .dump());
    if (mode == "bko") reset_executors();  // nothing carries over a kick-off's set-up
    if (our_set_piece(mode)) tried_this_set_piece_ = false, start_tries_ = 0;
    last_mode_ = mode;
  }
  for (const exec::Heard& heard : heard_this_cycle_)
    for (Play& play : plays_) play.channel->deliver(heard);
  heard_this_cycle_.clear();
  for (Play& play : plays_) {
    play.executor->update(view);
    log_events(play);
  }
  bool any_active = false;
  for (const Play& play : plays_) any_active = any_active || play.executor->active();
  if (!any_active) {
    maybe_start(view);
    const bool near_ball = distance(view.players().front().position, view.ball()) <= kStarterReach;
    if (our_set_piece(mode) && !tried_this_set_piece_ && (start_tries_ > 0 || near_ball)) {
      // The starter still looking for a play it can staff: the ball stays where it is
      // (a kick would be the set piece's), the neck scans for the teammates' numbers;
      // and no other player near the ball takes helios-base's set-piece kick meanwhile.
      look_around(this);
      return;
    }
  }
  if (started_ && !plays_[*started_].executor->active()) {
    record_outcome(plays_[*started_]);
    started_.reset();
  }
  for (Play& play : plays_)
    if (play.executor->active()) {
      if (act(view, play)) return;
      break;
    }
  SamplePlayer::actionImpl();
}

void SetplayPlayer::communicationImpl() {
  // The channel is the setplays': helios-base's own say messages would take the one
  // teammate message a cycle each listener hears (docs/rcss.md).
  if (outbox_.empty()) {
    // Outside every setplay helios-base's own messages go out (positions, the ball): they
    // are how the starter learns the numbers of teammates beyond 20 m.
    bool any_active = false;
    for (const Play& play : plays_) any_active = any_active || (play.executor && play.executor->active());
    if (!any_active) SamplePlayer::communicationImpl();
    return;
  }
  const std::string text = outbox_.front();
  outbox_.pop_front();
  const auto air = to_air(text);
  if (!air) return;
  // Ours fills the say: what helios-base's behaviours put there (a wait request) goes.
  clearSayMessage();
  addSayMessage(new AirMessage(*air));
  log(nlohmann::json{{"cycle", cycle_}, {"player", world().self().unum()}, {"event", "said"}, {"text", text},
                     {"air", *air}}
          .dump());
}

}  // namespace setplay::helios
