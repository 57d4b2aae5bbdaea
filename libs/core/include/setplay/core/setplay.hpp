// The public entry to libs/core/: parse, validate, print, and the JSON form.
// A user of core needs these names and the model types, nothing else.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "setplay/core/diagnostics.hpp"
#include "setplay/core/model.hpp"
#include "setplay/support/enum_names.hpp"
#include "setplay/core/vocabulary.hpp"
#include "setplay/support/number_text.hpp"  // print_number

namespace setplay {

// --------------------------------------------------------------------------- parsing
struct ParseLimits {
  std::size_t max_input_bytes = 64u << 20;  // 64 MiB
  std::size_t max_depth = 256;              // nesting of parentheses
};

struct ParseResult {
  Document document;        // everything that could be recovered
  Diagnostics diagnostics;  // every syntax error found, in source order
};

// Reads every spelling in the wild (thesis BNF, library, SPlanner, our `;` comments).
// Never throws on bad input; all problems come back as located diagnostics.
ParseResult parse(std::string_view text, const ParseLimits& limits = {});

// -------------------------------------------------------------------------- checking
// A program that loads setplay files, and so refuses some constructs (docs/language.md,
// "What the FC Portugal library loads").
enum class Target : std::uint8_t { none, fcportugal };
inline constexpr auto kTargetNames = enum_names<Target>({{Target::none, "none"}, {Target::fcportugal, "fcportugal"}});
static_assert(kTargetNames.in_order());

struct ValidateOptions {
  std::string_view profile = "rcss2d";
  // fcportugal: every construct that library refuses is an error, comments and
  // `:invertable` included, and what the FC Portugal agent plays otherwise than meant
  // (rules K'-Q) is a warning. none: the ones that crash it or drop a setplay are warnings.
  Target target = Target::none;
  // The set piece's ball (the scenario's), for the agent rules L and O; without it they
  // take step 0's bpos point, else the place of step 0's lead.
  std::optional<Vec2> ball = std::nullopt;
};

// Reference and consistency checks over a parsed document (roles, steps, parameters,
// regions, play modes, geometry). Appends to nothing: returns its own findings, in
// source order.
Diagnostics validate(const Document& document, const ValidateOptions& options = {});

// The same findings handed over a batch at a time, so that a caller printing them need
// not hold a large file's findings all at once (`setplay check`). One batch per setplay,
// in document order, each in source order; for a parsed text every batch's findings
// come after those of the batches before it. With Target::fcportugal (its comment
// findings lie between setplays) everything comes in one batch. The sink may move the
// findings out of the batch.
using FindingSink = std::function<void(Diagnostics& batch)>;
void validate(const Document& document, const ValidateOptions& options, const FindingSink& sink);

// What `setplay check` reports for a text with Target::none, in the order it writes them:
// parse()'s findings and validate()'s under `profile` (nullptr: infer_profile()) merged
// by position, the parser's first at one place. Each setplay is parsed, checked and
// dropped, so that a large file's model is never whole (peak memory, and the fresh pages
// the kernel zeroes, follow the model). While the coordinates have not yet decided the
// profile, each setplay is checked under every profile still possible, and its findings
// wait only when those differ.
using FindingEmitter = std::function<void(const Diagnostic&)>;
void check_each(std::string_view text, const FieldProfile* profile, const FindingEmitter& emit);

// "fcportugal" -> Target::fcportugal; "none" -> Target::none; otherwise nullopt.
inline std::optional<Target> find_target(std::string_view name) { return kTargetNames.parse(name); }
inline std::string_view target_name(Target target) { return kTargetNames.name(target); }
// One row per finding about a target (docs/language.md lists the same): what it cannot
// load (A-J), what kills its agent or makes it play otherwise than meant (K-Q).
enum class TargetExport : std::uint8_t {
  rewrites,  // export_document() writes a form that loads
  refuses,   // export_document() writes nothing and says why, located
  warns,     // export_document() writes it as it is, with the warning
};
struct TargetRule {
  std::string_view code;       // the finding's code, e.g. "W301"
  std::string_view construct;  // its letter in docs/language.md's table; "-" for older rules
  TargetExport export_does;
  Severity under_target;       // error: does not load or kills the agent; warning: plays otherwise
  bool without_target;         // reported, as a warning, also without a target
  std::string_view construct_name;
};
std::span<const TargetRule> target_rules(Target target);
// Makes an error of every finding whose row says so under `target` (the parser's W104
// and W106 too): a file with any of them does not load there, or kills its agent.
void apply_target(Diagnostics& diagnostics, Target target);

// -------------------------------------------------------------------------- profiles
// The field a file was written for, when nothing says so: the smallest profile whose
// field, with a margin of a tenth of its length past the lines, holds every literal point
// of the document; the default profile when it has none (docs/profiles.md).
const FieldProfile& infer_profile(const Document& document);

// ------------------------------------------------------------------------- exporting
struct ExportResult {
  std::string text;         // what the target loads; empty when the export is refused
  Diagnostics diagnostics;  // errors: why it was refused; warnings: what was rewritten
  bool ok() const { return !has_errors(diagnostics); }
};

struct ExportOptions {
  Target target = Target::fcportugal;
  std::string_view profile = "rcss2d";
  // true (`export --profile P`): keep only the setplays written for `profile` (and those
  // with no literal point), each dropped one told (W313); false: a file whose setplays
  // are written for different profiles is refused (rule P).
  bool only_profile = false;
  std::optional<Vec2> ball = std::nullopt;  // as ValidateOptions::ball
};

// Writes `document` so that `target` loads it: no comments, a unique `:id` for every
// setplay (free ids are chosen), and the printer's canonical spelling. Refuses, with a
// located error that names the rewrite that would load, what the target cannot express,
// what kills its agent and what does not validate; what its agent plays otherwise than
// meant is written, with a warning. The caller reports parse errors first.
ExportResult export_document(const Document& document, const ExportOptions& options);
ExportResult export_document(const Document& document, Target target,
                             std::string_view profile = "rcss2d");

// -------------------------------------------------------------------------- printing
struct PrintOptions {
  bool keep_comments = true;  // false (--strict): drop `;` comments for the old library
};

// The canonical form, loadable by the FC Portugal library and SPlanner 1.5.
std::string print(const Document& document, const PrintOptions& options = {});
std::string print(const Setplay& setplay, const PrintOptions& options = {});
// Whether `text`, print(document, options)'s output, parses without errors back into
// `document` (less its comments when options drop them). fmt and /api/format hand out
// no text for which this fails: a printer bug must not become a file that cannot load.
bool reads_back(const Document& document, std::string_view text, const PrintOptions& options = {});
// The document as print(document, {.keep_comments = false}) reads back: no `;` comments.
Document without_comments(Document document);
// Fragments, for an editor that replaces the text of exactly one node.
std::string print(const Step& step);
std::string print(const Transition& transition);
std::string print(const Directive& directive);
std::string print(const Participant& participant);
std::string print(const Action& action);
std::string print(const Condition& condition);
std::string print(const Region& region);
std::string print(const Point& point);
std::string print(const PlayerRef& player);

}  // namespace setplay
