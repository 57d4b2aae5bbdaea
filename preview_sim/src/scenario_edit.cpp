// Scenario-side edits (preview_sim/scenario_edit.hpp): the ball and the opponents of a
// scenario's JSON text, changed by patching only their numbers. The text is first
// decoded by parse_scenario (strict, bounded), so the scanner below only ever reads
// valid JSON; the result is decoded again and must be the scenario the command describes.
#include "preview_sim/scenario_edit.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "setplay/setplay.hpp"

namespace setplay::preview {

namespace {

// ------------------------------------------------------------------ a JSON tree with spans
struct Span {
  std::uint32_t begin = 0, end = 0;
};

struct JsonNode {
  char kind = 0;  // '{' object, '[' array, '"' string, '0' number, 'l' literal
  Span span;
  std::vector<std::pair<std::string, JsonNode>> members;  // raw key text, value
  std::vector<JsonNode> elements;

  const JsonNode* member(std::string_view key) const {
    for (const auto& [name, value] : members)
      if (name == key) return &value;
    return nullptr;
  }
};

// Reads text that parse_scenario accepted; depth is bounded like the JSON decoder's.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  bool value(JsonNode& out, int depth = 0) {
    if (depth > 600) return false;
    blanks();
    if (at_ >= text_.size()) return false;
    out.span.begin = offset();
    const char c = text_[at_];
    if (c == '{') {
      out.kind = '{';
      ++at_;
      blanks();
      if (peek('}')) return close(out);
      for (;;) {
        blanks();
        std::string key;
        if (!string(key)) return false;
        blanks();
        if (!peek(':')) return false;
        ++at_;
        JsonNode member;
        if (!value(member, depth + 1)) return false;
        out.members.emplace_back(std::move(key), std::move(member));
        blanks();
        if (peek(',')) { ++at_; continue; }
        if (peek('}')) return close(out);
        return false;
      }
    }
    if (c == '[') {
      out.kind = '[';
      ++at_;
      blanks();
      if (peek(']')) return close(out);
      for (;;) {
        JsonNode element;
        if (!value(element, depth + 1)) return false;
        out.elements.push_back(std::move(element));
        blanks();
        if (peek(',')) { ++at_; continue; }
        if (peek(']')) return close(out);
        return false;
      }
    }
    if (c == '"') {
      out.kind = '"';
      std::string ignored;
      if (!string(ignored)) return false;
      out.span.end = offset();
      return true;
    }
    out.kind = (c == '-' || (c >= '0' && c <= '9')) ? '0' : 'l';
    while (at_ < text_.size() && std::string_view(",}] \t\r\n").find(text_[at_]) == std::string_view::npos) ++at_;
    out.span.end = offset();
    return out.span.end > out.span.begin;
  }

 private:
  std::uint32_t offset() const { return static_cast<std::uint32_t>(at_); }
  bool peek(char c) const { return at_ < text_.size() && text_[at_] == c; }
  void blanks() {
    while (at_ < text_.size() && std::string_view(" \t\r\n").find(text_[at_]) != std::string_view::npos) ++at_;
  }
  bool close(JsonNode& out) {
    ++at_;
    out.span.end = offset();
    return true;
  }
  // The raw text between the quotes (escapes kept as written).
  bool string(std::string& raw) {
    if (!peek('"')) return false;
    const std::size_t start = ++at_;
    while (at_ < text_.size() && text_[at_] != '"') at_ += text_[at_] == '\\' ? 2 : 1;
    if (at_ >= text_.size()) return false;
    raw.assign(text_.substr(start, at_ - start));
    ++at_;
    return true;
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

// ------------------------------------------------------------------------ building patches
struct Splice {
  std::uint32_t begin = 0, end = 0;
  std::string text;
};

struct Failure {
  std::string message;
};
using Planned = std::variant<std::vector<Splice>, Failure>;

std::string number_text(double v) { return print_number(v); }

std::string point_text(double x, double y) {
  return "{\"x\": " + number_text(x) + ", \"y\": " + number_text(y) + "}";
}

// The blanks a member or element of `container` starts with (its indentation), so that
// an inserted one lines up with its siblings; a single space when it has none.
std::string leading_blanks(std::string_view text, const JsonNode& container) {
  Span first{container.span.end, container.span.end};
  if (!container.members.empty()) first = container.members.front().second.span;
  if (!container.elements.empty()) first = container.elements.front().span;
  // For an object the member's key precedes its value: step back over `"key": `.
  std::uint32_t at = first.begin;
  if (!container.members.empty()) {
    while (at > container.span.begin && text[at - 1] != ',' && text[at - 1] != '{') --at;
    std::uint32_t end = at;
    while (end < first.begin && std::string_view(" \t\r\n").find(text[end]) != std::string_view::npos) ++end;
    return end > at ? std::string(text.substr(at, end - at)) : std::string(" ");
  }
  std::uint32_t begin = at;
  while (begin > container.span.begin + 1 && std::string_view(" \t\r\n").find(text[begin - 1]) != std::string_view::npos) --begin;
  const std::string blanks(text.substr(begin, at - begin));
  return blanks.empty() ? " " : blanks;
}

// Appends `item` (a member `"key": value` of an object, or an element of an array).
Splice append_item(std::string_view text, const JsonNode& container, const std::string& item) {
  const bool empty = container.members.empty() && container.elements.empty();
  const std::uint32_t close = container.span.end - 1;  // the `}` or `]`
  if (empty) return {container.span.begin + 1, close, item};
  const std::uint32_t last_end =
      container.members.empty() ? container.elements.back().span.end : container.members.back().second.span.end;
  std::string inserted = ",";
  inserted += leading_blanks(text, container);
  inserted += item;
  return {last_end, last_end, std::move(inserted)};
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

edit::Patch merge(std::string_view text, std::vector<Splice> splices) {
  std::sort(splices.begin(), splices.end(), [](const Splice& a, const Splice& b) { return a.begin < b.begin; });
  edit::Patch patch;
  if (splices.empty()) return patch;
  patch.begin = splices.front().begin;
  std::uint32_t at = patch.begin;
  for (const Splice& s : splices) {
    patch.replacement.append(text.substr(at, s.begin - at));
    patch.replacement += s.text;
    at = s.end;
  }
  patch.end = at;
  return patch;
}

ScenarioEditResult failed(std::string message) {
  ScenarioEditResult result;
  result.error = std::move(message);
  return result;
}

}  // namespace

std::string_view scenario_command_name(const ScenarioCommand& command) {
  static constexpr std::string_view names[] = {"moveBall", "moveOpponent", "addOpponent", "removeOpponent"};
  return names[command.index()];
}

std::string empty_scenario_text(std::string_view profile) {
  return "{\n  \"profile\": \"" + std::string(profile) + "\"\n}\n";
}

ScenarioEditResult apply_scenario_edit(std::string_view json_text, const ScenarioCommand& command) {
  if (json_text.size() > 0xFFFFFFF0u) return failed("the scenario is too large to edit");
  Scenario before;
  std::string error;
  if (!parse_scenario(json_text, before, error)) return failed("the scenario does not decode: " + error);
  const bool finite = std::visit(
      [](const auto& c) {
        if constexpr (requires { c.x; }) return std::isfinite(c.x) && std::isfinite(c.y);
        else return true;
      },
      command);
  if (!finite) return failed("x and y must be finite numbers");

  JsonNode root;
  if (!Scanner(json_text).value(root) || root.kind != '{') return failed("the scenario is not a JSON object");
  Planned planned = std::visit([&](const auto& c) { return plan(json_text, root, before, c); }, command);
  if (auto* failure = std::get_if<Failure>(&planned)) return failed(std::move(failure->message));

  ScenarioEditResult result;
  result.patch = merge(json_text, std::move(std::get<std::vector<Splice>>(planned)));
  const std::string after = edit::apply_patch(json_text, result.patch);
  if (!parse_scenario(after, result.scenario, error))
    return failed(std::string(scenario_command_name(command)) + ": " + error);
  // The new text must be exactly the scenario the command describes.
  if (scenario_to_json(result.scenario) != scenario_to_json(expected(before, command)))
    return failed(std::string(scenario_command_name(command)) + ": the edited scenario does not read back as intended");
  result.undo = edit::inverse(json_text, result.patch);
  result.ok = true;
  return result;
}

}  // namespace setplay::preview
