// POST /api/edit and POST /api/template: core's edit engine over JSON (docs/api.md).
// The command's JSON is decoded strictly here; the engine itself knows no JSON.
#include "edit_api.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "api_error.hpp"
#include "geometry_api.hpp"
#include "language_api.hpp"
#include "patch_json.hpp"
#include "setplay/core/edit.hpp"
#include "setplay/core/json.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

// One command object: its fields are read through this, and any left unread is an error.
class CommandReader {
 public:
  explicit CommandReader(const json& object) : object_(object) {}

  const json* find(const char* field) {
    read_.push_back(field);
    auto it = object_.find(field);
    return it == object_.end() || it->is_null() ? nullptr : &*it;
  }
  const json& require(const char* field) {
    const json* v = find(field);
    if (v == nullptr) throw error(field, "is missing");
    return *v;
  }
  std::uint32_t index(const char* field) {
    const json& v = require(field);
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
      throw error(field, "must be an unsigned integer");
    return v.get<std::uint32_t>();
  }
  std::optional<std::uint32_t> optional_index(const char* field) {
    if (find(field) == nullptr) return std::nullopt;
    return index(field);
  }
  double number(const char* field) {
    const json& v = require(field);
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw error(field, "must be a finite number");
    return v.get<double>();
  }
  std::optional<double> optional_number(const char* field) {
    if (find(field) == nullptr) return std::nullopt;
    return number(field);
  }
  bool optional_bool(const char* field) {
    const json* v = find(field);
    if (v == nullptr) return false;
    if (!v->is_boolean()) throw error(field, "must be true or false");
    return v->get<bool>();
  }
  std::string string(const char* field) {
    const json& v = require(field);
    if (!v.is_string()) throw error(field, "must be a string");
    return v.get<std::string>();
  }
  std::string choice(const char* field, std::initializer_list<const char*> names) {
    const std::string value = string(field);
    std::string known;
    for (const char* n : names) {
      if (value == n) return value;
      known += known.empty() ? n : std::string(", ") + n;
    }
    throw error(field, "must be one of " + known);
  }
  template <class Rows, class Name>
  std::string choice_of(const char* field, const Rows& rows, Name&& name_of) {
    const std::string value = string(field);
    std::string known;
    for (const auto& row : rows) {
      const std::string name(name_of(row));
      if (value == name) return value;
      known += known.empty() ? name : ", " + name;
    }
    throw error(field, "must be one of " + known);
  }
  template <class Node>
  Node node(const char* field) {
    Result<Node> decoded = from_json<Node>(require(field));
    if (!decoded) throw ApiError(400, decoded.error(), std::string("/command/") + field, std::string("command.") + field);
    return std::move(decoded).value();
  }
  template <class Node>
  edit::Source<Node> source(const char* field) {
    if (require(field).is_string()) return string(field);
    return node<Node>(field);
  }

  // Refuses the fields no command reads: a typo must not be a silent no-op.
  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (it.key() == "type") continue;
      if (std::find(read_.begin(), read_.end(), it.key()) == read_.end())
        throw ApiError(400, "command." + it.key() + ": unknown field for a " +
                                object_.at("type").get<std::string>() + " command",
                       {{"path", "/command/" + it.key()}});
    }
  }

 private:
  static ApiError error(const char* field, const std::string& what) {
    return ApiError(400, std::string("command.") + field + " " + what,
                    {{"path", std::string("/command/") + field}});
  }

  const json& object_;
  std::vector<std::string> read_;
};

TransitionKind transition_kind(CommandReader& r) {
  const std::string kind = r.choice("to", {"nextStep", "finish", "abort"});
  return kind == "nextStep" ? TransitionKind::next_step
         : kind == "finish" ? TransitionKind::finish
                            : TransitionKind::abort;
}

edit::ParticipantAddress participant_address(CommandReader& r) {
  return {r.index("setplay"), r.index("step"), r.index("participant")};
}
edit::StepAddress step_address(CommandReader& r) { return {r.index("setplay"), r.index("step")}; }
edit::TransitionAddress transition_address(CommandReader& r) {
  return {r.index("setplay"), r.index("step"), r.index("transition")};
}

edit::Command read_command(CommandReader& r, const std::string& type) {
  if (type == "moveParticipant") {
    auto at = participant_address(r);
    return edit::MoveParticipant{at, r.number("x"), r.number("y")};
  }
  if (type == "translateParticipant") {
    auto at = participant_address(r);
    return edit::TranslateParticipant{at, r.number("dx"), r.number("dy")};
  }
  if (type == "nudgeParticipant") {
    auto at = participant_address(r);
    const std::string direction = r.choice("direction", {"left", "right", "up", "down"});
    const std::string size = r.choice_of("size", edit::kNudgeSizes, [](const auto& row) { return row.name; });
    edit::NudgeParticipant c{at, {}, {}};
    c.direction = direction == "left"    ? edit::Direction::left
                  : direction == "right" ? edit::Direction::right
                  : direction == "up"    ? edit::Direction::up
                                         : edit::Direction::down;
    for (const auto& row : edit::kNudgeSizes)
      if (row.name == size) c.size = row.size;
    return c;
  }
  if (type == "moveRegionHandle") {
    edit::MoveRegionHandle c;
    c.setplay = r.index("setplay");
    c.region_offset = r.index("region");
    const std::string handle = r.choice(
        "handle", {"point", "center", "radiusSmall", "radiusLarge", "angleBegin", "angleEnd", "body"});
    using H = edit::RegionHandle;
    c.handle = handle == "point"         ? H::point
               : handle == "center"      ? H::center
               : handle == "radiusSmall" ? H::radius_small
               : handle == "radiusLarge" ? H::radius_large
               : handle == "angleBegin"  ? H::angle_begin
               : handle == "angleEnd"    ? H::angle_end
                                         : H::body;
    c.index = r.optional_index("index").value_or(0);
    c.x = r.number("x");
    c.y = r.number("y");
    return c;
  }
  if (type == "setStepNumber") {
    auto at = step_address(r);
    const std::string field = r.choice("field", {"id", "waitTime", "abortTime"});
    const auto f = field == "id" ? edit::StepField::id
                   : field == "waitTime" ? edit::StepField::wait_time
                                         : edit::StepField::abort_time;
    return edit::SetStepNumber{at, f, r.index("value")};
  }
  if (type == "setLeadPlayer") {
    edit::SetLeadPlayer c{step_address(r), std::nullopt};
    if (r.find("player") != nullptr) c.player = r.node<PlayerRef>("player");
    return c;
  }
  if (type == "addStep") {
    edit::AddStep c{r.index("setplay"), r.optional_index("copyFrom")};
    return c;
  }
  if (type == "removeStep") return edit::RemoveStep{step_address(r)};
  if (type == "renumberSteps") return edit::RenumberSteps{r.index("setplay")};
  if (type == "addParticipant") {
    edit::AddParticipant c{step_address(r), r.node<PlayerRef>("player"), std::nullopt, std::nullopt};
    c.x = r.optional_number("x");
    c.y = r.optional_number("y");
    return c;
  }
  if (type == "removeParticipant") return edit::RemoveParticipant{participant_address(r)};
  if (type == "addTransition") {
    auto at = step_address(r);
    const TransitionKind kind = transition_kind(r);
    return edit::AddTransition{at, kind, r.optional_index("nextStep").value_or(0)};
  }
  if (type == "removeTransition") return edit::RemoveTransition{transition_address(r)};
  if (type == "moveTransition") {
    auto at = transition_address(r);
    return edit::MoveTransition{at, r.index("position")};
  }
  if (type == "setTransitionTarget") {
    auto at = transition_address(r);
    const TransitionKind kind = transition_kind(r);
    return edit::SetTransitionTarget{at, kind, r.optional_index("nextStep").value_or(0)};
  }
  if (type == "setCondition") {
    edit::SetCondition c;
    const std::string place = r.choice("place", {"step", "transition", "abort"});
    c.place = place == "step" ? edit::ConditionPlace::step
              : place == "transition" ? edit::ConditionPlace::transition
                                      : edit::ConditionPlace::abort;
    c.at.setplay = r.index("setplay");
    if (c.place != edit::ConditionPlace::abort) c.at.step = r.index("step");
    if (c.place == edit::ConditionPlace::transition) c.at.transition = r.index("transition");
    if (r.find("condition") != nullptr) c.condition = r.source<Condition>("condition");
    return c;
  }
  if (type == "setDirective") {
    auto at = transition_address(r);
    const std::uint32_t directive = r.index("directive");
    return edit::SetDirective{at, directive, r.source<Directive>("value")};
  }
  if (type == "removeDirective") {
    auto at = transition_address(r);
    return edit::RemoveDirective{at, r.index("directive")};
  }
  if (type == "addAction") {
    auto at = transition_address(r);
    auto player = r.node<PlayerRef>("player");
    return edit::AddAction{at, std::move(player), r.source<Action>("action")};
  }
  if (type == "renameRole") {
    edit::RenameRole c;
    c.setplay = r.index("setplay");
    c.from = r.string("from");
    c.to = r.string("to");
    return c;
  }
  if (type == "mirror") return edit::Mirror{r.index("setplay")};
  if (type == "replaceNode") {
    edit::ReplaceNode c;
    c.setplay = r.index("setplay");
    c.offset = r.index("at");
    const std::string kind = r.choice("kind", {"setplay", "step", "transition", "directive",
                                               "participant", "action", "condition", "region",
                                               "point", "player"});
    if (kind == "setplay") c.node = r.node<Setplay>("node");
    else if (kind == "step") c.node = r.node<Step>("node");
    else if (kind == "transition") c.node = r.node<Transition>("node");
    else if (kind == "directive") c.node = r.node<Directive>("node");
    else if (kind == "participant") c.node = r.node<Participant>("node");
    else if (kind == "action") c.node = r.node<Action>("node");
    else if (kind == "condition") c.node = r.node<Condition>("node");
    else if (kind == "region") c.node = r.node<Region>("node");
    else if (kind == "point") c.node = r.node<Point>("node");
    else c.node = r.node<PlayerRef>("node");
    return c;
  }
  if (type == "newNode") {
    edit::NewNode c;
    c.setplay = r.index("setplay");
    c.offset = r.index("at");
    c.kind = r.choice("kind", {"action", "condition"}) == "action" ? edit::NewNodeKind::action
                                                                   : edit::NewNodeKind::condition;
    c.name = r.string("name");
    c.append = r.optional_bool("append");
    return c;
  }
  throw ApiError(400, "unknown command type \"" + type +
                          "\" (docs/api.md, POST /api/edit, lists the commands)",
                 {{"path", "/command/type"}});
}

// The JSON path (docs/json.md) and value of the smallest node of `setplay` (JSON form)
// whose span holds the new text's bytes [begin, end): what a client swaps into its model
// instead of taking the whole new document. An empty range (a cut) needs a node around it.
bool smallest_node(const json& value, json& path, std::uint32_t begin, std::uint32_t end,
                   json& best_path, const json*& best) {
  if (value.is_object()) {
    auto span = value.find("span");
    if (span != value.end() && span->is_array() && span->size() == 2) {
      const auto b = (*span)[0].get<std::uint32_t>(), e = (*span)[1].get<std::uint32_t>();
      const bool holds = begin == end ? (b < begin && end < e) : (b <= begin && end <= e);
      if (!holds) return false;
      best_path = path;
      best = &value;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it.key() == "span" || !it->is_structured()) continue;
      path.push_back(it.key());
      const bool found = smallest_node(*it, path, begin, end, best_path, best);
      path.erase(path.size() - 1);
      if (found) return true;
    }
    return best == &value;
  }
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_structured()) continue;
      path.push_back(i);
      const bool found = smallest_node(value[i], path, begin, end, best_path, best);
      path.erase(path.size() - 1);
      if (found) return true;
    }
  }
  return false;
}

bool holds(Span span, std::uint32_t begin, std::uint32_t end) {
  return begin == end ? (span.begin < begin && end < span.end) : (span.begin <= begin && end <= span.end);
}

// The model is descended first (setplay, step, participant or transition) so that only
// a small node is turned into JSON: a 20-step setplay's JSON costs milliseconds.
json changed_node(const Document& document, const edit::Patch& patch) {
  const auto begin = patch.begin;
  const auto end = static_cast<std::uint32_t>(patch.begin + patch.replacement.size());
  for (std::size_t i = 0; i < document.setplays.size(); ++i) {
    const Setplay& setplay = document.setplays[i];
    if (!holds(setplay.span, begin, end)) continue;
    json path = json::array({"setplays", i});
    json coarse;
    for (std::size_t j = 0; j < setplay.steps.size() && coarse.is_null(); ++j) {
      const Step& step = setplay.steps[j];
      if (!holds(step.span, begin, end)) continue;
      path.push_back("steps");
      path.push_back(j);
      for (std::size_t k = 0; k < step.participants.size() && coarse.is_null(); ++k) {
        if (!holds(step.participants[k].span, begin, end)) continue;
        path.push_back("participants");
        path.push_back(k);
        coarse = to_json(step.participants[k]);
      }
      for (std::size_t k = 0; k < step.transitions.size() && coarse.is_null(); ++k) {
        if (!holds(step.transitions[k].span, begin, end)) continue;
        path.push_back("transitions");
        path.push_back(k);
        coarse = to_json(step.transitions[k]);
      }
      if (coarse.is_null()) coarse = to_json(step);
    }
    if (coarse.is_null()) coarse = to_json(setplay);
    json best_path;
    const json* best = nullptr;
    smallest_node(coarse, path, begin, end, best_path, best);
    if (best != nullptr) return {{"path", best_path}, {"value", *best}};
  }
  return nullptr;  // outside every setplay: the client takes a full reply instead
}

// The parse of the texts the last drag moves produced. A drag sends, move after move,
// the text the previous move made; remembering that text's model spares the engine one
// of its two parses per move. Small and bounded: a few recent texts of at most 1 MiB.
class RecentParses {
 public:
  std::shared_ptr<const Document> find(const std::string& text) {
    std::lock_guard lock(mutex_);
    for (const auto& entry : entries_)
      if (entry.text == text) return entry.document;
    return nullptr;
  }
  void remember(std::string text, Document document) {
    if (text.size() > kMaxText) return;
    auto shared = std::make_shared<const Document>(std::move(document));
    std::lock_guard lock(mutex_);
    if (entries_.size() == kEntries) entries_.erase(entries_.begin());
    entries_.push_back({std::move(text), std::move(shared)});
  }

 private:
  static constexpr std::size_t kEntries = 4;
  static constexpr std::size_t kMaxText = std::size_t{1} << 20;
  struct Entry {
    std::string text;
    std::shared_ptr<const Document> document;
  };
  std::mutex mutex_;
  std::vector<Entry> entries_;
};

RecentParses& recent_parses() {
  static RecentParses parses;
  return parses;
}

}  // namespace

edit::Command decode_command(const json& command) {
  if (!command.is_object()) throw ApiError(400, "field \"command\" must be an object");
  auto type = command.find("type");
  if (type == command.end() || !type->is_string())
    throw ApiError(400, "command.type must be a string naming the command", {{"path", "/command/type"}});
  CommandReader reader(command);
  edit::Command decoded = read_command(reader, type->get<std::string>());
  reader.finish();
  return decoded;
}

json edit_route(const json& request) {
  const std::string& text = required_string(request, "text");
  auto command_it = request.find("command");
  if (command_it == request.end()) throw ApiError(400, "missing field \"command\"");
  const edit::Command command = decode_command(*command_it);
  const std::string profile = checked_profile(request);
  const Target target = checked_target(request);

  const std::optional<Vec2> ball = checked_ball(request);
  const std::string reply = optional_string(request, "reply", "full");
  if (reply != "full" && reply != "patch")
    throw ApiError(400, "field \"reply\" must be \"full\" or \"patch\"");

  // A drag's reply: the patch and the one node that changed; the client parses later.
  // Its moves chain (each sends the text the last one made), so the parse is remembered.
  const std::shared_ptr<const Document> known =
      reply == "patch" ? recent_parses().find(text) : nullptr;
  Result<edit::Edited> applied = known ? edit::apply(text, *known, command) : edit::apply(text, command);
  if (!applied) throw ApiError(422, applied.error().message, {{"command", std::string(edit::command_name(command))}});
  edit::Edited& result = *applied;
  if (reply == "patch") {
    if (!result.patch.empty())
      recent_parses().remember(edit::apply_patch(text, result.patch), result.document);
    return {{"changed", !result.patch.empty()},
            {"patch", patch_json(result.patch)},
            {"undo", patch_json(result.undo)},
            {"node", result.patch.empty() ? json(nullptr) : changed_node(result.document, result.patch)},
            {"geometry", result.patch.empty() ? json(nullptr) : geometry_json(result.document, profile, ball)}};
  }

  // The reply holds what the browser would otherwise ask /api/parse for next.
  const std::string after = edit::apply_patch(text, result.patch);
  Diagnostics diagnostics = std::move(result.diagnostics);
  apply_target(diagnostics, target);
  ValidateOptions options;
  options.profile = profile;
  options.target = target;
  Diagnostics checks = validate(result.document, options);
  diagnostics.insert(diagnostics.end(), std::make_move_iterator(checks.begin()),
                     std::make_move_iterator(checks.end()));
  int errors = 0, warnings = 0;
  for (const auto& d : diagnostics) (d.severity == Severity::error ? errors : warnings)++;
  return {{"changed", !result.patch.empty()},
          {"patch", patch_json(result.patch)},
          {"undo", patch_json(result.undo)},
          {"document", to_json(result.document)},
          {"geometry", geometry_json(result.document, profile, ball)},
          {"diagnostics", diagnostics_json(diagnostics, after)},
          {"inferredProfile", infer_profile(result.document).name},
          {"errors", errors},
          {"warnings", warnings}};
}

json template_route(const json& request) {
  const std::string name = optional_string(request, "name", "new_setplay");
  return {{"text", edit::new_setplay_text(name)}};
}

}  // namespace setplay::server
