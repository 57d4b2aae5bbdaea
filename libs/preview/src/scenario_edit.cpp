// Scenario-side edits (setplay/preview/scenario_edit.hpp): the ball and the opponents of a
// scenario's JSON text, changed by patching only their numbers. The text is first
// decoded by parse_scenario (strict, bounded), so the span reader (setplay/support/json_spans.hpp) only ever reads
// valid JSON; the result is decoded again and must be the scenario the command describes.
#include "setplay/preview/scenario_edit.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "setplay/support/json_spans.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::preview {

namespace {

using JsonNode = json_spans::Node;
using json_spans::Splice;
using json_spans::append_item;

using Planned = std::variant<std::vector<Splice>, Failure>;

std::string number_text(double v) { return print_number(v); }

std::string point_text(double x, double y) {
  return "{\"x\": " + number_text(x) + ", \"y\": " + number_text(y) + "}";
}

// The number at `node` set to `value`, unless it already reads as that value.
void set_number(const JsonNode& node, double old_value, double value, std::vector<Splice>& out) {
  if (old_value == value) return;
  out.push_back({node.span.begin, node.span.end, number_text(value)});
}

// A point value (`{"x": X, "y": Y}` or `[X, Y]`) moved to (x, y).
Planned move_point(const JsonNode& point, Vec2 old, double x, double y, const char* what) {
  const JsonNode* nx = point.kind == '{' ? point.member("x") : point.elements.size() == 2 ? &point.elements[0] : nullptr;
  const JsonNode* ny = point.kind == '{' ? point.member("y") : point.elements.size() == 2 ? &point.elements[1] : nullptr;
  if (nx == nullptr || ny == nullptr || nx->kind != '0' || ny->kind != '0')
    return Failure{std::string(what) + " is not a point of two numbers"};
  std::vector<Splice> out;
  set_number(*nx, old.x, x, out);
  set_number(*ny, old.y, y, out);
  return out;
}

Planned plan(std::string_view text, const JsonNode& root, const Scenario& before, const MoveScenarioBall& c) {
  if (const JsonNode* ball = root.member("ball")) return move_point(*ball, before.ball, c.x, c.y, "ball");
  return std::vector<Splice>{append_item(text, root, "\"ball\": " + point_text(c.x, c.y))};
}

Planned plan(std::string_view, const JsonNode& root, const Scenario& before, const MoveScenarioOpponent& c) {
  const JsonNode* list = root.member("opponents");
  if (list == nullptr || list->kind != '[' || c.index >= list->elements.size() || c.index >= before.opponents.size())
    return Failure{"opponent " + std::to_string(c.index) + " does not exist (the scenario has " +
                   std::to_string(before.opponents.size()) + ")"};
  const ScenarioOpponent& o = before.opponents[c.index];
  const JsonNode& element = list->elements[c.index];
  const JsonNode* nx = element.member("x");
  const JsonNode* ny = element.member("y");
  if (nx == nullptr || ny == nullptr) return Failure{"opponents[" + std::to_string(c.index) + "] has no x and y"};
  std::vector<Splice> out;
  set_number(*nx, o.x, c.x, out);
  set_number(*ny, o.y, c.y, out);
  return out;
}

Planned plan(std::string_view text, const JsonNode& root, const Scenario& before, const AddScenarioOpponent& c) {
  std::uint32_t number = 1;
  for (const ScenarioOpponent& o : before.opponents) number = std::max(number, o.number + 1);
  const std::string element = "{\"number\": " + std::to_string(number) + ", \"x\": " + number_text(c.x) +
                              ", \"y\": " + number_text(c.y) + ", \"behaviour\": \"" +
                              std::string(behaviour_name(c.behaviour)) + "\"}";
  const JsonNode* list = root.member("opponents");
  if (list == nullptr) return std::vector<Splice>{append_item(text, root, "\"opponents\": [" + element + "]")};
  if (list->kind != '[') return Failure{"opponents is not a list"};
  return std::vector<Splice>{append_item(text, *list, element)};
}

Planned plan(std::string_view, const JsonNode& root, const Scenario& before, const RemoveScenarioOpponent& c) {
  const JsonNode* list = root.member("opponents");
  if (list == nullptr || list->kind != '[' || c.index >= list->elements.size())
    return Failure{"opponent " + std::to_string(c.index) + " does not exist (the scenario has " +
                   std::to_string(before.opponents.size()) + ")"};
  const auto& elements = list->elements;
  if (elements.size() == 1) return std::vector<Splice>{{list->span.begin + 1, list->span.end - 1, ""}};
  // The element and the separator after it; the last one takes the separator before it.
  if (c.index + 1 < elements.size())
    return std::vector<Splice>{{elements[c.index].span.begin, elements[c.index + 1].span.begin, ""}};
  return std::vector<Splice>{{elements[c.index - 1].span.end, elements[c.index].span.end, ""}};
}

// What the command should make of the scenario, to check the new text against.
Scenario expected(Scenario s, const ScenarioCommand& command) {
  std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, MoveScenarioBall>) {
          s.ball = {c.x, c.y};
        } else if constexpr (std::is_same_v<C, MoveScenarioOpponent>) {
          s.opponents[c.index].x = c.x;
          s.opponents[c.index].y = c.y;
        } else if constexpr (std::is_same_v<C, AddScenarioOpponent>) {
          std::uint32_t number = 1;
          for (const ScenarioOpponent& o : s.opponents) number = std::max(number, o.number + 1);
          s.opponents.push_back({number, c.x, c.y, c.behaviour});
        } else {
          s.opponents.erase(s.opponents.begin() + c.index);
        }
      },
      command);
  return s;
}

Failure failed(std::string message) { return Failure{std::move(message), {}}; }

}  // namespace

std::string_view scenario_command_name(const ScenarioCommand& command) {
  static constexpr std::string_view names[] = {"moveBall", "moveOpponent", "addOpponent", "removeOpponent"};
  return names[command.index()];
}

std::string empty_scenario_text(std::string_view profile) {
  return "{\n  \"profile\": \"" + std::string(profile) + "\"\n}\n";
}

Result<ScenarioEdit> apply_scenario_edit(std::string_view json_text, const ScenarioCommand& command) {
  if (json_text.size() > 0xFFFFFFF0u) return failed("the scenario is too large to edit");
  const Result<Scenario> decoded = parse_scenario(json_text);
  if (!decoded) return failed("the scenario does not decode: " + describe(decoded.error()));
  const Scenario& before = *decoded;
  const bool finite = std::visit(
      [](const auto& c) {
        if constexpr (requires { c.x; }) return std::isfinite(c.x) && std::isfinite(c.y);
        else return true;
      },
      command);
  if (!finite) return failed("x and y must be finite numbers");

  const std::optional<JsonNode> scanned = json_spans::scan(json_text);
  if (!scanned || scanned->kind != '{') return failed("the scenario is not a JSON object");
  const JsonNode& root = *scanned;
  Planned planned = std::visit([&](const auto& c) { return plan(json_text, root, before, c); }, command);
  if (auto* failure = std::get_if<Failure>(&planned)) return std::move(*failure);

  ScenarioEdit result;
  result.patch = text_patch::merge(json_text, std::move(std::get<std::vector<Splice>>(planned)));
  const std::string after = edit::apply_patch(json_text, result.patch);
  Result<Scenario> edited = parse_scenario(after);
  if (!edited) return failed(std::string(scenario_command_name(command)) + ": " + describe(edited.error()));
  result.scenario = std::move(edited).value();
  // The new text must be exactly the scenario the command describes.
  if (scenario_to_json(result.scenario) != scenario_to_json(expected(before, command)))
    return failed(std::string(scenario_command_name(command)) + ": the edited scenario does not read back as intended");
  result.undo = edit::inverse(json_text, result.patch);
  return result;
}

}  // namespace setplay::preview
