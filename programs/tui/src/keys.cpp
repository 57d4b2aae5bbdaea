#include "setplay/tui/keys.hpp"

#include <algorithm>

#include "setplay/tui/editor.hpp"

namespace setplay::tui {
namespace {

using enum Action;
constexpr KeyMode P = KeyMode::panes, V = KeyMode::preview;

// Names of shared actions are the browser's (programs/web/src/keymap.js); the rest are ours.
const KeyRow kRows[] = {
    {P, help, {U'?'}, "help", "?", "this sheet"},
    {P, quit, {U'q', ctrl('c')}, "quit", "q Ctrl-C", "quit (asks when there are unsaved changes)"},
    {P, undo, {U'u', ctrl('z')}, "undo", "u Ctrl-Z", "undo"},
    {P, redo, {ctrl('r'), ctrl('y')}, "redo", "Ctrl-R Ctrl-Y", "redo"},
    {P, save, {U's', ctrl('s')}, "save", "s Ctrl-S", "save (atomic; a file changed on disk is never overwritten silently)"},
    {P, external_editor, {U'e'}, "externalEditor", "e", "edit the text in $EDITOR, re-read on return"},
    {P, library, {U'l'}, "library", "l", "back to the library"},
    {P, preview, {U'p'}, "preview", "p", "run the preview"},
    {P, live, {U'v'}, "live", "v", "live preview on or off (outcome and estimate on the status line)"},
    {P, previous_step, {U'['}, "previousStep", "[", "previous step"},
    {P, next_step, {U']'}, "nextStep", "]", "next step"},
    {P, focus_field, {U'f'}, "focusField", "f Esc", "field"},
    {P, focus_inspector, {U'i'}, "focusInspector", "i", "inspector (Enter edits the field)"},
    {P, focus_problems, {U'g', U'j'}, "focusProblems", "g j", "diagnostics (Enter jumps)"},
    {P, focus_text, {U't'}, "focusText", "t", "text"},
    {P, add_step, {U'n'}, "addStep", "n", "add a step (copy of this one)"},
    {P, remove_step, {U'D'}, "removeStep", "D", "remove this step (nextSteps to it go too)"},
    {P, renumber, {U'N'}, "renumberSteps", "N", "renumber the steps 0, 1, 2 ... (nextSteps follow)"},
    {P, mirror, {U'M'}, "mirror", "M", "mirror left <-> right (:invertible only)"},
    {P, add_participant, {U'a'}, "addParticipant", "a", "add (asks the role)"},
    {P, remove_participant, {U'd'}, "removeParticipant", "d", "remove the selected one"},
    {P, add_transition, {U'T'}, "addTransition", "T", "add (asks: step id, finish or abort)"},
    {P, remove_selected, {U'X'}, "removeSelected", "X", "in the inspector: remove the transition or directive"},
    {P, add_directive, {U'A'}, "addDirective", "A", "in the inspector: add a directive (text)"},
    {P, previous_setplay, {U'{'}, "previousSetplay", "{", "previous setplay"},
    {P, next_setplay, {U'}'}, "nextSetplay", "}", "next setplay of the file"},
    {P, choose_setplay, {U'S'}, "chooseSetplay", "S", "choose one by number or name"},
    {V, play_pause, {U' '}, "playPause", "Space", "play/pause"},
    {V, cycle_forward, {U'.'}, "stepCycle", ".", "+1 cycle"},
    {V, cycle_back, {U','}, "stepBack", ",", "-1 cycle"},
    {V, faster, {U'+', U'='}, "faster", "+", "faster"},
    {V, slower, {U'-'}, "slower", "-", "slower"},
    {V, close_preview, {U'p', U'q'}, "closePreview", "p Esc", "close"},
};

std::string pad(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

// "label  what" of each action, joined with a wide gap: one line of the sheet.
std::string entries(std::initializer_list<Action> actions) {
  std::string out;
  for (Action a : actions) {
    const KeyRow& row = row_of(a);
    if (!out.empty()) out += "    ";
    out += std::string(row.label) + "  " + std::string(row.what);
  }
  return out;
}

}  // namespace

std::span<const KeyRow> key_rows() { return kRows; }

std::optional<Action> action_for(KeyMode mode, char32_t key) {
  for (const KeyRow& row : kRows)
    if (row.mode == mode && row.keys.find(key) != std::u32string::npos) return row.action;
  return std::nullopt;
}

const KeyRow& row_of(Action action) {
  return *std::find_if(std::begin(kRows), std::end(kRows), [action](const KeyRow& r) { return r.action == action; });
}

std::vector<std::string> key_sheet() {
  const auto line = [](std::string_view section, std::string body) { return pad(std::string(section), 18) + body; };
  return {
      "Key sheet (any key closes)",
      "",
      line("Everywhere", entries({help, quit})),
      line("Selection", "Tab Shift-Tab  next / previous participant    [ ] PgUp PgDn  previous / next step"),
      line("", "mouse click  select a player or a step    mouse drag  move a player (one undo step)"),
      line("Moving", "arrows  0.5 m     Shift+arrows  5 m (the edit engine's nudge, as in the browser)"),
      line("Setplays", entries({previous_setplay, next_setplay, choose_setplay})),
      line("Steps", entries({add_step, remove_step})),
      line("", entries({renumber, mirror})),
      line("Participants", entries({add_participant, remove_participant})),
      line("Transitions", entries({add_transition}) + "    in the inspector: R retarget, X remove"),
      line("Directives", "in the inspector, on a transition or a directive: A add one (text);  on a directive: Enter edit, X remove"),
      line("Undo", entries({undo, redo})),
      line("Panes", entries({focus_inspector, focus_problems, focus_text, focus_field})),
      line("Files", entries({save})),
      line("", entries({external_editor, library})),
      line("Preview", entries({preview, live})),
      line("", entries({play_pause, cycle_forward, cycle_back, faster, slower, close_preview})),
      line("", "Left/Right  scrub (Shift 10)    Home End  first / last cycle"),
      line("Library", "Up/Down  Enter open  n new from the template  c duplicate  D delete (asks)"),
      line("Strategy files", "Tab Shift-Tab  positioning   arrows  its home (Shift x10)   b  the arrows move the ball   + -  priority"),
      line("", "mouse drag  a home, a corner of the selected region or the ball (one undo step)   f  formation"),
      line("", "x X  y Y  the selected attraction -/+ 0.1 on x, on y"),
      line("", "u  undo   U Ctrl-R  redo   s  save   l  library"),
  };
}

std::string field_hint() {
  const auto keys = [](Action a) { return std::string(row_of(a).label.substr(0, row_of(a).label.find(' '))); };
  return "Tab player  arrows move (Shift x10)  [ ] step  " + keys(undo) + " undo  " + keys(save) + " save  " +
         keys(preview) + " preview  " + keys(live) + " live  ? keys  " + keys(quit) + " quit  " + keys(external_editor) +
         " $EDITOR  " + keys(add_step) + "/" + keys(remove_step) + " step  " + keys(add_participant) + "/" +
         keys(remove_participant) + " player  " + keys(add_transition) + " transition  " + keys(renumber) +
         " renumber  " + keys(mirror) + " mirror  " + keys(focus_inspector) + " " + keys(focus_problems) + " " +
         keys(focus_text) + " panes";
}

}  // namespace setplay::tui
