// The fields of the four structural nodes (setplay, step, transition, directive), each
// written once: the keyword the text writes, the key the JSON form keeps and how the
// parser's messages name it. The parser derives the fields it accepts from these rows,
// the printer writes their keywords and the JSON encoder and decoder their keys, as the
// argument rows of vocabulary.hpp serve actions and conditions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace setplay::structure {

enum class Node : std::uint8_t { setplay, step, transition, directive };

// Below 32, so that a node's fields make one bit mask in the parser.
enum class Field : std::uint8_t {
  setplay_name, setplay_id, setplay_invertible, setplay_version, setplay_comment,
  setplay_parameters, setplay_players, setplay_abort, setplay_steps,
  step_id, step_wait, step_abort, step_participants, step_condition, step_lead, step_transitions,
  transition_id, transition_condition, transition_directives,
  directive_players, directive_actions,
  setplay_invertable,  // SPlanner 1.0's spelling: a field of its own, so that the parser warns (W104)
};
inline constexpr std::size_t kFieldCount = 22;

struct FieldInfo {
  Field field;
  Node node;
  std::string_view keyword;   // `:keyword` without the colon
  std::string_view json_key;  // empty: read from text only, never written
  std::string_view what;      // in the parser's messages: "after the wait time"
};

// One row per field, in the enum's order, then the thesis BNF's spellings of two fields:
// the parser reads those too, the printer and the JSON form never write them.
inline constexpr std::array<FieldInfo, kFieldCount + 2> kFields = {{
    {Field::setplay_name, Node::setplay, "name", "name", "the setplay name"},
    {Field::setplay_id, Node::setplay, "id", "id", "the setplay id"},
    {Field::setplay_invertible, Node::setplay, "invertible", "invertible", "`:invertible`"},
    {Field::setplay_version, Node::setplay, "version", "version", "the version"},
    {Field::setplay_comment, Node::setplay, "comment", "comment", "the comment"},
    {Field::setplay_parameters, Node::setplay, "parameters", "parameters", "the parameters"},
    {Field::setplay_players, Node::setplay, "players", "players", "the players"},
    {Field::setplay_abort, Node::setplay, "abortCond", "abortCond", "the abort condition"},
    {Field::setplay_steps, Node::setplay, "steps", "steps", "the steps"},
    {Field::step_id, Node::step, "id", "id", "the step id"},
    {Field::step_wait, Node::step, "waitTime", "waitTime", "the wait time"},
    {Field::step_abort, Node::step, "abortTime", "abortTime", "the abort time"},
    {Field::step_participants, Node::step, "participants", "participants", "the participants"},
    {Field::step_condition, Node::step, "condition", "condition", "the step condition"},
    {Field::step_lead, Node::step, "leadPlayer", "leadPlayer", "the lead player"},
    {Field::step_transitions, Node::step, "transitions", "transitions", "the transitions"},
    {Field::transition_id, Node::transition, "id", "nextStep", "the next step id"},
    {Field::transition_condition, Node::transition, "condition", "condition", "the condition"},
    {Field::transition_directives, Node::transition, "directives", "directives", "the directives"},
    {Field::directive_players, Node::directive, "players", "players", "the players"},
    {Field::directive_actions, Node::directive, "actions", "actions", "the actions"},
    {Field::setplay_invertable, Node::setplay, "invertable", "", "`:invertable`"},
    {Field::step_id, Node::step, "order", "", "the step id"},
    {Field::transition_id, Node::transition, "nextStepNumber", "", "the next step id"},
}};
static_assert([] {
  for (std::size_t i = 0; i < kFieldCount; ++i)
    if (static_cast<std::size_t>(kFields[i].field) != i) return false;
  return kFieldCount < 32;
}());

constexpr const FieldInfo& field_info(Field field) { return kFields[static_cast<std::size_t>(field)]; }
constexpr std::string_view keyword(Field field) { return field_info(field).keyword; }
constexpr std::string_view json_key(Field field) { return field_info(field).json_key; }

// How many rows, aliases included, a node's fields have.
constexpr std::size_t row_count(Node node) {
  std::size_t n = 0;
  for (const FieldInfo& row : kFields) n += row.node == node;
  return n;
}

}  // namespace setplay::structure
