// The edits the panes start beyond a single key: the inspector's rows and the prompt
// each one opens, a transition's target, directives added and removed, the arrow-key
// nudge of the selected participant, the mirror. Each ends in run_command (editor.cpp).
#include <cstdio>
#include <stdexcept>

#include "editor_parts.hpp"
#include "setplay/tui/editor.hpp"

namespace setplay::tui {

PlayerRef role_ref(const std::string& role) {
  PlayerRef ref;
  ref.role = role;
  return ref;
}

void Editor::mirror() {
  const Setplay* play = setplay();
  if (!play) return;
  if (!play->invertible) {
    message_ = "mirror: setplay " + play->name + " is not :invertible, so it is not mirrored (the library only inverts invertible setplays)";
    message_is_error_ = true;
    return;
  }
  run_command(edit::Mirror{play_index()}, "mirrored " + play->name + " left <-> right (y negated)");
}

// A directive from a text fragment, appended to the chosen transition's list.
void Editor::add_directive() {
  const auto rows = inspector_rows();
  if (focus_ != Focus::inspector || inspector_row_ >= rows.size() ||
      (rows[inspector_row_].kind != InspectorRow::Kind::transition && rows[inspector_row_].kind != InspectorRow::Kind::directive)) {
    message_ = "choose a transition in the inspector (i) first";
    message_is_error_ = true;
    return;
  }
  const InspectorRow row = rows[inspector_row_];
  const auto index = static_cast<std::uint32_t>(step_);
  const auto count = static_cast<std::uint32_t>(step()->transitions[row.index].directives.size());
  prompt("add directive, e.g. (do :players (list R) :actions (list (mark :players (list S))))", "",
         [this, index, row, count](const std::string& value) {
           if (value.empty()) return;
           if (run_command(edit::SetDirective{{play_index(), index, row.index}, count, edit::Source<Directive>{value}}, "directive added"))
             for (std::size_t i = 0; const auto& candidate : inspector_rows()) {
               if (candidate.kind == InspectorRow::Kind::directive && candidate.index == row.index && candidate.directive == count)
                 inspector_row_ = i;
               ++i;
             }
         });
}

void Editor::remove_directive() {
  const auto rows = inspector_rows();
  const InspectorRow row = rows[inspector_row_];
  run_command(edit::RemoveDirective{{play_index(), static_cast<std::uint32_t>(step_), row.index}, row.directive},
              "directive " + std::to_string(row.directive + 1) + " removed");
  const std::size_t now = inspector_rows().size();
  if (inspector_row_ >= now) inspector_row_ = now ? now - 1 : 0;
}

void Editor::move_selected(edit::Direction direction, edit::NudgeSize size) {
  const Step* current = step();
  if (!current || !participant_) {
    message_ = "select a participant first (Tab)";
    return;
  }
  const Participant& chosen = current->participants[*participant_];
  const std::string label = player_label(chosen.player);
  edit::ParticipantAddress at{play_index(), static_cast<std::uint32_t>(step_), static_cast<std::uint32_t>(*participant_)};
  // The edit engine's nudge: the browser's arrow keys run the same command.
  if (!run_command(edit::NudgeParticipant{at, direction, size}, label) || message_is_error_) return;
  if (const render::StepFigure* fig = figure())
    for (const auto& player : fig->players)
      if (player.label == label && player.known)
        message_ = label + " to (" + print_number(player.position.x) + ", " + print_number(player.position.y) + ")";
}

std::vector<InspectorRow> Editor::inspector_rows() const {
  std::vector<InspectorRow> rows;
  const Step* current = step();
  if (!current) return rows;
  using Kind = InspectorRow::Kind;
  rows.push_back({Kind::step_id, 0, "id", std::to_string(current->id), 0});
  rows.push_back({Kind::wait_time, 0, "waitTime", std::to_string(current->wait_time), 0});
  rows.push_back({Kind::abort_time, 0, "abortTime", std::to_string(current->abort_time), 0});
  rows.push_back({Kind::lead, 0, "leadPlayer", current->lead_player ? print(*current->lead_player) : "-", 0});
  rows.push_back({Kind::condition, 0, "condition", current->condition ? print(*current->condition) : "-", 0});
  const render::StepFigure* fig = figure();
  for (std::size_t i = 0; i < current->participants.size(); ++i) {
    const Participant& p = current->participants[i];
    std::string value = p.at ? print(*p.at) : "(no position)";
    rows.push_back({Kind::participant, static_cast<std::uint32_t>(i), print(p.player), value, 0});
    (void)fig;
  }
  for (std::size_t i = 0; i < current->transitions.size(); ++i) {
    const Transition& t = current->transitions[i];
    std::string label = t.kind == TransitionKind::next_step ? "-> " + std::to_string(t.next_step)
                        : t.kind == TransitionKind::finish ? "finish" : "abort";
    rows.push_back({Kind::transition, static_cast<std::uint32_t>(i), label, t.condition ? print(*t.condition) : "(true)", 0});
    // Its directives, one row each under it (Enter edits, X removes, A adds one).
    for (std::size_t d = 0; d < t.directives.size(); ++d)
      rows.push_back({Kind::directive, static_cast<std::uint32_t>(i), "  dir " + std::to_string(d + 1),
                      print(t.directives[d]), static_cast<std::uint32_t>(d)});
  }
  return rows;
}

// Asks where the chosen transition leads: a step id, finish or abort.
void Editor::retarget_transition() {
  const auto rows = inspector_rows();
  if (inspector_row_ >= rows.size() || rows[inspector_row_].kind != InspectorRow::Kind::transition) {
    message_ = "choose a transition in the inspector first";
    return;
  }
  const InspectorRow row = rows[inspector_row_];
  const auto index = static_cast<std::uint32_t>(step_);
  std::string current = row.label.rfind("-> ", 0) == 0 ? row.label.substr(3) : row.label;
  prompt("transition leads to (step id, finish or abort)", current, [this, index, row](const std::string& value) {
    edit::SetTransitionTarget command{{play_index(), index, row.index}, TransitionKind::next_step, 0};
    if (value == "finish") command.kind = TransitionKind::finish;
    else if (value == "abort") command.kind = TransitionKind::abort;
    else if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos && value.size() < 10)
      command.next_step = static_cast<std::uint32_t>(std::stoul(value));
    else {
      message_ = "transition: `" + value + "` is not a step id, finish or abort";
      message_is_error_ = true;
      return;
    }
    run_command(command, "transition now leads to " + value);
  });
}

std::string Editor::position_text(std::size_t participant) const {
  const Step* current = step();
  const render::StepFigure* fig = figure();
  if (!current || !fig || participant >= current->participants.size()) return {};
  const std::string label = player_label(current->participants[participant].player);
  for (const auto& player : fig->players)
    if (player.label == label && player.known) return print_number(player.position.x) + " " + print_number(player.position.y);
  return {};
}

void Editor::edit_inspector_row() {
  const auto rows = inspector_rows();
  if (inspector_row_ >= rows.size()) return;
  const InspectorRow row = rows[inspector_row_];
  const std::uint32_t index = static_cast<std::uint32_t>(step_);
  const edit::StepAddress at{play_index(), index};
  using Kind = InspectorRow::Kind;
  const auto number_field = [this, at](edit::StepField field, std::string name) {
    return [this, at, field, name](const std::string& value) {
      std::uint32_t number = 0;
      try {
        std::size_t used = 0;
        const unsigned long parsed = std::stoul(value, &used);
        if (used != value.size() || parsed > 0xFFFFFFFFul) throw std::out_of_range("");
        number = static_cast<std::uint32_t>(parsed);
      } catch (const std::exception&) {
        message_ = name + ": `" + value + "` is not a whole number";
        message_is_error_ = true;
        return;
      }
      run_command(edit::SetStepNumber{at, field, number}, name + " " + value);
    };
  };
  switch (row.kind) {
    case Kind::step_id: prompt("step id", row.value, number_field(edit::StepField::id, "id")); break;
    case Kind::wait_time: prompt("waitTime", row.value, number_field(edit::StepField::wait_time, "waitTime")); break;
    case Kind::abort_time: prompt("abortTime", row.value, number_field(edit::StepField::abort_time, "abortTime")); break;
    case Kind::lead:
      prompt("leadPlayer (role; empty removes)", row.value == "-" ? "" : row.value, [this, at](const std::string& value) {
        std::optional<PlayerRef> player;
        if (!value.empty()) player = role_ref(value);
        run_command(edit::SetLeadPlayer{at, player}, "leadPlayer " + (value.empty() ? "removed" : value));
      });
      break;
    case Kind::condition:
      prompt("condition", row.value == "-" ? "" : row.value, [this, at](const std::string& value) {
        edit::SetCondition command{edit::ConditionPlace::step, {at.setplay, at.step, 0}, edit::Source<Condition>{value}};
        run_command(command, "step condition set");
      });
      break;
    case Kind::participant:
      participant_ = row.index;
      prompt("position of " + row.label + " (x y)", position_text(row.index), [this, index, row](const std::string& value) {
        double x = 0, y = 0;
        char extra = 0;
        if (std::sscanf(value.c_str(), "%lf %lf %c", &x, &y, &extra) != 2) {
          message_ = "position: write two numbers, x and y";
          message_is_error_ = true;
          return;
        }
        run_command(edit::MoveParticipant{{play_index(), index, row.index}, x, y}, row.label + " placed");
      });
      break;
    case Kind::directive:
      prompt("directive " + std::to_string(row.directive + 1) + " of the transition", row.value, [this, index, row](const std::string& value) {
        if (value.empty()) {
          message_ = "directive: empty text (X removes a directive)";
          message_is_error_ = true;
          return;
        }
        run_command(edit::SetDirective{{play_index(), index, row.index}, row.directive, edit::Source<Directive>{value}},
                    "directive " + std::to_string(row.directive + 1) + " set");
      });
      break;
    case Kind::transition:
      prompt("condition of " + row.label, row.value, [this, index, row](const std::string& value) {
        edit::SetCondition command{edit::ConditionPlace::transition, {play_index(), index, row.index}, edit::Source<Condition>{value}};
        run_command(command, "transition condition set");
      });
      break;
  }
}

}  // namespace setplay::tui
