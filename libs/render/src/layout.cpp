// From a setplay to step figures in field metres: where each role stands in a step,
// where the ball is, which moves the step's transitions ask for, which regions they name.
// Positions a step does not state are carried over from the step that leads into it.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "setplay/render/svg.hpp"
#include "setplay/core/arrows.hpp"
#include "setplay/core/resolve.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::render {
namespace {

using Positions = std::map<std::string, Vec2>;

struct Board {
  Positions players;
  std::optional<Vec2> ball;
};

std::string player_key(const PlayerRef& player) {
  if (player.is_role()) return player.role;
  return (player.team == Team::our ? "#" : "opp #") + std::to_string(player.number);
}


// What a figure knows at one moment, for core's strict resolution: the players placed so
// far and the ball if it is known; no parameter has a value in a figure.
class BoardPlaces final : public PlaceContext {
 public:
  BoardPlaces(const FieldProfile& profile, const Board& board) : profile_(profile), board_(board) {}
  const FieldProfile& field() const override { return profile_; }
  Vec2 ball_position() const override { return board_.ball.value_or(Vec2{}); }
  bool knows_ball() const override { return board_.ball.has_value(); }
  std::optional<Vec2> player_position(const PlayerRef& player) const override {
    const auto found = board_.players.find(player_key(player));
    if (found == board_.players.end()) return std::nullopt;
    return found->second;
  }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

 private:
  const FieldProfile& profile_;
  const Board& board_;
};

// The outline and the representative point of a region, when they can be known.
struct RegionShape {
  std::vector<Vec2> outline;
  std::optional<Vec2> centre;
  bool point = false;
  std::string label;
};

// The name a region is drawn with: a named region's, or the variable's that holds it.
std::string region_label(const Region& region) {
  if (const auto* named = std::get_if<RegionNamed>(&region.value)) return named->name;
  if (const auto* variable = std::get_if<RegionVariable>(&region.value)) {
    std::string inner = variable->value ? region_label(**variable->value) : std::string();
    return inner.empty() ? variable->name : inner;
  }
  return {};
}

// An arc's outline, sampled every 6 degrees at most: the outer edge, then the inner one
// back (or the centre, for a sector of a disc).
std::vector<Vec2> arc_outline(const Shape& arc) {
  std::vector<Vec2> outline;
  const double radians = std::numbers::pi / 180.0;
  const double sweep = std::clamp(arc.angle_span, -360.0, 360.0);
  const int samples = std::max(8, static_cast<int>(std::abs(sweep) / 6.0));
  auto at = [&](double radius, double degrees) {
    return Vec2{arc.point.x + radius * std::cos(degrees * radians),
                arc.point.y + radius * std::sin(degrees * radians)};
  };
  for (int i = 0; i <= samples; ++i) outline.push_back(at(arc.radius_large, arc.angle_begin + sweep * i / samples));
  if (arc.radius_small > 0) {
    for (int i = samples; i >= 0; --i) outline.push_back(at(arc.radius_small, arc.angle_begin + sweep * i / samples));
  } else if (std::abs(sweep) < 360) {
    outline.push_back(arc.point);
  }
  return outline;
}

// Core resolves the region strictly; an unknown one, `outside` (the whole world beyond
// the lines) and an empty polygon have no outline and no centre.
RegionShape region_shape(const Region& region, const Board& board, const FieldProfile& profile) {
  RegionShape shape;
  shape.label = region_label(region);
  const auto resolved = resolve_region_strict(region, BoardPlaces(profile, board));
  if (!resolved) return shape;
  switch (resolved->kind) {
    case Shape::Kind::point:
      shape.point = true;
      shape.outline = {resolved->point};
      break;
    case Shape::Kind::polygon: shape.outline = resolved->polygon; break;
    case Shape::Kind::arc: shape.outline = arc_outline(*resolved); break;
    case Shape::Kind::outside:
    case Shape::Kind::nothing: return shape;
  }
  if (!shape.outline.empty()) shape.centre = shape_centre(*resolved);
  return shape;
}

std::string one_line(std::string text) {
  std::string out;
  bool space = false;
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
      space = !out.empty();
      continue;
    }
    if (space && c != ')') out += ' ';
    space = false;
    out += c;
  }
  constexpr std::size_t limit = 110;
  if (out.size() > limit) out = out.substr(0, limit - 1) + "…";
  return out;
}

class StepLayout {
 public:
  StepLayout(const FieldProfile& profile, StepFigure& figure, Board& board)
      : profile_(profile), figure_(figure), board_(board) {}

  void add_region(const Region& region, bool with_points) {
    auto shape = region_shape(region, board_, profile_);
    if (shape.outline.empty()) return;
    if (shape.point && !with_points) return;
    figure_.regions.push_back({std::move(shape.outline), shape.point, std::move(shape.label)});
  }

  void add_condition_regions(const Condition& condition) {
    if (condition.region) add_region(**condition.region, false);
    for (const auto& operand : condition.operands) add_condition_regions(operand);
  }

  std::optional<Vec2> centre(const Region& region) const {
    return region_shape(region, board_, profile_).centre;
  }

  // The run a participant makes to the place the next step gives it.
  void reposition(const Step& next, std::size_t index, Board& after) {
    const double still = profile_.length * 0.01;
    for (const auto& participant : next.participants) {
      if (!participant.at) continue;
      const auto found = after.players.find(player_key(participant.player));
      if (found == after.players.end()) continue;
      const auto to = region_shape(*participant.at, after, profile_).centre;
      if (!to || distance(*to, found->second) <= still) continue;
      arrow(MoveKind::run, found->second, *to, index);
      found->second = *to;
    }
  }

  // Adds the arrows of one transition and returns the board its target step starts from.
  Board transition(const Transition& transition, std::size_t index) {
    Board after = board_;
    const double still = profile_.length * 0.01;  // shorter moves are not worth an arrow
    std::optional<Vec2> ball_target;
    // The ball's destination first, so that interceptors can run to it.
    for (const auto& directive : transition.directives) {
      if (directive.forbid) continue;
      for (const auto& action : directive.actions) find_ball_target(action, ball_target);
    }
    for (const auto& directive : transition.directives) {
      if (directive.forbid) continue;
      for (const auto& player : directive.players) {
        // A player's directives chain: the second starts where the first one ended.
        const auto found = after.players.find(player_key(player));
        if (found == after.players.end()) continue;
        Vec2 cursor = found->second;
        for (const auto& action : directive.actions)
          act(action, cursor, ball_target, still, index, after);
        found->second = cursor;
      }
    }
    if (ball_target) after.ball = ball_target;
    return after;
  }

 private:
  void find_ball_target(const Action& action, std::optional<Vec2>& target) const {
    if (target) return;
    switch (action.kind) {
      case ActionKind::bto:
      case ActionKind::clear:
      case ActionKind::dribble:
        if (action.region) {
          target = centre(**action.region);
        } else if (!action.players.empty()) {
          const auto found = board_.players.find(player_key(action.players.front()));
          if (found != board_.players.end()) target = found->second;
        }
        break;
      case ActionKind::seq:
        for (const auto& inner : action.actions) find_ball_target(inner, target);
        break;
      default: break;
    }
  }

  void arrow(MoveKind kind, Vec2 from, Vec2 to, std::size_t index) {
    figure_.arrows.push_back({kind, from, to, index});
  }

  // Draws an action as core's arrow table says (setplay/core/arrows.hpp), the browser's too.
  void act(const Action& action, Vec2& cursor,
           const std::optional<Vec2>& ball_target, double still, std::size_t index, Board& after) {
    if (action.kind == ActionKind::seq) {
      for (const auto& inner : action.actions) act(inner, cursor, ball_target, still, index, after);
      return;
    }
    if (action.region) add_region(**action.region, false);
    const ActionArrow& drawn = action_arrow(action.kind);
    if (drawn.style == ArrowStyle::none) return;
    const MoveKind kind = drawn.style == ArrowStyle::pass      ? MoveKind::pass
                          : drawn.style == ArrowStyle::dribble ? MoveKind::dribble
                          : drawn.style == ArrowStyle::shot    ? MoveKind::shot
                                                               : MoveKind::run;
    std::vector<Vec2> targets;
    switch (drawn.to) {
      case ArrowTo::target:
        if (action.region) {
          if (const auto to = centre(**action.region)) targets.push_back(*to);
        }
        for (const auto& target : action.players) {
          const auto found = board_.players.find(player_key(target));
          if (found != board_.players.end()) targets.push_back(found->second);
        }
        break;
      case ArrowTo::ball:
        if (const std::optional<Vec2> to = ball_target ? ball_target : board_.ball) targets.push_back(*to);
        break;
      case ArrowTo::goal: targets.push_back({profile_.length / 2.0, 0.0}); break;
      case ArrowTo::none: break;
    }
    for (const Vec2& to : targets) {
      // A run shorter than `still` is not worth an arrow; a pass or a dribble always is.
      if (drawn.style == ArrowStyle::run && distance(to, cursor) <= still) continue;
      arrow(kind, cursor, to, index);
      if (moves_player(drawn.style)) cursor = to;
    }
    if (drawn.style == ArrowStyle::shot) after.ball = Vec2{profile_.length / 2.0, 0.0};
  }

  const FieldProfile& profile_;
  StepFigure& figure_;
  Board& board_;
};

std::string step_title(const Step& step) {
  std::string title = "Step " + std::to_string(step.id);
  if (step.lead_player) title += " \u00b7 lead " + player_key(*step.lead_player);
  if (step.wait_time) title += " \u00b7 wait " + std::to_string(step.wait_time);
  if (step.abort_time) title += " \u00b7 abort " + std::to_string(step.abort_time);
  return title;
}

std::string transition_text(const Transition& transition, std::size_t index) {
  std::string text(1, static_cast<char>('A' + std::min<std::size_t>(index, 25)));
  switch (transition.kind) {
    case TransitionKind::next_step: text += "  \u2192 step " + std::to_string(transition.next_step); break;
    case TransitionKind::finish: text += "  \u2192 finish"; break;
    case TransitionKind::abort: text += "  \u2192 abort"; break;
  }
  if (transition.condition) text += "  if " + one_line(print(*transition.condition));
  return text;
}

bool plays_the_ball(const Action& action) {
  if (action.kind == ActionKind::seq)
    return std::any_of(action.actions.begin(), action.actions.end(), plays_the_ball);
  return action.kind != ActionKind::extension && action_shape(action.kind).with_ball;
}

// Whether the step's lead is the one to play the ball (and so stands at it): only then
// may a drawing without a trace put the ball at the lead's feet.
bool lead_plays_the_ball(const Step& step) {
  if (!step.lead_player) return false;
  for (const auto& transition : step.transitions)
    for (const auto& directive : transition.directives) {
      if (directive.forbid) continue;
      const bool by_lead = std::find(directive.players.begin(), directive.players.end(),
                                     *step.lead_player) != directive.players.end();
      if (by_lead && std::any_of(directive.actions.begin(), directive.actions.end(), plays_the_ball))
        return true;
    }
  return false;
}

const TraceFrame* first_frame_of_step(const Trace* trace, std::uint32_t step) {
  if (trace == nullptr) return nullptr;
  for (const auto& frame : trace->frames)
    if (frame.step && *frame.step == step) return &frame;
  return nullptr;
}

std::string traced_key(const TracePlayer& player) {
  if (!player.role.empty() && player.team == Team::our) return player.role;
  return (player.team == Team::our ? "#" : "opp #") + std::to_string(player.number);
}

void add_trace_paths(const Trace& trace, std::uint32_t step, StepFigure& figure) {
  std::map<std::string, std::vector<Vec2>> paths;
  for (const auto& frame : trace.frames) {
    if (!frame.step || *frame.step != step) continue;
    figure.trace_ball_path.push_back(frame.ball);
    for (const auto& player : frame.players) paths[traced_key(player)].push_back(player.position);
  }
  for (auto& [key, path] : paths)
    if (path.size() > 1) figure.trace_paths.push_back(std::move(path));
}

}  // namespace

std::vector<StepFigure> layout_setplay(const Setplay& setplay, const FieldProfile& profile,
                                       const RenderOptions& options) {
  std::vector<StepFigure> figures;
  std::map<std::uint32_t, Board> entry_boards;  // board a step starts from, by step id
  Board previous;
  std::set<std::string> declared;
  for (const auto& player : setplay.players) declared.insert(player_key(player));

  for (const auto& step : setplay.steps) {
    Board board = previous;
    if (const auto entry = entry_boards.find(step.id); entry != entry_boards.end())
      board = entry->second;

    const TraceFrame* frame = first_frame_of_step(options.trace, step.id);
    if (frame != nullptr) {
      board.ball = frame->ball;
      for (const auto& player : frame->players)
        if (player.team == Team::our) board.players[traced_key(player)] = player.position;
    }
    // The lead usually stands at the ball: place it first so `(pt ball)` can resolve.
    auto place = [&](const Participant& participant) {
      if (!participant.at) return;
      const auto shape = region_shape(*participant.at, board, profile);
      if (!shape.centre) return;
      board.players[player_key(participant.player)] = *shape.centre;
    };
    for (const auto& participant : step.participants)
      if (step.lead_player && participant.player == *step.lead_player) place(participant);
    const bool ball_at_lead = lead_plays_the_ball(step);
    auto ball_to_lead = [&] {
      if (board.ball || !ball_at_lead) return;
      const auto lead = board.players.find(player_key(*step.lead_player));
      if (lead != board.players.end()) board.ball = lead->second;
    };
    ball_to_lead();
    for (const auto& participant : step.participants) place(participant);
    ball_to_lead();

    StepFigure figure;
    figure.step_id = step.id;
    figure.title = step_title(step);
    if (step.condition) figure.condition = one_line(print(*step.condition));
    figure.ball = board.ball;

    StepLayout layout(profile, figure, board);
    for (const auto& participant : step.participants)
      if (participant.at) layout.add_region(*participant.at, false);
    if (step.condition) layout.add_condition_regions(*step.condition);

    for (std::size_t i = 0; i < step.transitions.size(); ++i) {
      const auto& transition = step.transitions[i];
      figure.transitions.push_back(transition_text(transition, i));
      if (transition.condition) layout.add_condition_regions(*transition.condition);
      Board after = layout.transition(transition, i);
      if (transition.kind == TransitionKind::next_step) {
        // Players without a move of their own walk to their place in the next step.
        for (const auto& next : setplay.steps)
          if (next.id == transition.next_step) layout.reposition(next, i, after);
        entry_boards.try_emplace(transition.next_step, std::move(after));
      }
    }

    // Everyone the setplay declares, then anyone else the step or the trace placed.
    std::set<std::string> drawn;
    auto draw = [&](const std::string& key, Team team) {
      if (!drawn.insert(key).second) return;
      FigurePlayer player;
      player.label = key;
      player.team = team;
      player.lead = step.lead_player && player_key(*step.lead_player) == key;
      const auto found = board.players.find(key);
      player.known = found != board.players.end();
      if (player.known) player.position = found->second;
      figure.players.push_back(std::move(player));
    };
    for (const auto& player : setplay.players) draw(player_key(player), player.team);
    for (const auto& participant : step.participants)
      draw(player_key(participant.player), participant.player.team);
    if (frame != nullptr) {
      for (const auto& player : frame->players) {
        if (player.team == Team::opp) {
          FigurePlayer opponent{traced_key(player), Team::opp, player.position, false, true};
          figure.players.push_back(std::move(opponent));
        } else if (!player.role.empty() && declared.count(player.role) == 0) {
          draw(traced_key(player), Team::our);
        }
      }
      add_trace_paths(*options.trace, step.id, figure);
    }

    previous = board;
    if (!options.step || *options.step == step.id) figures.push_back(std::move(figure));
  }
  return figures;
}

}  // namespace setplay::render
