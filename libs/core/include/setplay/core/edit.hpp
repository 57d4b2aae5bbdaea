// The edit engine: every graphical edit as a typed command on a document's text, whose
// result is one text patch written by core's printer. Text outside the patch stays byte
// for byte what it was; undo is the inverse patch. Used by the terminal editor and, via
// POST /api/edit, by the browser (docs/editing.md, docs/api.md).
//
// Addressing: setplays, steps, participants, transitions and directives by their index
// in the document's lists (file order, 0-based); a transition's target by step id; a
// region anywhere in a setplay by the byte offset where its text begins (the `span.begin`
// of the model's Region node). Errors are values (a Failure), never exceptions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "setplay/core/diagnostics.hpp"
#include "setplay/core/model.hpp"
#include "setplay/support/result.hpp"
#include "setplay/support/text_patch.hpp"

namespace setplay::edit {

// ------------------------------------------------------------------------- patches
// support's text-patch kit (setplay/support/text_patch.hpp), which every editor shares.
using Patch = text_patch::Patch;
// The text with `patch` applied. A patch outside the text is clamped to its end.
using text_patch::apply_patch;
// The patch that turns apply_patch(text, patch) back into `text`.
using text_patch::inverse;

// ------------------------------------------------------------------------ commands
struct StepAddress {
  std::uint32_t setplay = 0;
  std::uint32_t step = 0;
};
struct ParticipantAddress {
  std::uint32_t setplay = 0;
  std::uint32_t step = 0;
  std::uint32_t participant = 0;
};
struct TransitionAddress {
  std::uint32_t setplay = 0;
  std::uint32_t step = 0;
  std::uint32_t transition = 0;
};

// Places a participant at the point (x, y), metres. A participant without a position or
// at a literal point gets (pt :x X :y Y); one at a rec, triang or arc of literal points
// is moved as a whole so that the region's centre lands on (x, y).
struct MoveParticipant {
  ParticipantAddress at;
  double x = 0, y = 0;
};
// Shifts a participant's position by (dx, dy): literal points, the offset of a ptRel
// (its reference stays), and every literal point of a rec, triang or arc.
struct TranslateParticipant {
  ParticipantAddress at;
  double dx = 0, dy = 0;
};

// The arrow-key move, one rule for every editor (the browser sends it, the terminal editor
// runs it): a participant's literal points or ptRel offset shift by one nudge along one
// axis; the other coordinate is not touched, so its text stays as it was (no rounding,
// no snapping to a grid).
enum class NudgeSize : std::uint8_t { fine, normal, coarse };
enum class Direction : std::uint8_t { left, right, up, down };  // screen: up is -y
// One row per size: its name on the wire and in key sheets, and its metres.
struct NudgeSizeInfo {
  NudgeSize size;
  std::string_view name;
  double metres;
};
inline constexpr NudgeSizeInfo kNudgeSizes[] = {
    {NudgeSize::fine, "fine", 0.1}, {NudgeSize::normal, "normal", 0.5}, {NudgeSize::coarse, "coarse", 5.0}};
double nudge_metres(NudgeSize size);
// The (dx, dy) of one nudge, metres; exactly one of them is non-zero.
std::pair<double, double> nudge_delta(Direction direction, NudgeSize size);
struct NudgeParticipant {
  ParticipantAddress at;
  Direction direction = Direction::right;
  NudgeSize size = NudgeSize::normal;
};

// The handle of a region that a drag moves.
enum class RegionHandle : std::uint8_t {
  point,         // rec corner or triang vertex number `index`, to (x, y)
  center,        // arc centre, to (x, y)
  radius_small,  // arc inner radius: the distance from the centre to (x, y)
  radius_large,  // arc outer radius: the same
  angle_begin,   // arc begin angle: towards (x, y), the end angle kept
  angle_end,     // arc end angle: towards (x, y), the begin angle kept
  body,          // the whole region shifted by (x, y) taken as a displacement
};
struct MoveRegionHandle {
  std::uint32_t setplay = 0;
  std::uint32_t region_offset = 0;  // the Region node's span.begin
  RegionHandle handle = RegionHandle::point;
  std::uint32_t index = 0;  // for RegionHandle::point
  double x = 0, y = 0;
};

enum class StepField : std::uint8_t { id, wait_time, abort_time };
// Setting the id makes every nextStep to the old id follow; an id in use is an error.
struct SetStepNumber {
  StepAddress at;
  StepField field = StepField::wait_time;
  std::uint32_t value = 0;
};
struct SetLeadPlayer {
  StepAddress at;
  std::optional<PlayerRef> player;  // nullopt removes :leadPlayer
};

// Appends a step with a free id (one more than the largest), waitTime 0 and abortTime 0.
// With `copy_from` the new step follows from that step (docs/editing.md, "Context
// defaults"): its participants stand where they stood there; when a `do` directive of
// that step passes to a player (`bto :players`), that player is the new step's lead and
// its condition is `(bowner :players (list P))`; otherwise the lead is copied.
struct AddStep {
  std::uint32_t setplay = 0;
  std::optional<std::uint32_t> copy_from;  // a step index
};
// Removes a step and every nextStep transition (in other steps) that leads to it.
struct RemoveStep {
  StepAddress at;
};
// Gives the steps the ids 0, 1, 2 ... in file order; every nextStep follows.
struct RenumberSteps {
  std::uint32_t setplay = 0;
};

// Adds a participant to a step (and the role to the setplay's :players when it is not
// declared there); at (x, y) when given.
struct AddParticipant {
  StepAddress at;
  PlayerRef player;
  std::optional<double> x, y;  // both or neither
};
struct RemoveParticipant {
  ParticipantAddress at;
};

// Adds a transition at the end of a step's list, without a condition (it always holds:
// `(true)` would say the same, but the FC Portugal library rejects it) or directives.
struct AddTransition {
  StepAddress at;
  TransitionKind kind = TransitionKind::next_step;
  std::uint32_t next_step = 0;  // a step id, for next_step
};
struct RemoveTransition {
  TransitionAddress at;
};
// Moves transition `at.transition` of the step to position `to` of its list.
struct MoveTransition {
  TransitionAddress at;
  std::uint32_t to = 0;
};
// Retargets a transition: its kind, and the step id for next_step.
struct SetTransitionTarget {
  TransitionAddress at;
  TransitionKind kind = TransitionKind::next_step;
  std::uint32_t next_step = 0;
};

// A condition, directive or node given as text (a fragment in the language, parsed as
// that node) or in structured form (a model value; its spans are ignored).
template <class Node>
using Source = std::variant<std::string, Node>;

enum class ConditionPlace : std::uint8_t { step, transition, abort };
struct SetCondition {
  ConditionPlace place = ConditionPlace::step;
  TransitionAddress at;  // .step unused for abort, .transition used for transition only
  std::optional<Source<Condition>> condition;  // nullopt removes it (not for a step's)
};

// Replaces directive `directive` of a transition, or appends one when `directive` is
// the list's length.
struct SetDirective {
  TransitionAddress at;
  std::uint32_t directive = 0;
  Source<Directive> value;
};
struct RemoveDirective {
  TransitionAddress at;
  std::uint32_t directive = 0;
};

// Gives `player` one more action in a transition (an arrow drawn on the field): the
// action ends the actions of the transition's last `do` directive for that player alone,
// or a new `(do :players (list P) :actions (list A))` ends its directives.
struct AddAction {
  TransitionAddress at;
  PlayerRef player;
  Source<Action> action;
};

// Renames a role in the setplay's declarations and every reference to it; nothing else
// (another setplay, a parameter or a region of the same spelling) changes. A new name
// already in use is an error.
struct RenameRole {
  std::uint32_t setplay = 0;
  std::string from, to;
};

// Mirrors an invertible setplay left <-> right as the FC Portugal library inverts it
// (docs/language.md, "Mirroring"): every literal y, ptRel offset y and arc angle negated,
// left/right named regions swapped.
struct Mirror {
  std::uint32_t setplay = 0;
};

// Replaces the node of `node`'s type whose text begins at byte `offset` (its span.begin)
// by `node`, in structured form: the general edit of a form-based inspector. The engine
// still writes only what differs (a changed name inside a whole new step is one token's
// node). For a setplay, `offset` is the setplay's own span.begin.
using AnyNode = std::variant<Setplay, Step, Transition, Directive, Participant, Action, Condition,
                             Region, Point, PlayerRef>;
struct ReplaceNode {
  std::uint32_t setplay = 0;
  std::uint32_t offset = 0;
  AnyNode node;
};

// A new action or condition of the kind `name` where the user picked one (new_node.hpp
// makes it, so that no editor keeps its own defaults): the node of that type whose text
// begins at byte `offset` becomes it, or with `append` (actions only) it ends the actions
// of the directive that begins there.
enum class NewNodeKind : std::uint8_t { action, condition };
struct NewNode {
  std::uint32_t setplay = 0;
  std::uint32_t offset = 0;
  NewNodeKind kind = NewNodeKind::action;
  std::string name;
  bool append = false;
};

using Command =
    std::variant<MoveParticipant, TranslateParticipant, NudgeParticipant, MoveRegionHandle, SetStepNumber,
                 SetLeadPlayer, AddStep, RemoveStep, RenumberSteps, AddParticipant,
                 RemoveParticipant, AddTransition, RemoveTransition, MoveTransition,
                 SetTransitionTarget, SetCondition, SetDirective, RemoveDirective, RenameRole,
                 Mirror, ReplaceNode, NewNode,
                 AddAction>;

// The command's name as the server's JSON spells it ("moveParticipant" ...).
std::string_view command_name(const Command& command);

// -------------------------------------------------------------------------- results
// A command that applied. When it fails, apply's Result holds a Failure whose message
// says what and where ("step 7 does not exist in setplay 0").
struct Edited {
  Patch patch;  // empty when the command changes nothing
  Patch undo;   // the inverse patch: turns the new text back into `text`
  // The new text is apply_patch(text, patch); the changed bytes in it are
  // [patch.begin, patch.begin + patch.replacement.size()).
  Document document;        // the new text parsed (the engine checks it reads back)
  Diagnostics diagnostics;  // the parser's warnings on the new text (no errors)
};

// Applies `command` to `text`. The text must parse without errors; otherwise the result
// says so. `document`, when given, must be parse(text).document (saves a parse).
Result<Edited> apply(std::string_view text, const Command& command);
Result<Edited> apply(std::string_view text, const Document& document, const Command& command);

// The setplay's mirrored copy as a model (the `mirror` command's rule, applied to a copy
// of `setplay`): what the FC Portugal library plays as the INV_ copy of an invertible
// setplay (setplay eval's fcportugal semantics). A Failure when it cannot be mirrored.
Result<Setplay> mirrored_setplay(const Setplay& setplay);

// ------------------------------------------------------------------------ templates
// The text of a new file holding one setplay called `name` (made a valid identifier),
// written by the printer: two roles, one step at kick-off, a pass and finish (without a
// condition: the pass is played and the setplay finishes), at coordinates of the default
// pitch (rcss2d), which profile inference picks for it.
std::string new_setplay_text(std::string_view name);

}  // namespace setplay::edit
