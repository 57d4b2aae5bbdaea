// docs/setplay.schema.json against what to_json really emits. No schema validator
// package is installed, so a small one lives here: it knows exactly the keywords the
// schema uses (a test refuses any other), validates the JSON of thousands of generated
// documents, and records which schema properties were met, so that the schema lists
// no field the code never writes and the code writes no field the schema lacks.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay_generator.hpp"

namespace setplay {
namespace {

using nlohmann::json;

json load_schema() {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/docs/setplay.schema.json");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return json::parse(buffer.str());  // throws, and so fails the test, if not JSON
}

const std::set<std::string> kAssertions = {
    "$ref",  "type",     "enum",  "const", "properties", "required", "additionalProperties",
    "items", "prefixItems", "minItems", "maxItems", "minimum", "maximum", "minLength",
    "pattern", "oneOf", "allOf", "not", "if", "then", "else"};
const std::set<std::string> kAnnotations = {"$schema", "$id", "$defs", "title", "description"};

class SchemaValidator {
 public:
  explicit SchemaValidator(json root) : root_(std::move(root)) {}

  // Validates `instance` against the schema at `pointer` ("" is the root). On failure
  // `error` says where and why. `used` collects "<schema pointer>/properties/<key>".
  bool validate(const json& instance, const std::string& pointer, std::string& error,
                std::set<std::string>& used) const {
    return check(instance, root_.at(json::json_pointer(pointer)), pointer, "", error, used);
  }

  const json& root() const { return root_; }

 private:
  static bool type_matches(const json& v, const std::string& type) {
    if (type == "object") return v.is_object();
    if (type == "array") return v.is_array();
    if (type == "string") return v.is_string();
    if (type == "boolean") return v.is_boolean();
    if (type == "number") return v.is_number();
    if (type == "integer")
      return v.is_number_integer() ||
             (v.is_number_float() && v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())));
    if (type == "null") return v.is_null();
    return false;
  }

  static bool fail(std::string& error, const std::string& at, const std::string& why) {
    error = (at.empty() ? "/" : at) + ": " + why;
    return false;
  }

  bool check(const json& v, const json& schema, const std::string& sp, const std::string& at,
             std::string& error, std::set<std::string>& used) const {
    if (schema.is_boolean()) return schema.get<bool>() || fail(error, at, "false schema");
    if (schema.contains("$ref")) {
      const std::string ref = schema.at("$ref").get<std::string>();
      const std::string target = ref.substr(1);  // "#/$defs/x" -> "/$defs/x"
      if (!check(v, root_.at(json::json_pointer(target)), target, at, error, used)) return false;
    }
    if (schema.contains("type") && !type_matches(v, schema.at("type").get<std::string>()))
      return fail(error, at, "expected type " + schema.at("type").get<std::string>());
    if (schema.contains("const") && v != schema.at("const"))
      return fail(error, at, "expected " + schema.at("const").dump());
    if (schema.contains("enum")) {
      bool found = false;
      for (const json& option : schema.at("enum")) found = found || option == v;
      if (!found) return fail(error, at, v.dump() + " is not one of " + schema.at("enum").dump());
    }
    if (v.is_number()) {
      if (schema.contains("minimum") && v.get<double>() < schema.at("minimum").get<double>())
        return fail(error, at, "below minimum");
      if (schema.contains("maximum") && v.get<double>() > schema.at("maximum").get<double>())
        return fail(error, at, "above maximum");
    }
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      if (schema.contains("minLength") && s.size() < schema.at("minLength").get<std::size_t>())
        return fail(error, at, "too short");
      if (schema.contains("pattern") &&
          !std::regex_search(s, compiled(schema.at("pattern").get<std::string>())))
        return fail(error, at, "\"" + s + "\" does not match " + schema.at("pattern").get<std::string>());
    }
    std::set<std::string> local_used;
    if (v.is_object()) {
      if (schema.contains("required"))
        for (const json& key : schema.at("required"))
          if (!v.contains(key.get<std::string>()))
            return fail(error, at, "missing required " + key.get<std::string>());
      const json empty = json::object();
      const json& properties = schema.contains("properties") ? schema.at("properties") : empty;
      for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string child_at = at + "/" + it.key();
        if (properties.contains(it.key())) {
          const std::string child_sp = sp + "/properties/" + it.key();
          if (!check(it.value(), properties.at(it.key()), child_sp, child_at, error, local_used))
            return false;
          local_used.insert(child_sp);
        } else if (schema.contains("additionalProperties") &&
                   schema.at("additionalProperties") == false) {
          return fail(error, child_at, "property not in the schema");
        }
      }
    }
    if (v.is_array()) {
      if (schema.contains("minItems") && v.size() < schema.at("minItems").get<std::size_t>())
        return fail(error, at, "too few items");
      if (schema.contains("maxItems") && v.size() > schema.at("maxItems").get<std::size_t>())
        return fail(error, at, "too many items");
      std::size_t first_free = 0;
      if (schema.contains("prefixItems")) {
        const json& prefix = schema.at("prefixItems");
        for (std::size_t i = 0; i < prefix.size() && i < v.size(); ++i)
          if (!check(v[i], prefix[i], sp + "/prefixItems/" + std::to_string(i),
                     at + "/" + std::to_string(i), error, local_used))
            return false;
        first_free = prefix.size();
      }
      if (schema.contains("items"))
        for (std::size_t i = first_free; i < v.size(); ++i)
          if (!check(v[i], schema.at("items"), sp + "/items", at + "/" + std::to_string(i), error,
                     local_used))
            return false;
    }
    if (schema.contains("allOf")) {
      const json& all = schema.at("allOf");
      for (std::size_t i = 0; i < all.size(); ++i)
        if (!check(v, all[i], sp + "/allOf/" + std::to_string(i), at, error, local_used)) return false;
    }
    if (schema.contains("oneOf")) {
      const json& options = schema.at("oneOf");
      int matches = 0;
      std::set<std::string> matched_used;
      std::string last_error;
      for (std::size_t i = 0; i < options.size(); ++i) {
        std::set<std::string> branch_used;
        std::string branch_error;
        if (check(v, options[i], sp + "/oneOf/" + std::to_string(i), at, branch_error, branch_used)) {
          ++matches;
          matched_used = std::move(branch_used);
        } else {
          last_error = branch_error;
        }
      }
      if (matches != 1)
        return fail(error, at,
                    matches == 0 ? "matches no oneOf branch (last: " + last_error + ")"
                                 : "matches several oneOf branches");
      local_used.insert(matched_used.begin(), matched_used.end());
    }
    if (schema.contains("not")) {
      std::set<std::string> ignored;
      std::string ignored_error;
      if (check(v, schema.at("not"), sp + "/not", at, ignored_error, ignored))
        return fail(error, at, "matches a `not` schema");
    }
    if (schema.contains("if")) {
      std::set<std::string> ignored;
      std::string ignored_error;
      const bool condition = check(v, schema.at("if"), sp + "/if", at, ignored_error, ignored);
      const char* branch = condition ? "then" : "else";
      if (schema.contains(branch) &&
          !check(v, schema.at(branch), sp + "/" + branch, at, error, local_used))
        return false;
    }
    used.insert(local_used.begin(), local_used.end());
    return true;
  }

  // std::regex is slow to build; each pattern is compiled once.
  const std::regex& compiled(const std::string& pattern) const {
    auto it = patterns_.find(pattern);
    if (it == patterns_.end()) it = patterns_.emplace(pattern, std::regex(pattern)).first;
    return it->second;
  }

  json root_;
  mutable std::map<std::string, std::regex> patterns_;
};

void collect_schema_properties(const json& schema, const std::string& pointer,
                               std::set<std::string>& out) {
  if (schema.is_object()) {
    for (auto it = schema.begin(); it != schema.end(); ++it) {
      const std::string child = pointer + "/" + it.key();
      if (it.key() == "properties") {
        for (auto p = it.value().begin(); p != it.value().end(); ++p) {
          out.insert(child + "/" + p.key());
          collect_schema_properties(p.value(), child + "/" + p.key(), out);
        }
      } else if (it.key() != "if" && it.key() != "not" && it.key() != "else" &&
                 it.key() != "then") {
        // Conditional branches only restrict fields that are listed elsewhere.
        collect_schema_properties(it.value(), child, out);
      }
    }
  } else if (schema.is_array()) {
    for (std::size_t i = 0; i < schema.size(); ++i)
      collect_schema_properties(schema[i], pointer + "/" + std::to_string(i), out);
  }
}

void collect_keywords(const json& schema, bool in_properties, std::set<std::string>& out,
                      std::set<std::string>& refs) {
  if (schema.is_array()) {
    for (const json& item : schema) collect_keywords(item, false, out, refs);
    return;
  }
  if (!schema.is_object()) return;
  for (auto it = schema.begin(); it != schema.end(); ++it) {
    if (in_properties) {  // keys here are property names, values are schemas
      collect_keywords(it.value(), false, out, refs);
      continue;
    }
    out.insert(it.key());
    if (it.key() == "$ref") refs.insert(it.value().get<std::string>());
    if (it.key() == "enum" || it.key() == "const" || it.key() == "required") continue;
    collect_keywords(it.value(), it.key() == "properties" || it.key() == "$defs", out, refs);
  }
}

TEST(JsonSchema, IsDraft202012AndUsesOnlyKeywordsThisTestUnderstands) {
  const json schema = load_schema();
  EXPECT_EQ(schema.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  std::set<std::string> keywords, refs;
  collect_keywords(schema, false, keywords, refs);
  for (const std::string& k : keywords)
    EXPECT_TRUE(kAssertions.count(k) || kAnnotations.count(k)) << "unsupported keyword " << k;
  for (const std::string& ref : refs) {
    ASSERT_EQ(ref.rfind("#/", 0), 0u) << ref;
    EXPECT_TRUE(schema.contains(json::json_pointer(ref.substr(1)))) << "dangling " << ref;
  }
}

std::vector<Diagnostic> sample_diagnostics() {
  Diagnostic with_hint{Severity::warning, "W101", "unknown action `fly`", {3, 6}, "did you mean `dribble`?"};
  Diagnostic plain{Severity::error, "E110", "expected `)`", {9, 9}, ""};
  return {with_hint, plain};
}

// Every generated document, as printed and parsed (real spans), and as generated
// (zero spans), is valid; together they meet every property the schema lists.
TEST(JsonSchema, AcceptsTheJsonOfEveryGeneratedDocumentAndListsNothingUnused) {
  const SchemaValidator validator(load_schema());
  std::set<std::string> used;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const Document generated = testgen::generate_document(seed);
    std::string error;
    ASSERT_TRUE(validator.validate(to_json(generated), "", error, used))
        << "seed " << seed << ": " << error;
    if (seed % 5 == 0) {
      const ParseResult parsed = parse(print(generated));
      ASSERT_TRUE(validator.validate(to_json(parsed.document), "", error, used))
          << "seed " << seed << " (parsed): " << error;
    }
  }
  const std::string text = "(setplay :name x\n  :steps (seq))";
  const SourceMap map(text);
  for (const Diagnostic& d : sample_diagnostics()) {
    std::string error;
    ASSERT_TRUE(validator.validate(to_json(d, map), "/$defs/diagnostic", error, used)) << error;
  }
  std::set<std::string> listed;
  collect_schema_properties(validator.root(), "", listed);
  for (const std::string& property : listed)
    EXPECT_TRUE(used.count(property)) << "the schema lists " << property
                                      << " but no emitted JSON has it";
}

// Single-node JSON validates against its own $defs entry.
TEST(JsonSchema, NodeDefinitionsMatchSingleNodeJson) {
  const SchemaValidator validator(load_schema());
  std::set<std::string> used;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Setplay s = testgen::generate_setplay(seed);
    std::string error;
    ASSERT_TRUE(validator.validate(to_json(s), "/$defs/setplay", error, used)) << error;
    for (const Step& step : s.steps) {
      ASSERT_TRUE(validator.validate(to_json(step), "/$defs/step", error, used)) << error;
      for (const Participant& p : step.participants) {
        ASSERT_TRUE(validator.validate(to_json(p), "/$defs/participant", error, used)) << error;
        ASSERT_TRUE(validator.validate(to_json(p.player), "/$defs/player", error, used)) << error;
        if (p.at) {
          ASSERT_TRUE(validator.validate(to_json(*p.at), "/$defs/region", error, used)) << error;
        }
      }
      for (const Transition& t : step.transitions) {
        ASSERT_TRUE(validator.validate(to_json(t), "/$defs/transition", error, used)) << error;
        if (t.condition) {
          ASSERT_TRUE(validator.validate(to_json(*t.condition), "/$defs/condition", error, used))
              << error;
        }
        for (const Directive& d : t.directives) {
          ASSERT_TRUE(validator.validate(to_json(d), "/$defs/directive", error, used)) << error;
          for (const Action& a : d.actions)
            ASSERT_TRUE(validator.validate(to_json(a), "/$defs/action", error, used)) << error;
        }
      }
    }
  }
}

// The schema and the decoder agree about what is wrong.
struct Rejected {
  const char* name;
  const char* pointer;  // the $defs entry
  const char* json_text;
};

class JsonSchemaRejects : public testing::TestWithParam<Rejected> {};

TEST_P(JsonSchemaRejects, AsDoesTheDecoder) {
  const SchemaValidator validator(load_schema());
  const json j = json::parse(GetParam().json_text);
  std::set<std::string> used;
  std::string error;
  EXPECT_FALSE(validator.validate(j, GetParam().pointer, error, used)) << "schema accepts it";
  const std::string def = GetParam().pointer;
  bool decoded = true;
  if (def == "/$defs/document") decoded = from_json<Document>(j).ok();
  else if (def == "/$defs/point") decoded = from_json<Point>(j).ok();
  else if (def == "/$defs/condition") decoded = from_json<Condition>(j).ok();
  else if (def == "/$defs/action") decoded = from_json<Action>(j).ok();
  else if (def == "/$defs/transition") decoded = from_json<Transition>(j).ok();
  else if (def == "/$defs/player") decoded = from_json<PlayerRef>(j).ok();
  EXPECT_FALSE(decoded) << "decoder accepts it";
}

INSTANTIATE_TEST_SUITE_P(
    Rows, JsonSchemaRejects,
    testing::Values(
        Rejected{"unknown_field", "/$defs/document", R"({"setplays":[],"x":1})"},
        Rejected{"missing_setplays", "/$defs/document", R"({})"},
        Rejected{"bad_name", "/$defs/document", R"({"setplays":[{"name":"two words"}]})"},
        Rejected{"reference_like_a_number", "/$defs/point", R"({"point":"param","name":"9lives"})"},
        Rejected{"negative_wait", "/$defs/document",
                 R"({"setplays":[{"name":"a","steps":[{"id":0,"waitTime":-1}]}]})"},
        Rejected{"ball_with_x", "/$defs/point", R"({"point":"ball","x":1})"},
        Rejected{"xy_without_y", "/$defs/point", R"({"point":"xy","x":1})"},
        Rejected{"arith_bad_op", "/$defs/point",
                 R"({"point":"arith","op":"%","lhs":{"point":"ball"},"rhs":{"point":"ball"}})"},
        Rejected{"compare_without_op", "/$defs/condition", R"({"cond":"compare","subject":"time","value":1})"},
        Rejected{"compare_bad_subject", "/$defs/condition",
                 R"({"cond":"compare","subject":"clock","op":"<","value":1})"},
        Rejected{"playm_without_mode", "/$defs/condition", R"({"cond":"playm"})"},
        Rejected{"unknown_condition", "/$defs/condition", R"({"cond":"maybe"})"},
        Rejected{"unknown_action", "/$defs/action", R"({"action":"fly"})"},
        Rejected{"extension_false", "/$defs/action", R"({"action":"fly","extension":false})"},
        Rejected{"finish_with_target", "/$defs/transition", R"({"kind":"finish","nextStep":1})"},
        Rejected{"next_step_without_target", "/$defs/transition", R"({"kind":"nextStep"})"},
        Rejected{"role_and_team", "/$defs/player", R"({"role":"a","team":"our","number":1})"},
        Rejected{"bad_team", "/$defs/player", R"({"team":"ours","number":1})"},
        Rejected{"hold_with_region", "/$defs/action",
                 R"({"action":"hold","region":{"region":"named","name":"field"}})"},
        Rejected{"pos_without_region", "/$defs/action", R"({"action":"pos"})"},
        Rejected{"bto_with_both", "/$defs/action",
                 R"({"action":"bto","players":[{"role":"a"}],"region":{"region":"named","name":"field"}})"},
        Rejected{"bto_without_target", "/$defs/action", R"({"action":"bto"})"},
        Rejected{"extension_type_alone", "/$defs/action",
                 R"({"action":"chip","extension":true,"type":"high"})"},
        Rejected{"not_with_two", "/$defs/condition",
                 R"({"cond":"not","operands":[{"cond":"true"},{"cond":"true"}]})"},
        Rejected{"compare_with_players", "/$defs/condition",
                 R"({"cond":"compare","subject":"time","op":"<","value":1,"players":[{"role":"a"}]})"},
        Rejected{"ppos_without_region", "/$defs/condition",
                 R"({"cond":"ppos","players":[{"role":"a"}]})"},
        Rejected{"true_with_op", "/$defs/condition", R"({"cond":"true","op":"<"})"},
        Rejected{"region_point_param", "/$defs/document",
                 R"({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"param","name":"P"}}}]}]}]})"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

}  // namespace
}  // namespace setplay
