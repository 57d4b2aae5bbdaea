#include "rcsc_view.hpp"

#include <cmath>

#include <rcsc/common/server_param.h>
#include <rcsc/game_mode.h>
#include <rcsc/player/world_model.h>

namespace setplay::helios {
namespace {

Vec2 metres(const rcsc::Vector2D& v) { return {v.x, v.y}; }
// librcsc's velocities are metres a cycle; the view's are metres a second.
Vec2 per_second(const rcsc::Vector2D& v, const FieldProfile& profile) {
  return {v.x / profile.cycle_seconds, v.y / profile.cycle_seconds};
}

}  // namespace

std::string core_play_mode(const rcsc::WorldModel& wm) {
  using rcsc::GameMode;
  const GameMode& mode = wm.gameMode();
  const bool ours = mode.side() == wm.ourSide();
  const std::string kicker = ours ? "_our" : "_opp";
  const std::string other = ours ? "_opp" : "_our";
  switch (mode.type()) {
    case GameMode::BeforeKickOff: return "bko";
    case GameMode::TimeOver: return "time_over";
    case GameMode::PlayOn: return "play_on";
    case GameMode::KickOff_: return "ko" + kicker;
    case GameMode::KickIn_: return "ki" + kicker;
    case GameMode::FreeKick_: return "fk" + kicker;
    case GameMode::IndFreeKick_: return "ifk" + kicker;
    case GameMode::CornerKick_: return "ck" + kicker;
    case GameMode::GoalKick_: return "gk" + kicker;
    case GameMode::GoalieCatch_: return "gc" + kicker;
    case GameMode::AfterGoal_: return "ag" + kicker;  // the side that scored
    // The side of these is the side that broke the rule: the kick is the other's.
    case GameMode::OffSide_:
    case GameMode::FoulCharge_:
    case GameMode::FoulPush_:
    case GameMode::FoulMultipleAttacker_:
    case GameMode::FoulBallOut_:
    case GameMode::BackPass_:
    case GameMode::FreeKickFault_:
    case GameMode::CatchFault_:
    case GameMode::IllegalDefense_: return "fk" + other;
    default: return "play_on";
  }
}

RcscView::RcscView(const rcsc::WorldModel& wm, std::uint32_t time)
    : profile_(*find_profile("rcss2d")), play_mode_(core_play_mode(wm)), time_(time) {
  ball_ = metres(wm.ball().pos());
  ball_velocity_ = per_second(wm.ball().vel(), profile_);
  const bool left = wm.ourSide() == rcsc::LEFT;
  score_ = {left ? wm.gameMode().scoreLeft() : wm.gameMode().scoreRight(),
            left ? wm.gameMode().scoreRight() : wm.gameMode().scoreLeft()};

  const rcsc::SelfObject& self = wm.self();
  players_.push_back({Team::our, static_cast<std::uint32_t>(self.unum()), metres(self.pos()),
                      per_second(self.vel(), profile_)});
  for (const rcsc::PlayerObject* p : wm.teammates()) {
    // A teammate is known by its number and a recent position, else not at all.
    if (!p || p->unum() == rcsc::Unum_Unknown || p->posCount() > kMaxPositionAge) continue;
    if (find(Team::our, static_cast<std::uint32_t>(p->unum()))) continue;
    players_.push_back({Team::our, static_cast<std::uint32_t>(p->unum()), metres(p->pos()),
                        p->velCount() <= kMaxPositionAge ? per_second(p->vel(), profile_) : Vec2{}});
  }
  std::uint32_t unnamed = kFirstUnnamedOpponent;
  for (const rcsc::PlayerObject* p : wm.opponents()) {
    if (!p || p->posCount() > kMaxPositionAge) continue;
    std::uint32_t number = p->unum() == rcsc::Unum_Unknown ? unnamed++ : static_cast<std::uint32_t>(p->unum());
    if (find(Team::opp, number)) number = unnamed++;
    players_.push_back({Team::opp, number, metres(p->pos()),
                        p->velCount() <= kMaxPositionAge ? per_second(p->vel(), profile_) : Vec2{}});
  }

  // The ball owner: the player within rcss's kickable area, ourselves first.
  if (self.isKickable()) {
    owner_ = exec::PlayerId{Team::our, static_cast<std::uint32_t>(self.unum())};
  } else {
    const double kickable = rcsc::ServerParam::i().defaultKickableArea();
    double best = kickable;
    for (const auto& p : players_) {
      const double d = distance(p.position, ball_);
      if (d <= best && !(p.team == Team::our && p.number == static_cast<std::uint32_t>(self.unum()))) {
        best = d;
        owner_ = exec::PlayerId{p.team, p.number};
      }
    }
  }
}

const exec::PlayerState* RcscView::find(Team team, std::uint32_t number) const {
  for (const auto& p : players_)
    if (p.team == team && p.number == number) return &p;
  return nullptr;
}

}  // namespace setplay::helios
