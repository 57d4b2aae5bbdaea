// The edit engine (setplay/core/edit.hpp): each command changes a copy of one setplay; the
// splicer (edit_splice.hpp) writes the difference as the smallest reprinted nodes; the
// result is checked by parsing it back before anyone sees it. This file holds the entry
// points, the commands' addressing and dispatch, and the patch's assembly; the commands
// themselves are in the files edit_command.hpp lists.
#include "setplay/core/edit.hpp"

#include <algorithm>

#include "edit_command.hpp"
#include "edit_splice.hpp"
#include "printer_fragment.hpp"
#include "setplay/core/setplay.hpp"
#include "text_rules.hpp"

namespace setplay::edit {

namespace detail {

// ------------------------------------------------------------------- addressing
Outcome<Step*> find_step(Setplay& s, std::uint32_t index) {
  if (index >= s.steps.size())
    return Failure{"step " + num(index) + " does not exist in setplay `" + s.name + "` (it has " +
                   num(static_cast<std::uint32_t>(s.steps.size())) + " steps)"};
  return &s.steps[index];
}

Outcome<Participant*> find_participant(Step& step, std::uint32_t index) {
  if (index >= step.participants.size())
    return Failure{"participant " + num(index) + " does not exist in step " + num(step.id)};
  return &step.participants[index];
}

Outcome<Transition*> find_transition(Step& step, std::uint32_t index) {
  if (index >= step.transitions.size())
    return Failure{"transition " + num(index) + " does not exist in step " + num(step.id)};
  return &step.transitions[index];
}

}  // namespace detail

namespace {

using detail::Change;
using detail::num;
using detail::run;
using text_rules::Overloaded;

Change run_command(Setplay& s, const Command& command) {
  return std::visit([&](const auto& c) { return run(s, c); }, command);
}

std::uint32_t setplay_of(const Command& command) {
  return std::visit(
      Overloaded{
          [](const MoveParticipant& c) { return c.at.setplay; },
          [](const TranslateParticipant& c) { return c.at.setplay; },
          [](const NudgeParticipant& c) { return c.at.setplay; },
          [](const RemoveParticipant& c) { return c.at.setplay; },
          [](const MoveRegionHandle& c) { return c.setplay; },
          [](const AddStep& c) { return c.setplay; },
          [](const RenumberSteps& c) { return c.setplay; },
          [](const RenameRole& c) { return c.setplay; },
          [](const Mirror& c) { return c.setplay; },
          [](const ReplaceNode& c) { return c.setplay; },
          [](const NewNode& c) { return c.setplay; },
          [](const auto& c) { return c.at.setplay; },
      },
      command);
}

// ------------------------------------------------------------------ assembling
// The patch's text parses without errors into `expected`.
bool reads_as(std::string_view text, const Patch& patch, const Document& expected, ParseResult& got) {
  const std::string after = apply_patch(text, patch);
  ParseResult parsed = parse(after);
  if (has_errors(parsed.diagnostics)) return false;
  if (!(parsed.document == expected)) return false;
  got = std::move(parsed);
  return true;
}

Failure failed(std::string message) { return Failure{std::move(message), {}}; }

}  // namespace

std::string_view command_name(const Command& command) {
  return std::visit(Overloaded{
                        [](const MoveParticipant&) { return "moveParticipant"; },
                        [](const TranslateParticipant&) { return "translateParticipant"; },
                        [](const NudgeParticipant&) { return "nudgeParticipant"; },
                        [](const MoveRegionHandle&) { return "moveRegionHandle"; },
                        [](const SetStepNumber&) { return "setStepNumber"; },
                        [](const SetLeadPlayer&) { return "setLeadPlayer"; },
                        [](const AddStep&) { return "addStep"; },
                        [](const RemoveStep&) { return "removeStep"; },
                        [](const RenumberSteps&) { return "renumberSteps"; },
                        [](const AddParticipant&) { return "addParticipant"; },
                        [](const RemoveParticipant&) { return "removeParticipant"; },
                        [](const AddTransition&) { return "addTransition"; },
                        [](const RemoveTransition&) { return "removeTransition"; },
                        [](const MoveTransition&) { return "moveTransition"; },
                        [](const SetTransitionTarget&) { return "setTransitionTarget"; },
                        [](const SetCondition&) { return "setCondition"; },
                        [](const SetDirective&) { return "setDirective"; },
                        [](const RemoveDirective&) { return "removeDirective"; },
                        [](const RenameRole&) { return "renameRole"; },
                        [](const Mirror&) { return "mirror"; },
                        [](const ReplaceNode&) { return "replaceNode"; },
                        [](const NewNode&) { return "newNode"; },
                        [](const AddAction&) { return "addAction"; },
                    },
                    command);
}

double nudge_metres(NudgeSize size) {
  for (const NudgeSizeInfo& row : kNudgeSizes)
    if (row.size == size) return row.metres;
  return 0;
}

std::pair<double, double> nudge_delta(Direction direction, NudgeSize size) {
  const double m = nudge_metres(size);
  switch (direction) {
    case Direction::left: return {-m, 0.0};
    case Direction::right: return {m, 0.0};
    case Direction::up: return {0.0, -m};
    case Direction::down: return {0.0, m};
  }
  return {0.0, 0.0};
}

Result<Edited> apply(std::string_view text, const Command& command) {
  if (text.size() > 0xFFFFFFF0u) return failed("the text is too large to edit");
  ParseResult parsed = parse(text);
  if (has_errors(parsed.diagnostics)) {
    const Diagnostic& first =
        *std::find_if(parsed.diagnostics.begin(), parsed.diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::error; });
    const LineColumn at = SourceMap(text).locate(first.span.begin);
    return failed("the text does not parse (" + num(at.line) + ":" + num(at.column) + ": " +
                  first.message + "); fix it before a graphical edit");
  }
  Result<Edited> result = apply(text, parsed.document, command);
  if (result && result->patch.empty()) result->diagnostics = std::move(parsed.diagnostics);
  return result;
}

Result<Edited> apply(std::string_view text, const Document& document, const Command& command) {
  const std::uint32_t index = setplay_of(command);
  if (index >= document.setplays.size())
    return failed("setplay " + num(index) + " does not exist (the file has " +
                  num(static_cast<std::uint32_t>(document.setplays.size())) + ")");
  const Setplay& before = document.setplays[index];
  Setplay after = before;
  if (auto failure = run_command(after, command)) return failed(std::move(failure->message));

  Edited result;
  if (after == before) {
    result.document = document;
    return result;
  }
  Document expected = document;
  expected.setplays[index] = after;

  const bool roles_before = fragment::some_role_is_prefix_of_another(before);
  const bool roles_after = fragment::some_role_is_prefix_of_another(after);
  ParseResult got;
  // The smallest splices, unless the prefix-role rule flips: then every role reference
  // in the setplay changes its spelling, and the setplay is written whole.
  if (roles_before == roles_after) {
    auto splices = edit_detail::diff_setplay(text, before, after, roles_after);
    if (text_patch::disjoint(splices)) {
      Patch patch = text_patch::merge(text, std::move(splices));
      if (reads_as(text, patch, expected, got)) {
        result.undo = inverse(text, patch);
        result.patch = std::move(patch);
        result.document = std::move(got.document);
        result.diagnostics = std::move(got.diagnostics);
        return result;
      }
    }
  }
  Patch whole{before.span.begin, before.span.end,
              edit_detail::reindent(fragment::print_setplay_body(after), text, before.span.begin)};
  if (reads_as(text, whole, expected, got)) {
    result.undo = inverse(text, whole);
    result.patch = std::move(whole);
    result.document = std::move(got.document);
    result.diagnostics = std::move(got.diagnostics);
    return result;
  }
  return failed("the edited setplay does not read back as the edit describes (a printer "
                "limit); nothing was changed");
}

Result<Setplay> mirrored_setplay(const Setplay& setplay) {
  Setplay copy = setplay;
  if (Change failure = run(copy, Mirror{})) return *failure;
  return copy;
}

std::string new_setplay_text(std::string_view name) {
  std::string id;
  for (char c : name) id += text_rules::is_name_char(c) ? c : '_';
  if (id.empty() || text_rules::looks_numeric(id)) id = "setplay_" + id;
  const std::string text = "(setplay :name " + id +
                           " :id 0 :invertible false"
                           " :players (list kicker receiver)"
                           " :steps (seq (step :id 0 :waitTime 10 :abortTime 100"
                           " :participants (list (at kicker (pt :x 0 :y 0)) (at receiver (pt :x 15 :y 8)))"
                           " :condition (playm ko_our) :leadPlayer kicker"
                           " :transitions (list (finish"
                           " :directives (list (do :players (list kicker) :actions (list (bto :players (list receiver))))))))))";
  return print(parse(text).document);
}

}  // namespace setplay::edit
