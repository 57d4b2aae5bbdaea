// Strategy-side edits (setplay/strategy_edit/strategy_edit.hpp). The text is decoded by
// team's strict decoder first, so the span reader only ever walks valid JSON; the new
// text is decoded again (its errors name the field) and read back, value by value.
#include "setplay/team/strategy_edit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "setplay/support/json_pointer.hpp"
#include "setplay/support/json_spans.hpp"
#include "setplay/support/number_text.hpp"
#include "setplay/team/strategy.hpp"

namespace setplay::team {

namespace {

// `value` written as the number it replaces is: as many decimals as it had, at least
// (-6.0 dragged to -5 is written -5.0, not -5), more only when the value needs them.
std::string styled_number(double value, std::string_view old) {
  std::string shortest = print_number(value);
  const auto dot = old.find('.');
  if (dot == std::string_view::npos || old.find_first_of("eE") != std::string_view::npos) return shortest;
  const std::size_t decimals = old.size() - dot - 1;
  const auto own_dot = shortest.find('.');
  const std::size_t has = own_dot == std::string::npos ? 0 : shortest.size() - own_dot - 1;
  if (has >= decimals) return shortest;
  if (own_dot == std::string::npos) shortest += '.';
  return shortest + std::string(decimals - has, '0');
}


using json_spans::Node;
using json_spans::Splice;

std::optional<double> number_at(std::string_view text, const Node& node) {
  if (node.kind != '0') return std::nullopt;
  double value = 0;
  const char* first = text.data() + node.span.begin;
  const char* last = text.data() + node.span.end;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last) return std::nullopt;
  return value;
}

// What one edit changes: the splices, and the values the new text must read back.
struct Plan {
  std::vector<Splice> splices;
  struct Expectation {
    std::vector<std::string> path;  // member names and element indices, from the root
    std::string raw;                // the text the value must be
  };
  std::vector<Expectation> expected;
};

class Planner {
 public:
  Planner(std::string_view text, const Node& root) : text_(text), root_(root) {}

  const Node* formation(const std::string& name, Failure& refusal) const {
    const Node* formations = root_.member("formations");
    const Node* f = formations != nullptr ? formations->member(name) : nullptr;
    if (f == nullptr || f->kind != '{') {
      refusal = {"no formation named \"" + name + "\"", "/formations/" + pointer_token(name)};
      return nullptr;
    }
    return f;
  }

  const Node* positioning(const PositioningAddress& at, Failure& refusal) const {
    const Node* f = formation(at.formation, refusal);
    if (f == nullptr) return nullptr;
    const Node* list = f->member("positionings");
    const std::string where = "/formations/" + pointer_token(at.formation) + "/positionings";
    if (list == nullptr || list->kind != '[' || at.positioning >= list->elements.size()) {
      const std::size_t count = list != nullptr ? list->elements.size() : 0;
      refusal = {"positioning " + std::to_string(at.positioning) + " does not exist (the formation has " +
                     std::to_string(count) + ")",
                 where + "/" + std::to_string(at.positioning)};
      return nullptr;
    }
    return &list->elements[at.positioning];
  }

  // Sets the number at `node` (a pair's element `index`) to `value`, unless it reads so.
  bool set_number(const Node& pair, std::size_t index, double value, std::vector<std::string> path,
                  Plan& plan, Failure& refusal) const {
    if (pair.kind != '[' || pair.elements.size() != 2) {
      refusal = {"is not a pair of numbers", pointer(path)};
      return false;
    }
    const Node& node = pair.elements[index];
    path.push_back(std::to_string(index));
    const std::optional<double> old = number_at(text_, node);
    if (!old) {
      refusal = {"is not a number", pointer(path)};
      return false;
    }
    const std::string raw = styled_number(value, text_.substr(node.span.begin, node.span.end - node.span.begin));
    if (*old != value) plan.splices.push_back({node.span.begin, node.span.end, raw});
    plan.expected.push_back({std::move(path), *old != value ? raw : std::string(text_.substr(node.span.begin, node.span.end - node.span.begin))});
    return true;
  }

  static std::string pointer(const std::vector<std::string>& path) {
    std::string out;
    for (const auto& token : path) {
      out += '/';
      out += pointer_token(token);
    }
    return out;
  }

 private:
  std::string_view text_;
  const Node& root_;
};

std::vector<std::string> positioning_path(const PositioningAddress& at, std::string_view field) {
  return {"formations", at.formation, "positionings", std::to_string(at.positioning), std::string(field)};
}

using Planned = std::variant<Plan, Failure>;

Planned plan_pair(const Planner& planner, const PositioningAddress& at, const char* field, double x, double y) {
  Failure refusal;
  const Node* p = planner.positioning(at, refusal);
  if (p == nullptr) return refusal;
  const Node* pair = p->member(field);
  const auto path = positioning_path(at, field);
  if (pair == nullptr) return Failure{"is missing", Planner::pointer(path)};
  Plan plan;
  if (!planner.set_number(*pair, 0, x, path, plan, refusal) || !planner.set_number(*pair, 1, y, path, plan, refusal))
    return refusal;
  return plan;
}

Planned plan(std::string_view, const Planner& planner, const SetHome& c) {
  return plan_pair(planner, c.at, "home", c.x, c.y);
}

Planned plan(std::string_view, const Planner& planner, const SetAttraction& c) {
  return plan_pair(planner, c.at, "attraction", c.x, c.y);
}

Planned plan(std::string_view, const Planner& planner, const SetRegionCorner& c) {
  Failure refusal;
  const Node* p = planner.positioning(c.at, refusal);
  if (p == nullptr) return refusal;
  const Node* region = p->member("region");
  auto path = positioning_path(c.at, "region");
  if (region == nullptr || region->kind != '{') return Failure{"is not an object", Planner::pointer(path)};
  Plan plan;
  const char* x_bound = c.corner_x == Bound::min ? "min" : "max";
  const char* y_bound = c.corner_y == Bound::min ? "min" : "max";
  const Node* nx = region->member(x_bound);
  const Node* ny = region->member(y_bound);
  auto x_path = path, y_path = path;
  x_path.emplace_back(x_bound);
  y_path.emplace_back(y_bound);
  if (nx == nullptr) return Failure{"is missing", Planner::pointer(x_path)};
  if (ny == nullptr) return Failure{"is missing", Planner::pointer(y_path)};
  if (!planner.set_number(*nx, 0, c.x, x_path, plan, refusal) || !planner.set_number(*ny, 1, c.y, y_path, plan, refusal))
    return refusal;
  return plan;
}

Planned plan(std::string_view text, const Planner& planner, const MovePriority& c) {
  Failure refusal;
  const Node* f = planner.formation(c.formation, refusal);
  if (f == nullptr) return refusal;
  const Node* list = f->member("priority");
  const std::vector<std::string> path{"formations", c.formation, "priority"};
  if (list == nullptr || list->kind != '[') return Failure{"is not a list", Planner::pointer(path)};
  const std::size_t n = list->elements.size();
  if (c.from >= n || c.to >= n)
    return Failure{"priority index " + std::to_string(c.from >= n ? c.from : c.to) + " does not exist (the list has " +
                       std::to_string(n) + ")",
                   Planner::pointer(path)};
  // The entries' texts in their new order; each slot whose entry changed is rewritten.
  std::vector<std::string> entries;
  for (const Node& e : list->elements) entries.emplace_back(text.substr(e.span.begin, e.span.end - e.span.begin));
  std::vector<std::string> reordered = entries;
  std::string moved = reordered[c.from];
  reordered.erase(reordered.begin() + c.from);
  reordered.insert(reordered.begin() + c.to, std::move(moved));
  Plan plan;
  for (std::size_t i = 0; i < n; ++i) {
    auto entry_path = path;
    entry_path.push_back(std::to_string(i));
    if (reordered[i] != entries[i]) plan.splices.push_back({list->elements[i].span.begin, list->elements[i].span.end, reordered[i]});
    plan.expected.push_back({std::move(entry_path), reordered[i]});
  }
  return plan;
}

// The value at `path` in the tree, or null.
const Node* find(const Node& root, const std::vector<std::string>& path) {
  const Node* at = &root;
  for (const std::string& token : path) {
    if (at->kind == '{') {
      at = at->member(token);
    } else if (at->kind == '[') {
      std::size_t index = 0;
      const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), index);
      if (error != std::errc() || end != token.data() + token.size() || index >= at->elements.size()) return nullptr;
      at = &at->elements[index];
    } else {
      return nullptr;
    }
    if (at == nullptr) return nullptr;
  }
  return at;
}

Failure refused(std::string message, std::string where = {}) { return Failure{std::move(message), std::move(where)}; }

bool finite_values(const StrategyCommand& command) {
  return std::visit(
      [](const auto& c) {
        if constexpr (requires { c.x; }) return std::isfinite(c.x) && std::isfinite(c.y);
        else return true;
      },
      command);
}

}  // namespace

FormationGrid formation_grid(double field_length) {
  return {field_length < 50 ? 0.1 : 0.5, 0.05};
}

double snap_to_grid(double value, double step, double lo, double hi) {
  // The second rounding keeps 0.30000000000000004 out of the file (the browser: toFixed(2)).
  return std::clamp(std::round(std::round(value / step) * step * 100) / 100, lo, hi);
}

std::string_view strategy_command_name(const StrategyCommand& command) {
  static constexpr std::string_view names[] = {"setHome", "setRegionCorner", "setAttraction", "movePriority"};
  return names[command.index()];
}

Result<StrategyEdit> apply_strategy_edit(std::string_view json_text, const StrategyCommand& command) {
  if (json_text.size() > 0xFFFFFFF0u) return refused("the strategy is too large to edit");
  if (const auto before = team::decode_strategy(json_text); !before)
    return refused("the strategy does not decode: " + before.error().message, before.error().where);
  if (!finite_values(command)) return refused("x and y must be finite numbers");
  const std::optional<Node> root = json_spans::scan(json_text);
  if (!root || root->kind != '{') return refused("the strategy is not a JSON object");

  const Planner planner(json_text, *root);
  Planned planned = std::visit([&](const auto& c) { return plan(json_text, planner, c); }, command);
  if (auto* refusal = std::get_if<Failure>(&planned)) return std::move(*refusal);
  Plan& p = std::get<Plan>(planned);

  StrategyEdit result;
  result.patch = text_patch::merge(json_text, std::move(p.splices));
  const std::string after = text_patch::apply_patch(json_text, result.patch);
  // The new text must decode (an attraction above 1, a region turned inside out are refused
  // here, at their field) and hold exactly the values the command set. The callers name
  // the command; the Failure says what and where.
  if (const auto decoded = team::decode_strategy(after); !decoded) return decoded.error();
  const std::optional<Node> new_root = json_spans::scan(after);
  for (const auto& e : p.expected) {
    const Node* node = new_root ? find(*new_root, e.path) : nullptr;
    if (node == nullptr || after.substr(node->span.begin, node->span.end - node->span.begin) != e.raw)
      return refused("the edited strategy does not read back as intended", Planner::pointer(e.path));
  }
  result.undo = text_patch::inverse(json_text, result.patch);
  return result;
}

}  // namespace setplay::team
