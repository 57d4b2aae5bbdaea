// Playbook figures of a setplay as SVG: the field of a profile, the players of a step at
// their positions with role labels, arrows for the passes, runs, dribbles and shots of
// the step's transitions, the regions they name, and optionally the paths a preview
// trace actually took. Pixels live here; core only knows metres.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/core/model.hpp"
#include "setplay/support/enum_names.hpp"
#include "setplay/support/result.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::render {

// ------------------------------------------------------------------------- geometry
// Field metres -> SVG pixels for one field drawing. All profiles use the rcss convention
// (docs/profiles.md): x towards the opponent goal, drawn rightwards; y drawn downwards.
struct FieldTransform {
  double pixels_per_metre = 1;
  double field_left = 0;  // SVG x of the view's left edge (the field's x = -length/2 unzoomed)
  double field_top = 0;   // SVG y of the view's top edge (the field's top line unzoomed)
  double length = 0, width = 0;
  bool y_down = true;
  double view_x = 0, view_y = 0;  // field coordinates drawn at (field_left, field_top)

  Vec2 to_svg(Vec2 field) const;
  Vec2 to_field(Vec2 svg) const;  // the inverse, for tests and hit testing
};

// The transform that places `profile`'s field with its top-left line corner at
// (left, top), `pixels_per_metre` wide.
FieldTransform make_field_transform(const FieldProfile& profile, double pixels_per_metre,
                                    double left, double top);
bool draws_y_down(const FieldProfile& profile);

// -------------------------------------------------------------------------- traces
// The preview engine's JSON Lines trace (docs/preview.md), the parts a figure draws.
struct TracePlayer {
  Team team = Team::our;
  std::uint32_t number = 0;
  std::string role;  // empty for players without a role in the setplay
  Vec2 position;
};

struct TraceFrame {
  std::uint32_t cycle = 0;
  Vec2 ball;
  std::vector<TracePlayer> players;
  std::optional<std::uint32_t> step;  // the step being executed, if any
};

struct Trace {
  std::vector<TraceFrame> frames;
  std::string outcome;  // from the summary line: finished | aborted | timeout; empty if none
};

// Reads frames and the summary; header and event lines are skipped. Bad input is a
// Failure whose message names the line ("line 4: ball: expected an object {x, y}").
Result<Trace> parse_trace(std::string_view jsonl);

// ---------------------------------------------------------------------- step figures
// What a step's drawing shows, in field metres, before any pixel is placed. Exposed so
// that tests (and other views) can check the content apart from its SVG spelling.
enum class MoveKind : std::uint8_t { pass, run, dribble, shot };
inline constexpr auto kMoveKindNames = enum_names<MoveKind>(
    {{MoveKind::pass, "pass"}, {MoveKind::run, "run"}, {MoveKind::dribble, "dribble"}, {MoveKind::shot, "shot"}});
static_assert(kMoveKindNames.in_order());

struct FigurePlayer {
  std::string label;  // the role, or "#7" / "opp #3" for explicit and traced players
  Team team = Team::our;
  Vec2 position;
  bool lead = false;
  bool known = true;  // false: no position could be derived, drawn on the bench line
};

struct FigureArrow {
  MoveKind kind = MoveKind::pass;
  Vec2 from, to;
  std::size_t transition = 0;  // index in the step's transition list
};

// A region outline: polygon (rec, triang, named) or annular sector (arc), or a point.
struct FigureRegion {
  std::vector<Vec2> polygon;  // closed outline in field metres
  bool point = false;         // a single position: drawn as a small cross
  std::string label;          // e.g. "their_penalty_box"
};

struct StepFigure {
  std::uint32_t step_id = 0;
  std::string title;                    // "Step 1 · lead receiver · wait 5 · abort 70"
  std::string condition;                // the step's condition as text, may be empty
  std::vector<std::string> transitions;  // "A  → step 2  if (canPassPl …)"
  std::optional<Vec2> ball;  // unknown when no trace says and no lead plays it
  std::vector<FigurePlayer> players;
  std::vector<FigureArrow> arrows;
  std::vector<FigureRegion> regions;
  std::vector<std::vector<Vec2>> trace_paths;  // per traced player, field metres
  std::vector<Vec2> trace_ball_path;
};

struct RenderOptions {
  std::optional<std::uint32_t> step;  // one step; all steps in a grid when absent
  const Trace* trace = nullptr;       // draws the paths taken, and places unknown players
  double field_pixels = 720;          // width of one field drawing (goal line to goal line)
  int columns = 0;                    // grid columns; 0 chooses (2 for several steps)
  bool zoom = false;  // draw only the part of the field where the setplay happens
};

// Positions, arrows and regions of every step (or of options.step only), in step order.
std::vector<StepFigure> layout_setplay(const Setplay& setplay, const FieldProfile& profile,
                                       const RenderOptions& options = {});

struct Rendered {
  std::string svg;
  std::vector<FieldTransform> panels;  // where each step's field was drawn, in step order
};

// The drawing, or a Failure when there is nothing to draw ("setplay `x` has no step 7").
Result<Rendered> render_svg(const Setplay& setplay, const FieldProfile& profile,
                        const RenderOptions& options = {});

// The class names the SVG gives to arrows, one per MoveKind ("arrow pass", ...).
inline std::string_view move_kind_name(MoveKind kind) { return kMoveKindNames.name(kind); }

}  // namespace setplay::render
