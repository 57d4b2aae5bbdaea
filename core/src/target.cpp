// Targets: programs that load setplay files and what each refuses. One table says, for
// each finding the FC Portugal library cannot load, whether the export rewrites it or
// must refuse it; apply_target(), export_document() and the browser (through
// GET /api/profiles) all read it.
#include <algorithm>
#include <set>
#include <string>

#include "setplay/setplay.hpp"

namespace setplay {
namespace {

// docs/language.md, "What the FC Portugal library loads", lists the same rows.
constexpr TargetRule kFcPortugalRules[] = {
    {"W301", 'A', false, "point parameter (ptVar)"},
    {"W106", 'B', true, "space before the `))` closing a rec/triang point list"},
    {"W302", 'C', false, "attentionTo with a list of objects"},
    {"W303", 'D', false, "constant condition (true)/(false)"},
    {"W271", 'E', false, "clear"},
    {"W104", 'F', true, ":invertable"},
    {"W304", 'G', true, "setplay without :id"},
    {"W305", 'H', true, "; comment"},
    {"W262", 'I', true, "setplay id used twice in a file"},
    {"W306", 'J', false, "role in step 0's condition"},
    {"W105", '-', true, ":directives without (list ...)"},
    {"W211", '-', false, "step without :leadPlayer"},
    {"W270", '-', false, "step id above 65535"},
};

const TargetRule* find_rule(Target target, std::string_view code) {
  for (const TargetRule& rule : target_rules(target))
    if (rule.code == code) return &rule;
  return nullptr;
}

// Every setplay keeps the first claim to its :id; one without an id, or with an id an
// earlier setplay holds, gets the smallest id no setplay of the file names.
void assign_free_ids(Document& document, Diagnostics& notes) {
  std::set<std::uint32_t> named;
  for (const Setplay& s : document.setplays)
    if (s.id) named.insert(*s.id);
  std::set<std::uint32_t> taken;
  std::uint32_t candidate = 0;
  for (Setplay& s : document.setplays) {
    if (s.id && taken.insert(*s.id).second) continue;
    while (named.count(candidate) != 0 || taken.count(candidate) != 0) ++candidate;
    const std::string what = "setplay `" + s.name + "`";
    if (s.id)
      notes.push_back({Severity::warning, "W262",
                       what + " repeats `:id " + std::to_string(*s.id) + "`; exported as `:id " +
                           std::to_string(candidate) + "`",
                       s.span, "team messages name the setplay by this id (S<id>)"});
    else
      notes.push_back({Severity::warning, "W304",
                       what + " has no `:id`; exported as `:id " + std::to_string(candidate) + "`",
                       s.span, "team messages name the setplay by this id (S<id>)"});
    s.id = candidate;
    taken.insert(candidate);
  }
}

}  // namespace

std::span<const TargetRule> target_rules(Target target) {
  if (target == Target::fcportugal) return kFcPortugalRules;
  return {};
}

std::optional<Target> find_target(std::string_view name) {
  if (name == "fcportugal") return Target::fcportugal;
  if (name == "none") return Target::none;
  return std::nullopt;
}

std::string_view target_name(Target target) {
  return target == Target::fcportugal ? "fcportugal" : "none";
}

void apply_target(Diagnostics& diagnostics, Target target) {
  for (Diagnostic& d : diagnostics)
    if (find_rule(target, d.code) != nullptr) d.severity = Severity::error;
}

ExportResult export_document(const Document& document, Target target, std::string_view profile) {
  ExportResult result;
  Diagnostics findings = validate(document, {.profile = profile});
  for (Diagnostic& d : findings) {
    const TargetRule* rule = find_rule(target, d.code);
    if (rule != nullptr && !rule->export_rewrites) d.severity = Severity::error;
    if (d.severity == Severity::error) result.diagnostics.push_back(std::move(d));
  }
  if (!result.ok()) return result;

  Document exported = without_comments(document);
  if (target == Target::fcportugal) assign_free_ids(exported, result.diagnostics);
  std::string text = print(exported, {.keep_comments = false});

  // The promise is that the target loads what we write: read it back as the target
  // would before handing it out.
  ParseResult reread = parse(text);
  Diagnostics check = validate(reread.document, {.profile = profile, .target = target});
  check.insert(check.begin(), reread.diagnostics.begin(), reread.diagnostics.end());
  const bool loads = std::none_of(check.begin(), check.end(), [](const Diagnostic& d) {
    return d.severity == Severity::error;
  });
  if (!loads || !(reread.document == exported)) {
    result.diagnostics.push_back({Severity::error, "E399",
                                  "internal error: the export would not load in " +
                                      std::string(target_name(target)) + " as written",
                                  Span{}, "please report this file"});
    return result;
  }
  result.text = std::move(text);
  return result;
}

}  // namespace setplay
