#include "language_api.hpp"

#include <atomic>
#include <map>
#include <mutex>
#include <new>

#include "api_error.hpp"
#include "geometry_api.hpp"
#include "setplay/core/arrows.hpp"
#include "setplay/core/edit.hpp"
#include "setplay/core/json.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/team/strategy_edit.hpp"
#include "setplay/support/memory_budget.hpp"

namespace setplay::server {

using nlohmann::json;

const std::string& required_string(const json& request, const char* field) {
  auto it = request.find(field);
  if (it == request.end()) throw ApiError(400, std::string("missing field \"") + field + "\"");
  if (!it->is_string()) throw ApiError(400, std::string("field \"") + field + "\" must be a string");
  return it->get_ref<const std::string&>();
}

std::string optional_string(const json& request, const char* field, const std::string& fallback) {
  auto it = request.find(field);
  if (it == request.end() || it->is_null()) return fallback;
  if (!it->is_string()) throw ApiError(400, std::string("field \"") + field + "\" must be a string");
  return it->get<std::string>();
}

namespace {

bool optional_bool(const json& request, const char* field) {
  auto it = request.find(field);
  if (it == request.end() || it->is_null()) return false;
  if (!it->is_boolean()) throw ApiError(400, std::string("field \"") + field + "\" must be a boolean");
  return it->get<bool>();
}

int count(const Diagnostics& diagnostics, Severity severity) {
  int n = 0;
  for (const auto& d : diagnostics) n += d.severity == severity;
  return n;
}

// The work of one language request under the memory bound: past it, a clear 413 for
// that request, and the server goes on (a hostile text once took it to 24 GB).
std::atomic<std::size_t> memory_limit{kCheckMemoryBytes};

std::string memory_limit_text() { return std::to_string(memory_limit.load() >> 20) + " MiB"; }

template <class Work>
json within_memory_bound(Work&& work) {
  try {
    const support::MemoryBudget budget(memory_limit.load());
    return work();
  } catch (const std::bad_alloc&) {
    throw ApiError(413, "the text needs more than " + memory_limit_text() +
                            " of memory to check; split it into smaller files");
  }
}

json with_counts(json body, const Diagnostics& diagnostics) {
  body["errors"] = count(diagnostics, Severity::error);
  body["warnings"] = count(diagnostics, Severity::warning);
  return body;
}

Diagnostics parse_and_validate(const std::string& text, const std::string& profile,
                               Target target, Document* document_out) {
  ParseResult result = parse(text);
  ValidateOptions options;
  options.profile = profile;
  options.target = target;
  Diagnostics found = std::move(result.diagnostics);
  apply_target(found, target);
  Diagnostics checks = validate(result.document, options);
  found.insert(found.end(), std::make_move_iterator(checks.begin()),
               std::make_move_iterator(checks.end()));
  if (document_out) *document_out = std::move(result.document);
  return found;
}

// Decodes one node of type T and prints it: the fragment route for every kind.
template <class Node>
std::string print_node(const json& node_json) {
  const Result<Node> node = from_json<Node>(node_json);
  if (!node) throw ApiError(400, node.error());
  return print(*node);
}

std::string print_fragment(const std::string& kind, const json& node) {
  if (kind == "setplay") return print_node<Setplay>(node);
  if (kind == "step") return print_node<Step>(node);
  if (kind == "transition") return print_node<Transition>(node);
  if (kind == "directive") return print_node<Directive>(node);
  if (kind == "participant") return print_node<Participant>(node);
  if (kind == "action") return print_node<Action>(node);
  if (kind == "condition") return print_node<Condition>(node);
  if (kind == "region") return print_node<Region>(node);
  if (kind == "point") return print_node<Point>(node);
  if (kind == "player") return print_node<PlayerRef>(node);
  throw ApiError(400, "unknown node kind \"" + kind +
                          "\": expected setplay, step, transition, directive, participant, "
                          "action, condition, region, point or player");
}

json profile_json(const FieldProfile& profile) {
  json regions = json::array();
  for (const auto& region : profile.named_regions) {
    json polygon = json::array();
    for (const auto& corner : region.polygon) polygon.push_back({corner.x, corner.y});
    regions.push_back({{"name", region.name}, {"polygon", polygon}, {"outside", region.outside}});
  }
  json aliases = json::array();
  for (const auto& alias : profile.aliases) {
    aliases.push_back({{"alias", alias.alias}, {"canonical", alias.canonical}});
  }
  // The formation editors' grid (libs/team/strategy_edit.hpp), which the browser's drags snap to.
  const team::FormationGrid grid = team::formation_grid(profile.length);
  return {{"name", profile.name},
          {"description", profile.description},
          {"length", profile.length},
          {"width", profile.width},
          {"goalWidth", profile.goal_width},
          {"penaltyAreaLength", profile.penalty_area_length},
          {"penaltyAreaWidth", profile.penalty_area_width},
          {"goalAreaLength", profile.goal_area_length},
          {"goalAreaWidth", profile.goal_area_width},
          {"centerCircleRadius", profile.center_circle_radius},
          {"cycleSeconds", profile.cycle_seconds},
          {"playerSpeedMax", profile.player_speed_max},
          {"playerRadius", profile.player_radius},
          {"ballSpeedMax", profile.ball_speed_max},
          {"ballDecay", profile.ball_decay},
          {"ballRadius", profile.ball_radius},
          {"kickableDistance", profile.kickable_distance},
          {"maxPassDistance", profile.max_pass_distance},
          {"playersPerTeam", profile.players_per_team},
          {"namedRegions", regions},
          {"aliases", aliases},
          {"formationGrid", {{"metres", grid.metres}, {"attraction", grid.attraction}}}};
}

// A shape's argument rows (vocabulary.hpp), as the browser's forms read them.
template <class Shape, class Info>
json arguments_json(const Shape& shape, Info&& info_of) {
  json arguments = json::array();
  for (const auto& p : shape.arguments()) {
    const auto& info = info_of(p.argument);
    arguments.push_back({{"name", info.name},
                         {"keyword", info.keyword},
                         {"json", info.json_key},
                         {"value", argument_value_name(info.value)},
                         {"required", p.required},
                         {"either", p.either}});
  }
  return arguments;
}

json build_profiles_json() {
  json profiles = json::array();
  for (const auto& profile : field_profiles()) profiles.push_back(profile_json(profile));
  json actions = json::array();
  for (const auto& action : action_shapes()) {
    const ActionArrow& arrow = action_arrow(action.kind);
    actions.push_back({{"name", action.name},
                       {"summary", action_summary(action)},
                       {"arguments", arguments_json(action, action_argument)},
                       {"takesType", action.takes(ActionArgument::type)},
                       {"withBall", action.with_ball},
                       // How every figure draws it (setplay/core/arrows.hpp): the page draws the same.
                       {"arrow", {{"style", arrow_style_name(arrow.style)}, {"to", arrow_to_name(arrow.to)}}}});
  }
  const auto condition_json = [](const ConditionShape& condition) {
    return json{{"name", condition.json_name()},
                {"summary", condition_summary(condition)},
                {"arguments", arguments_json(condition, condition_argument)}};
  };
  json conditions = json::array();
  for (const auto& condition : condition_shapes()) conditions.push_back(condition_json(condition));
  json extension = condition_json(condition_shape(ConditionKind::extension));
  extension.erase("name");
  json param_types = json::array();
  for (ParamType type : {ParamType::integer, ParamType::decimal, ParamType::region, ParamType::point}) {
    param_types.push_back(param_type_name(type));
  }
  auto strings = [](auto span) {
    json out = json::array();
    for (const auto& s : span) out.push_back(s);
    return out;
  };
  json targets = json::array();
  json rules = json::array();
  for (const TargetRule& rule : target_rules(Target::fcportugal)) {
    const char* export_does = rule.export_does == TargetExport::rewrites ? "rewrites"
                              : rule.export_does == TargetExport::refuses ? "refuses"
                                                                           : "warns";
    rules.push_back({{"code", rule.code},
                     {"construct", rule.construct},
                     {"export", export_does},
                     {"exportRewrites", rule.export_does == TargetExport::rewrites},
                     {"severity", rule.under_target == Severity::error ? "error" : "warning"},
                     {"withoutTarget", rule.without_target},
                     {"name", rule.construct_name}});
  }
  targets.push_back({{"name", target_name(Target::fcportugal)},
                     {"description", "the FC Portugal library (and SPlanner 1.5)"},
                     {"rules", rules}});
  json semantics = json::array();
  for (const exec::Semantics& row : exec::all_semantics())
    semantics.push_back({{"name", std::string(row.name)}, {"description", std::string(row.summary)}});
  // The arrow-key steps of the edit engine's nudge, for what the page nudges itself
  // (regions, the ball, opponents): one rule for players and the rest.
  // The trace's events (docs/preview.md), and which are a robot's own detail.
  json trace_events = json::array();
  for (const std::string_view name : preview::trace_event_names())
    trace_events.push_back({{"name", name}, {"detail", preview::is_robot_detail(*preview::parse_trace_event(name))}});
  json nudge = json::object();
  for (const auto& row : edit::kNudgeSizes) nudge[std::string(row.name)] = row.metres;
  return {{"defaultProfile", default_profile().name},
          {"nudge", nudge},
          {"targets", targets},
          {"semantics", semantics},
          {"profiles", profiles},
          {"playModes", strings(play_modes())},
          {"traceEvents", trace_events},
          {"actions", actions},
          {"conditions", conditions},
          {"conditionExtension", extension},
          {"compareSubjects", strings(compare_subjects())},
          {"compareOps", strings(compare_ops())},
          {"passTypes", strings(pass_types())},
          {"paramTypes", param_types}};
}

}  // namespace

std::size_t check_memory_limit() { return memory_limit.load(); }
void set_check_memory_limit(std::size_t bytes) { memory_limit.store(bytes); }

std::string checked_profile(const json& request) {
  std::string profile = optional_string(request, "profile", std::string(default_profile().name));
  if (!find_profile(profile)) {
    throw ApiError(400, "unknown profile \"" + profile + "\" (known: " + profile_names_text() + ")");
  }
  return profile;
}

Document decode_document(const json& document_json) {
  Result<Document> document = from_json<Document>(document_json);
  if (!document) throw ApiError(400, document.error(), "", "document");
  return std::move(document).value();
}

json diagnostics_json(const Diagnostics& diagnostics, const std::string& text) {
  SourceMap source(text);
  json out = json::array();
  FindingCap cap;  // the first kMaxFindingsShown, and one "N more findings not shown"
  for (const auto& diagnostic : diagnostics)
    if (cap.admit(diagnostic)) out.push_back(to_json(diagnostic, source));
  if (auto more = cap.summary(static_cast<std::uint32_t>(text.size()))) out.push_back(to_json(*more, source));
  return out;
}

ParseResult parse_cleanly(const std::string& text) {
  ParseResult result = parse(text);
  if (has_errors(result.diagnostics)) {
    Diagnostics errors;
    for (const auto& d : result.diagnostics) {
      if (d.severity == Severity::error) errors.push_back(d);
    }
    SourceMap source(text);
    std::string first = format_diagnostic(errors.front(), "text", source);
    throw ApiError(422, "the text does not parse: " + first.substr(0, first.find('\n')),
                   {{"diagnostics", diagnostics_json(result.diagnostics, text)}});
  }
  return result;
}

json parse_route(const json& request) {
  const std::string& text = required_string(request, "text");
  std::string profile = checked_profile(request);
  const std::optional<Vec2> ball = checked_ball(request);
  const Target target = checked_target(request);
  return within_memory_bound([&] {
    Document document;
    Diagnostics diagnostics = parse_and_validate(text, profile, target, &document);
    return with_counts({{"document", to_json(document)},
                        {"geometry", geometry_json(document, profile, ball)},
                        {"diagnostics", diagnostics_json(diagnostics, text)},
                        {"inferredProfile", infer_profile(document).name}},
                       diagnostics);
  });
}

json export_route(const json& request) {
  const std::string& text = required_string(request, "text");
  const std::string profile = checked_profile(request);
  const std::string target_field = optional_string(request, "target", "fcportugal");
  const auto target = find_target(target_field);
  if (!target || *target == Target::none)
    throw ApiError(400, "unknown export target \"" + target_field + "\" (known: fcportugal)");
  return within_memory_bound([&]() -> json {
    ParseResult parsed = parse_cleanly(text);
    // "onlyProfile": the plays written for `profile`, as `setplay export --profile P`.
    ExportResult exported = export_document(
        parsed.document, {.target = *target, .profile = profile, .only_profile = optional_bool(request, "onlyProfile")});
    json diagnostics = diagnostics_json(exported.diagnostics, text);
    if (!exported.ok()) {
      // The first refusal names it (warnings may stand before it, in source order).
      const auto refusal = std::find_if(exported.diagnostics.begin(), exported.diagnostics.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::error; });
      throw ApiError(422, "the text cannot be exported for " + target_field + ": " + refusal->message,
                     {{"diagnostics", diagnostics}});
    }
    return {{"text", exported.text}, {"target", target_field}, {"diagnostics", diagnostics}};
  });
}

Target checked_target(const json& request) {
  const std::string name = optional_string(request, "target", "none");
  const auto target = find_target(name);
  if (!target) throw ApiError(400, "unknown target \"" + name + "\" (known: none, fcportugal)");
  return *target;
}

exec::SemanticsKind checked_semantics(const json& request) {
  const std::string name = optional_string(request, "semantics", "thesis");
  const auto semantics = exec::semantics_named(name);
  if (!semantics) throw ApiError(400, "unknown semantics \"" + name + "\" (known: thesis, fcportugal)");
  return *semantics;
}

LibraryFileFacts library_file_facts(const std::string& etag, const std::string& text) {
  static std::mutex mutex;
  static std::map<std::string, LibraryFileFacts> known;
  {
    std::lock_guard lock(mutex);
    if (auto it = known.find(etag); it != known.end()) return it->second;
  }
  LibraryFileFacts facts;
  // Under the same bound as a request: one hostile file is an entry with a problem,
  // not a failed listing.
  try {
    const support::MemoryBudget budget(memory_limit.load());
    const ParseResult parsed = parse(text);
    facts.exports_fcportugal = !has_errors(parsed.diagnostics) &&
                               export_document(parsed.document, Target::fcportugal).ok();
    facts.inferred_profile = std::string(infer_profile(parsed.document).name);
  } catch (const std::bad_alloc&) {
    facts = {};
    facts.inferred_profile = std::string(default_profile().name);
    facts.problem = "checking the file needs more than " + memory_limit_text() + " of memory; it was not checked";
  }
  std::lock_guard lock(mutex);
  if (known.size() > 4096) known.clear();  // a bound, not a policy: libraries are small
  known[etag] = facts;
  return facts;
}

json validate_route(const json& request) {
  const std::string& text = required_string(request, "text");
  std::string profile = checked_profile(request);
  const Target target = checked_target(request);
  return within_memory_bound([&] {
    Diagnostics diagnostics = parse_and_validate(text, profile, target, nullptr);
    return with_counts({{"diagnostics", diagnostics_json(diagnostics, text)}}, diagnostics);
  });
}

json format_route(const json& request) {
  PrintOptions options;
  options.keep_comments = !optional_bool(request, "strict");
  if (request.contains("node")) {
    return {{"text", print_fragment(required_string(request, "kind"), request.at("node"))}};
  }
  // As `setplay fmt`: never hand out text that would not read back as the document.
  const auto checked_print = [&](const Document& document) {
    std::string text = print(document, options);
    if (!reads_back(document, text, options))
      throw ApiError(422, "the document has no text form that reads back as the same document");
    return text;
  };
  if (request.contains("document")) {
    return {{"text", checked_print(decode_document(request.at("document")))}};
  }
  if (request.contains("text")) {
    const std::string& text = required_string(request, "text");
    return within_memory_bound([&]() -> json {
      ParseResult result = parse_cleanly(text);
      return {{"text", checked_print(result.document)}};
    });
  }
  throw ApiError(400, "expected one of the fields \"document\", \"text\" or \"node\" with \"kind\"");
}

const json& profiles_json() {
  static const json built = build_profiles_json();
  return built;
}

}  // namespace setplay::server
