// From a setplay to step figures in field metres: where each role stands in a step,
// where the ball is, which moves the step's transitions ask for, which regions they name.
// Positions a step does not state are carried over from the step that leads into it.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "render/svg.hpp"
#include "setplay/setplay.hpp"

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

Vec2 add(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::optional<double> number_value(const Number& number) {
  if (number.is_param()) return std::nullopt;
  return number.value;
}

std::optional<Vec2> resolve_point(const Point& point, const Board& board);

struct PointResolver {
  const Board& board;
  std::optional<Vec2> operator()(const PointXY& p) const {
    const auto x = number_value(p.x);
    const auto y = number_value(p.y);
    if (!x || !y) return std::nullopt;
    return Vec2{*x, *y};
  }
  std::optional<Vec2> operator()(const PointBall&) const { return board.ball; }
  std::optional<Vec2> operator()(const PointOfPlayer& p) const {
    const auto found = board.players.find(player_key(p.player));
    if (found == board.players.end()) return std::nullopt;
    return found->second;
  }
  std::optional<Vec2> operator()(const PointRelative& p) const {
    const auto origin = resolve_point(*p.origin, board);
    const auto x = number_value(p.x);
    const auto y = number_value(p.y);
    if (!origin || !x || !y) return std::nullopt;
    return add(*origin, {*x, *y});
  }
  std::optional<Vec2> operator()(const PointVariable& p) const {
    if (!p.value) return std::nullopt;
    return resolve_point(**p.value, board);
  }
  std::optional<Vec2> operator()(const PointParam&) const { return std::nullopt; }
  std::optional<Vec2> operator()(const PointArithmetic& p) const {
    const auto a = resolve_point(*p.lhs, board);
    const auto b = resolve_point(*p.rhs, board);
    if (!a || !b) return std::nullopt;
    switch (p.op) {
      case '+': return Vec2{a->x + b->x, a->y + b->y};
      case '-': return Vec2{a->x - b->x, a->y - b->y};
      case '*': return Vec2{a->x * b->x, a->y * b->y};
      case '/':
        if (b->x == 0 || b->y == 0) return std::nullopt;
        return Vec2{a->x / b->x, a->y / b->y};
      default: return std::nullopt;
    }
  }
};

std::optional<Vec2> resolve_point(const Point& point, const Board& board) {
  return std::visit(PointResolver{board}, point.value);
}

const NamedRegionGeometry* named_region(const FieldProfile& profile, std::string_view name) {
  if (const auto* found = find_named_region(profile, name)) return found;
  for (const auto& alias : profile.aliases)
    if (alias.alias == name) return find_named_region(profile, alias.canonical);
  return nullptr;
}

// The outline and the representative point of a region, when they can be known.
struct RegionShape {
  std::vector<Vec2> outline;
  std::optional<Vec2> centre;
  bool point = false;
  std::string label;
};

Vec2 polygon_centre(const std::vector<Vec2>& polygon) {
  Vec2 sum;
  for (const auto& v : polygon) sum = add(sum, v);
  const double n = polygon.empty() ? 1.0 : static_cast<double>(polygon.size());
  return {sum.x / n, sum.y / n};
}

RegionShape region_shape(const Region& region, const Board& board, const FieldProfile& profile);

struct RegionShaper {
  const Board& board;
  const FieldProfile& profile;

  RegionShape operator()(const Point& point) const {
    RegionShape shape;
    shape.point = true;
    shape.centre = resolve_point(point, board);
    if (shape.centre) shape.outline = {*shape.centre};
    return shape;
  }
  RegionShape operator()(const RegionNamed& named) const {
    RegionShape shape;
    shape.label = named.name;
    const auto* geometry = named_region(profile, named.name);
    if (geometry == nullptr || geometry->outside || geometry->polygon.empty()) return shape;
    shape.outline = geometry->polygon;
    shape.centre = polygon_centre(shape.outline);
    return shape;
  }
  RegionShape operator()(const RegionVariable& variable) const {
    if (!variable.value) return {};
    auto shape = region_shape(**variable.value, board, profile);
    if (shape.label.empty()) shape.label = variable.name;
    return shape;
  }
  RegionShape operator()(const RegionParam&) const { return {}; }
  RegionShape operator()(const Arc& arc) const {
    RegionShape shape;
    const auto centre = resolve_point(arc.center, board);
    const auto inner = number_value(arc.radius_small);
    const auto outer = number_value(arc.radius_large);
    const auto begin = number_value(arc.angle_begin);
    const auto span = number_value(arc.angle_span);
    if (!centre || !inner || !outer || !begin || !span) return shape;
    const double radians = std::numbers::pi / 180.0;
    const double sweep = std::clamp(*span, -360.0, 360.0);
    const int samples = std::max(8, static_cast<int>(std::abs(sweep) / 6.0));
    auto at = [&](double radius, double degrees) {
      return Vec2{centre->x + radius * std::cos(degrees * radians),
                  centre->y + radius * std::sin(degrees * radians)};
    };
    for (int i = 0; i <= samples; ++i) shape.outline.push_back(at(*outer, *begin + sweep * i / samples));
    if (*inner > 0) {
      for (int i = samples; i >= 0; --i) shape.outline.push_back(at(*inner, *begin + sweep * i / samples));
    } else if (std::abs(sweep) < 360) {
      shape.outline.push_back(*centre);
    }
    const bool whole_disc = std::abs(sweep) >= 360 && *inner <= 0;
    shape.centre = whole_disc ? *centre : at((*inner + *outer) / 2.0, *begin + sweep / 2.0);
    return shape;
  }
  RegionShape operator()(const Triangle& triangle) const {
    RegionShape shape;
    for (const auto& point : triangle.points) {
      const auto corner = resolve_point(point, board);
      if (!corner) return {};
      shape.outline.push_back(*corner);
    }
    if (!shape.outline.empty()) shape.centre = polygon_centre(shape.outline);
    return shape;
  }
  RegionShape operator()(const Rectangle& rectangle) const {
    RegionShape shape;
    if (rectangle.points.size() != 2) return shape;
    const auto a = resolve_point(rectangle.points[0], board);
    const auto b = resolve_point(rectangle.points[1], board);
    if (!a || !b) return shape;
    shape.outline = {{a->x, a->y}, {b->x, a->y}, {b->x, b->y}, {a->x, b->y}};
    shape.centre = polygon_centre(shape.outline);
    return shape;
  }
};

RegionShape region_shape(const Region& region, const Board& board, const FieldProfile& profile) {
  return std::visit(RegionShaper{board, profile}, region.value);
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

  void act(const Action& action, Vec2& cursor,
           const std::optional<Vec2>& ball_target, double still, std::size_t index, Board& after) {
    switch (action.kind) {
      case ActionKind::pos: {
        if (!action.region) break;
        add_region(**action.region, false);
        if (const auto to = centre(**action.region); to && distance(*to, cursor) > still) {
          arrow(MoveKind::run, cursor, *to, index);
          cursor = *to;
        }
        break;
      }
      case ActionKind::bto:
      case ActionKind::clear: {
        if (action.region) {
          add_region(**action.region, false);
          if (const auto to = centre(**action.region)) arrow(MoveKind::pass, cursor, *to, index);
        }
        for (const auto& target : action.players) {
          const auto found = board_.players.find(player_key(target));
          if (found != board_.players.end()) arrow(MoveKind::pass, cursor, found->second, index);
        }
        break;
      }
      case ActionKind::dribble: {
        if (!action.region) break;
        add_region(**action.region, false);
        if (const auto to = centre(**action.region)) {
          arrow(MoveKind::dribble, cursor, *to, index);
          cursor = *to;
        }
        break;
      }
      case ActionKind::shoot: {
        arrow(MoveKind::shot, cursor, {profile_.length / 2.0, 0.0}, index);
        after.ball = Vec2{profile_.length / 2.0, 0.0};
        break;
      }
      case ActionKind::intercept:
      case ActionKind::receiveBall: {
        const std::optional<Vec2> to = ball_target ? ball_target : board_.ball;
        if (to && distance(*to, cursor) > still) {
          arrow(MoveKind::run, cursor, *to, index);
          cursor = *to;
        }
        break;
      }
      case ActionKind::mark:
      case ActionKind::markl:
      case ActionKind::attentionTo:
        if (action.region) add_region(**action.region, false);
        break;
      case ActionKind::seq:
        for (const auto& inner : action.actions)
          act(inner, cursor, ball_target, still, index, after);
        break;
      default: break;
    }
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

std::string_view move_kind_name(MoveKind kind) {
  switch (kind) {
    case MoveKind::pass: return "pass";
    case MoveKind::run: return "run";
    case MoveKind::dribble: return "dribble";
    case MoveKind::shot: return "shot";
  }
  return "pass";
}

}  // namespace setplay::render
