// Targets: programs that load setplay files and what each refuses. One table says, for
// each finding the FC Portugal library cannot load, whether the export rewrites it or
// must refuse it; apply_target(), export_document() and the browser (through
// GET /api/profiles) all read it.
#include <algorithm>
#include <set>
#include <string>

#include "agent_checks.hpp"
#include "setplay/core/diagnostic_codes.hpp"
#include "finding_text.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// docs/language.md, "What the FC Portugal library loads" and "What the FC Portugal agent
// does in a match", lists the same rows.
constexpr Severity E = Severity::error, W = Severity::warning;
constexpr TargetExport rewrites = TargetExport::rewrites, refuses = TargetExport::refuses,
                       warns = TargetExport::warns;
constexpr TargetRule kFcPortugalRules[] = {
    // code    construct  export    target  without  what
    {diagnostic_code("W301"), "A", refuses, E, true, "point parameter (ptVar)"},
    {diagnostic_code("W106"), "B", rewrites, E, true, "space before the `))` closing a rec/triang point list"},
    {diagnostic_code("W302"), "C", refuses, E, true, "attentionTo with a list of objects"},
    {diagnostic_code("W303"), "D", refuses, E, true, "constant condition (true)/(false)"},
    {diagnostic_code("W271"), "E", refuses, E, true, "clear"},
    {diagnostic_code("W104"), "F", rewrites, E, true, ":invertable"},
    {diagnostic_code("W304"), "G", rewrites, E, true, "setplay without :id"},
    {diagnostic_code("W305"), "H", rewrites, E, false, "; comment"},
    {diagnostic_code("W262"), "I", rewrites, E, true, "setplay id used twice in a file"},
    {diagnostic_code("W306"), "J", refuses, E, true, "role in step 0's condition"},
    {diagnostic_code("W307"), "K", refuses, E, true, "(pt :player R) in an action's region"},
    {diagnostic_code("W308"), "K′", warns, W, true, "another player's position tested beyond 20 m of the lead"},
    {diagnostic_code("W309"), "L", warns, W, false, "a second player within 2 m of the ball in step 0"},
    {diagnostic_code("W310"), "M", warns, W, false, "canShoot of a player outside their penalty box"},
    {diagnostic_code("W311"), "N", warns, W, false, "step 0 without a play mode"},
    {diagnostic_code("W312"), "O", warns, W, false, "invertible one-sided set piece without a ball test"},
    {diagnostic_code("W313"), "P", refuses, E, false, "setplays of different profiles in one file"},
    {diagnostic_code("W314"), "Q", warns, W, false, "step 0 in the opponents' play mode"},
    {diagnostic_code("W105"), "-", rewrites, E, true, ":directives without (list ...)"},
    {diagnostic_code("W211"), "-", refuses, E, true, "step without :leadPlayer"},
    {diagnostic_code("W270"), "-", refuses, E, true, "step id above 65535"},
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
    const std::string what = "setplay " + finding_text::quoted(s.name);
    if (s.id)
      notes.push_back({Severity::warning, diagnostic_code("W262"),
                       what + " repeats `:id " + std::to_string(*s.id) + "`; exported as `:id " +
                           std::to_string(candidate) + "`",
                       s.span, "team messages name the setplay by this id (S<id>)"});
    else
      notes.push_back({Severity::warning, diagnostic_code("W304"),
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

void apply_target(Diagnostics& diagnostics, Target target) {
  for (Diagnostic& d : diagnostics)
    if (const TargetRule* rule = find_rule(target, d.code); rule != nullptr && rule->under_target == Severity::error)
      d.severity = Severity::error;
}

ExportResult export_document(const Document& document, Target target, std::string_view profile) {
  return export_document(document, {.target = target, .profile = profile});
}

ExportResult export_document(const Document& whole, const ExportOptions& options) {
  ExportResult result;
  const Target target = options.target;
  const std::string_view profile = options.profile;
  // `export --profile P`: the setplays written for another profile stay behind, told.
  Document kept;
  const Document* input = &whole;
  if (options.only_profile) {
    for (const Setplay& setplay : whole.setplays) {
      const FieldProfile* written_for = detail::setplay_profile(setplay);
      if (written_for == nullptr || written_for->name == profile) {
        kept.setplays.push_back(setplay);
        continue;
      }
      result.diagnostics.push_back({Severity::warning, diagnostic_code("W313"),
                                    "setplay " + finding_text::quoted(setplay.name) + " is written for " +
                                        std::string(written_for->name) + "; left out of this " +
                                        std::string(profile) + " export",
                                    setplay.span, "export it with --profile " + std::string(written_for->name)});
    }
    kept.trailing_comments = whole.trailing_comments;
    input = &kept;
  }
  const Document& document = *input;
  // Checked as the target sees it; then each row says what the export does with it.
  Diagnostics findings = validate(document, {.profile = profile, .target = target, .ball = options.ball});
  for (Diagnostic& d : findings) {
    const TargetRule* rule = find_rule(target, d.code);
    if (rule == nullptr) {
      if (d.severity == Severity::error) result.diagnostics.push_back(std::move(d));
      continue;
    }
    if (rule->export_does == TargetExport::rewrites) continue;  // the rewrite says so below
    d.severity = rule->export_does == TargetExport::refuses ? Severity::error : Severity::warning;
    result.diagnostics.push_back(std::move(d));
  }
  std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.span.begin < b.span.begin; });
  if (!result.ok()) return result;

  Document exported = without_comments(document);
  if (target == Target::fcportugal) assign_free_ids(exported, result.diagnostics);
  std::string text = print(exported, {.keep_comments = false});

  // The promise is that the target loads what we write: read it back as the target
  // would before handing it out.
  ParseResult reread = parse(text);
  Diagnostics check = validate(reread.document, {.profile = profile, .target = target, .ball = options.ball});
  check.insert(check.begin(), reread.diagnostics.begin(), reread.diagnostics.end());
  const bool loads = std::none_of(check.begin(), check.end(), [](const Diagnostic& d) {
    return d.severity == Severity::error;
  });
  if (!loads || !(reread.document == exported)) {
    result.diagnostics.push_back({Severity::error, diagnostic_code("E399"),
                                  "internal error: the export would not load in " +
                                      std::string(target_name(target)) + " as written",
                                  Span{}, "please report this file"});
    return result;
  }
  result.text = std::move(text);
  return result;
}

}  // namespace setplay
