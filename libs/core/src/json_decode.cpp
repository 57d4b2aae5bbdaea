// The JSON form of the model (docs/json.md), read back: decoding is strict and names the
// JSON path of the first bad field (json_encode.cpp writes it).
#include "setplay/core/json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "setplay/core/vocabulary.hpp"
#include "setplay/support/json_pointer.hpp"
#include "structure_fields.hpp"
#include "text_rules.hpp"

namespace setplay {

using nlohmann::json;

namespace {

using SF = structure::Field;
// The JSON key of a structural node's field (structure_fields.hpp).
constexpr std::string_view key(SF field) { return structure::json_key(field); }

// "a, b or c" from a vocabulary list, for messages.
std::string joined(std::span<const std::string_view> items, std::string_view separator,
                   std::string_view last_separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? last_separator : separator;
    out += items[i];
  }
  return out;
}

// ===================================================================== decoding
// Thrown inside this file only and turned into a Failure at the public boundary.
struct DecodeFailure {
  std::string path;
  std::string message;
};

// Where the decoder is, as a chain of segments on the stack: a child costs no string
// work, and the JSON Pointer text is built only when an error is reported. (Copying the
// parent's text into every child made deep documents quadratic.) A Path must not outlive
// the Path it was made from; every one here lives for one call.
class Path {
 public:
  Path() = default;
  Path child(std::string_view key) const { return Path(this, key, 0, false); }
  Path child(std::size_t index) const { return Path(this, {}, index, true); }

  // Objects entered on the way here, counted by ObjectReader against kMaxJsonObjectDepth.
  std::size_t objects() const { return objects_; }
  void enter_object() { ++objects_; }

  std::string str() const {
    std::vector<const Path*> chain;
    for (const Path* p = this; p && p->parent_; p = p->parent_) chain.push_back(p);
    std::string out;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      out += '/';
      if ((*it)->is_index_)
        out += std::to_string((*it)->index_);
      else
        append_pointer_token(out, (*it)->key_);
    }
    return out;
  }

 private:
  Path(const Path* parent, std::string_view key, std::size_t index, bool is_index)
      : parent_(parent), key_(key), index_(index), is_index_(is_index),
        objects_(parent->objects_) {}

  const Path* parent_ = nullptr;
  std::string_view key_;
  std::size_t index_ = 0;
  bool is_index_ = false;
  std::size_t objects_ = 0;
};

[[noreturn]] void fail(const Path& path, std::string message) {
  throw DecodeFailure{path.str(), std::move(message)};
}

Path child(const Path& path, std::string_view key) { return path.child(key); }
Path child(const Path& path, std::size_t index) { return path.child(index); }

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number with a fraction";
    default: return "something else";
  }
}

[[noreturn]] void fail_type(const Path& path, const json& j, std::string_view expected) {
  fail(path, "expected " + std::string(expected) + ", got " + type_name(j));
}

// Reads one JSON object: every field read is ticked off, and `finish` rejects the rest.
class ObjectReader {
 public:
  ObjectReader(const json& j, const Path& path) : json_(j), path_(path) {
    if (!j.is_object()) fail_type(path_, j, "an object");
    // Decoding recurses once per object: bounded like the parser's parentheses.
    path_.enter_object();
    if (path_.objects() > kMaxJsonObjectDepth)
      fail(path_, "nested deeper than " + std::to_string(kMaxJsonObjectDepth) + " objects");
  }

  // `key` is a literal or a row of a static table: seen_ keeps a view of it.
  const json* optional(std::string_view key) {
    seen_.push_back(key);
    auto it = json_.find(key);
    return it == json_.end() ? nullptr : &*it;
  }
  const json& required(std::string_view key) {
    const json* j = optional(key);
    if (!j) fail(child(path_, key), "missing required field");
    return *j;
  }
  Path at(std::string_view key) const { return child(path_, key); }
  const Path& path() const { return path_; }

  void finish() const {
    for (auto it = json_.begin(); it != json_.end(); ++it)
      if (std::find(seen_.begin(), seen_.end(), it.key()) == seen_.end())
        fail(child(path_, it.key()), "unknown field");
  }

 private:
  const json& json_;
  Path path_;
  std::vector<std::string_view> seen_;  // the keys asked for: literals, a dozen at most
};

std::string read_string(const json& j, const Path& path) {
  if (!j.is_string()) fail_type(path, j, "a string");
  return j.get<std::string>();
}

bool read_bool(const json& j, const Path& path) {
  if (!j.is_boolean()) fail_type(path, j, "a boolean");
  return j.get<bool>();
}

// nlohmann reads an integer beyond 64 bits (99999999999999999999) as a double: say it is
// too large rather than "a number with a fraction".
bool is_huge_integer(const json& j) {
  if (!j.is_number_float()) return false;
  const double v = j.get<double>();
  return std::isfinite(v) && v == std::floor(v) && std::fabs(v) >= 9.2e18;
}

std::uint32_t read_uint32(const json& j, const Path& path) {
  if (is_huge_integer(j)) fail(path, "expected an unsigned integer below 2^32, got a larger one");
  const bool non_negative_integer =
      j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0);
  if (!non_negative_integer) fail_type(path, j, "an unsigned integer");
  const auto value = j.get<std::uint64_t>();
  if (value > std::numeric_limits<std::uint32_t>::max())
    fail(path, "expected an unsigned integer below 2^32, got " + std::to_string(value));
  return static_cast<std::uint32_t>(value);
}

std::int64_t read_int64(const json& j, const Path& path) {
  if (is_huge_integer(j)) fail(path, "integer out of range");
  if (j.is_number_unsigned()) {
    if (j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      fail(path, "integer out of range");
    return static_cast<std::int64_t>(j.get<std::uint64_t>());
  }
  if (!j.is_number_integer()) fail_type(path, j, "an integer");
  return j.get<std::int64_t>();
}

// What the text can carry: the printer writes these verbatim, so a value the parser
// would read differently is refused here rather than silently changed there.
using text_rules::is_name_char;

bool is_word(std::string_view s, bool version) {
  if (s.empty()) return false;
  for (char c : s)
    if (!is_name_char(c) && !(version && (c == '.' || c == '+'))) return false;
  return true;
}

// The `:comment ( ... )` text the way the parser reads it (trimmed, whitespace runs one
// space), so that a decoded comment prints and reads back unchanged.
using text_rules::normalized_free_text;

// Names: roles, parameters, setplays, regions, variables, extension heads; the parser
// reads every one with text_rules::is_name, `3x` and `-` included.
std::string read_name(const json& j, const Path& path) {
  std::string s = read_string(j, path);
  if (!text_rules::is_name(s))
    fail(path, "`" + s + "` is not a name (letters, digits, _ and -)");
  return s;
}

// A parameter named where a number or a point may stand is written bare, so it must not
// start like a number (`3x` there reads as a bad number).
std::string read_reference_name(const json& j, const Path& path) {
  std::string s = read_name(j, path);
  if (text_rules::looks_numeric(s))
    fail(path, "`" + s + "` starts like a number, so it cannot stand for a parameter here");
  return s;
}

// Single words: play modes and pass types (letters, digits, _ and -).
std::string read_word(const json& j, const Path& path) {
  std::string s = read_string(j, path);
  if (!is_word(s, false)) fail(path, "`" + s + "` is not a single word (letters, digits, _ and -)");
  return s;
}

std::string read_version(const json& j, const Path& path) {
  std::string s = read_string(j, path);
  if (!is_word(s, true)) fail(path, "`" + s + "` is not a single token (letters, digits, _ - . +)");
  return s;
}

std::string read_line_text(const json& j, const Path& path, bool parentheses_allowed) {
  std::string s = read_string(j, path);
  for (char c : s) {
    if (c == '\0') fail(path, "text must not contain NUL");
    if (c == '\n' || c == '\r') fail(path, "text must stay on one line");
    if (!parentheses_allowed && c == ')') fail(path, "text must not contain `)`");
  }
  return s;
}

template <class F>
void read_array(const json* j, const Path& path, F each) {
  if (!j) return;  // an absent list is an empty list
  if (!j->is_array()) fail_type(path, *j, "an array");
  for (std::size_t i = 0; i < j->size(); ++i) each((*j)[i], child(path, i));
}

Span read_span(ObjectReader& r) {
  const json* j = r.optional("span");
  if (!j) return {};
  const Path path = r.at("span");
  if (!j->is_array() || j->size() != 2) fail(path, "expected [begin, end]");
  Span s{read_uint32((*j)[0], child(path, 0)), read_uint32((*j)[1], child(path, 1))};
  if (s.end < s.begin) fail(path, "end lies before begin");
  return s;
}

Comment decode_comment(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Comment c;
  c.text = read_line_text(r.required("text"), r.at("text"), true);
  c.span = read_span(r);
  r.finish();
  return c;
}

std::vector<Comment> decode_comments(ObjectReader& r, const char* key) {
  std::vector<Comment> out;
  read_array(r.optional(key), r.at(key),
             [&](const json& j, const Path& p) { out.push_back(decode_comment(j, p)); });
  return out;
}

Number decode_number(const json& j, const Path& path) {
  if (j.is_number()) {
    const double value = j.get<double>();
    // A tree built in memory can hold inf or NaN, which no text can carry.
    if (!std::isfinite(value)) fail(path, "expected a finite number");
    return Number{value, {}};
  }
  if (!j.is_object()) fail_type(path, j, "a number or {\"param\": NAME}");
  ObjectReader r(j, path);
  Number n;
  n.param = read_reference_name(r.required("param"), r.at("param"));
  r.finish();
  return n;
}

PlayerRef decode_player(const json& j, const Path& path) {
  ObjectReader r(j, path);
  PlayerRef p;
  if (const json* role = r.optional("role")) {
    p.role = read_name(*role, r.at("role"));
  } else {
    const std::string team = read_string(r.required("team"), r.at("team"));
    if (team == "our")
      p.team = Team::our;
    else if (team == "opp")
      p.team = Team::opp;
    else
      fail(r.at("team"), "expected \"our\" or \"opp\", got \"" + team + "\"");
    p.number = read_uint32(r.required("number"), r.at("number"));
  }
  p.span = read_span(r);
  r.finish();
  return p;
}

std::vector<PlayerRef> decode_players(ObjectReader& r, std::string_view key) {
  std::vector<PlayerRef> out;
  read_array(r.optional(key), r.at(key),
             [&](const json& j, const Path& p) { out.push_back(decode_player(j, p)); });
  return out;
}

Point decode_point(const json& j, const Path& path);

Box<Point> decode_point_box(ObjectReader& r, const char* key) {
  return Box<Point>(decode_point(r.required(key), r.at(key)));
}

Point decode_point(const json& j, const Path& path) {
  ObjectReader r(j, path);
  const std::string kind = read_string(r.required("point"), r.at("point"));
  Point pt;
  if (kind == "xy") {
    pt.value = PointXY{decode_number(r.required("x"), r.at("x")),
                       decode_number(r.required("y"), r.at("y"))};
  } else if (kind == "ball") {
    pt.value = PointBall{};
  } else if (kind == "player") {
    pt.value = PointOfPlayer{decode_player(r.required("player"), r.at("player"))};
  } else if (kind == "rel") {
    PointRelative v;
    v.x = decode_number(r.required("x"), r.at("x"));
    v.y = decode_number(r.required("y"), r.at("y"));
    v.origin = decode_point_box(r, "origin");
    pt.value = std::move(v);
  } else if (kind == "var") {
    PointVariable v;
    v.name = read_name(r.required("name"), r.at("name"));
    if (const json* value = r.optional("value")) v.value = Box<Point>(decode_point(*value, r.at("value")));
    pt.value = std::move(v);
  } else if (kind == "param") {
    pt.value = PointParam{read_reference_name(r.required("name"), r.at("name"))};
  } else if (kind == "arith") {
    PointArithmetic v;
    const std::string op = read_string(r.required("op"), r.at("op"));
    if (op != "+" && op != "-" && op != "*" && op != "/")
      fail(r.at("op"), "expected one of + - * /, got \"" + op + "\"");
    v.op = op[0];
    v.lhs = decode_point_box(r, "lhs");
    v.rhs = decode_point_box(r, "rhs");
    pt.value = std::move(v);
  } else {
    fail(r.at("point"), "unknown point kind \"" + kind + "\" (xy ball player rel var param arith)");
  }
  pt.span = read_span(r);
  r.finish();
  return pt;
}

std::vector<Point> decode_points(ObjectReader& r, const char* key) {
  std::vector<Point> out;
  read_array(&r.required(key), r.at(key),
             [&](const json& j, const Path& p) { out.push_back(decode_point(j, p)); });
  return out;
}

Region decode_region(const json& j, const Path& path) {
  ObjectReader r(j, path);
  const std::string kind = read_string(r.required("region"), r.at("region"));
  Region region;
  if (kind == "point") {
    Point point = decode_point(r.required("point"), r.at("point"));
    // The text of a parameter point is a bare name, which reads back as a region parameter.
    if (std::holds_alternative<PointParam>(point.value))
      fail(r.at("point"), "a parameter name as a region is {\"region\": \"param\", \"name\": ...}");
    region.value = std::move(point);
  } else if (kind == "named") {
    region.value = RegionNamed{read_name(r.required("name"), r.at("name"))};
  } else if (kind == "var") {
    RegionVariable v;
    v.name = read_name(r.required("name"), r.at("name"));
    if (const json* value = r.optional("value"))
      v.value = Box<Region>(decode_region(*value, r.at("value")));
    region.value = std::move(v);
  } else if (kind == "param") {
    region.value = RegionParam{read_reference_name(r.required("name"), r.at("name"))};
  } else if (kind == "arc") {
    Arc a;
    a.center = decode_point(r.required("center"), r.at("center"));
    a.radius_small = decode_number(r.required("radiusSmall"), r.at("radiusSmall"));
    a.radius_large = decode_number(r.required("radiusLarge"), r.at("radiusLarge"));
    a.angle_begin = decode_number(r.required("angleBegin"), r.at("angleBegin"));
    a.angle_span = decode_number(r.required("angleSpan"), r.at("angleSpan"));
    region.value = std::move(a);
  } else if (kind == "triang") {
    region.value = Triangle{decode_points(r, "points")};
  } else if (kind == "rec") {
    region.value = Rectangle{decode_points(r, "points")};
  } else {
    fail(r.at("region"),
         "unknown region kind \"" + kind + "\" (point named var param arc triang rec)");
  }
  region.span = read_span(r);
  r.finish();
  return region;
}

AttentionObject decode_object(const json& j, const Path& path) {
  ObjectReader r(j, path);
  const std::string kind = read_string(r.required("object"), r.at("object"));
  AttentionObject o;
  if (kind == "ball") {
    o.kind = AttentionObject::Kind::ball;
  } else if (kind == "oppGoal") {
    o.kind = AttentionObject::Kind::opp_goal;
  } else if (kind == "ownGoal") {
    o.kind = AttentionObject::Kind::own_goal;
  } else if (kind == "player") {
    o.kind = AttentionObject::Kind::player;
    o.player = decode_player(r.required("player"), r.at("player"));
  } else {
    fail(r.at("object"), "unknown object \"" + kind + "\" (ball oppGoal ownGoal player)");
  }
  o.span = read_span(r);
  r.finish();
  return o;
}

// The head and the extension flag together decide the kind; an extension may not take
// a known head, or its text would read back as the known kind.
template <class Kind, class Find>
Kind decode_head(ObjectReader& r, const char* key, std::string& name, Kind extension,
                 const char* what, Find find) {
  const Path head_path = r.at(key);
  bool is_extension = false;
  if (const json* flag = r.optional("extension")) {
    is_extension = read_bool(*flag, r.at("extension"));
    if (!is_extension) fail(r.at("extension"), "write true or leave the field out");
  }
  if (is_extension) {
    name = read_name(r.required(key), head_path);
    if (name == "list")  // `(list)` would read back as a list, not as this extension
      fail(head_path, "`list` cannot be an extension's name");
    if (find(name))
      fail(head_path, "`" + name + "` is a known " + what + ", not an extension");
    return extension;
  }
  name = read_string(r.required(key), head_path);
  auto kind = find(name);
  if (!kind)
    fail(head_path, "unknown " + std::string(what) + " \"" + name +
                        "\" (an extension needs \"extension\": true)");
  return *kind;
}

// The argument rules the parser enforces, checked here too, so that every decoded
// node prints as text the parser reads back. `present` lists the fields given.
struct ShapeRule {
  std::vector<std::string_view> allowed;
  std::vector<std::string_view> all_of;      // each needed
  std::vector<std::string_view> exactly_one;  // one of these, not several
  std::vector<std::string_view> at_most_one;
};

using Presence = std::vector<std::pair<std::string_view, bool>>;

// The rule of a shape's row: its keys, the one-of group, and what is needed. A list that
// may be written empty (seq's actions) and what is checked where it is read (a `not`'s
// one operand, a comparison's subject) are not needed here.
template <class Shape, class Info>
ShapeRule rule_of(const Shape& shape, Info&& info_of) {
  ShapeRule rule;
  for (const auto& p : shape.arguments()) {
    const auto& info = info_of(p.argument);
    rule.allowed.push_back(info.json_key);
    if (p.either) {
      (p.required ? rule.exactly_one : rule.at_most_one).push_back(info.json_key);
    } else if (p.required && info.value != ArgumentValue::actions && info.value != ArgumentValue::condition &&
               info.value != ArgumentValue::comparison) {
      rule.all_of.push_back(info.json_key);
    }
  }
  return rule;
}

// Which JSON keys a node gives, from its kind's argument rows; two arguments that share
// a key (`:from` and `:players`, `:y` and a positional number) give it once.
template <class Rows, class Node>
Presence presence_of(const Rows& rows, const Node& node) {
  Presence present;
  for (const auto& info : rows) {
    const bool given = has_argument(node, info.argument);
    auto same_key = std::find_if(present.begin(), present.end(),
                                 [&](const auto& entry) { return entry.first == info.json_key; });
    if (same_key == present.end()) present.emplace_back(info.json_key, given);
    else same_key->second = same_key->second || given;
  }
  return present;
}

void check_shape(const ObjectReader& r, const std::string& head, const Presence& present,
                 const ShapeRule& rule) {
  const auto has = [&](std::string_view key) {
    for (const auto& [k, p] : present)
      if (k == key) return p;
    return false;
  };
  // The keys are the rule's literals: the path may keep a view of them (a temporary
  // std::string here left the path pointing at freed bytes, seen under ASan).
  const auto at = [&](std::string_view key) { return r.path().child(key); };
  for (const auto& [key, is_present] : present) {
    if (!is_present) continue;
    bool ok = false;
    for (std::string_view a : rule.allowed) ok = ok || key == a;
    if (!ok) fail(at(key), "`" + head + "` takes no `" + std::string(key) + "`");
  }
  for (std::string_view key : rule.all_of)
    if (!has(key)) fail(at(key), "`" + head + "` needs `" + std::string(key) + "`");
  const auto names = [](const std::vector<std::string_view>& keys) {
    std::string out;
    for (std::size_t i = 0; i < keys.size(); ++i)
      out += std::string(i == 0 ? "" : " or ") + "`" + std::string(keys[i]) + "`";
    return out;
  };
  const auto count = [&](const std::vector<std::string_view>& keys) {
    int n = 0;
    for (std::string_view key : keys) n += has(key) ? 1 : 0;
    return n;
  };
  if (!rule.exactly_one.empty()) {
    const int n = count(rule.exactly_one);
    if (n == 0) fail(r.path(), "`" + head + "` needs " + names(rule.exactly_one));
    if (n > 1) fail(r.path(), "`" + head + "` takes " + names(rule.exactly_one) + ", not several");
  }
  if (!rule.at_most_one.empty() && count(rule.at_most_one) > 1)
    fail(r.path(), "`" + head + "` takes " + names(rule.at_most_one) + ", not several");
}

// An extension's `type` only with one of its `either` group, as the parser's
// check_extension_pairs has it (the rule of the row cannot say "only with").
template <class Node>
void check_extension_type(const ObjectReader& r, const Node& node) {
  if (node.type && !node.region && node.players.empty())
    fail(r.at("type"), "an extension takes `type` only with `region` or `players`");
}

// The rule comes from the kind's row in vocabulary.hpp, as a condition's does.
void check_action_shape(const ObjectReader& r, const Action& a) {
  const Presence present = presence_of(action_arguments(), a);
  const ActionShape& shape = action_shape(a.kind);
  const ShapeRule rule = rule_of(shape, action_argument);
  const std::string head = a.kind == ActionKind::extension ? a.name : std::string(shape.name);
  check_shape(r, head, present, rule);
  if (a.kind == ActionKind::extension) check_extension_type(r, a);
}

// The rule comes from the kind's row in vocabulary.hpp. A `not`'s one operand and a
// comparison's subject are checked where they are read, with their own messages.
void check_condition_shape(const ObjectReader& r, const Condition& c, const std::string& head) {
  const Presence present = presence_of(condition_arguments(), c);
  const ShapeRule rule = rule_of(condition_shape(c.kind), condition_argument);
  check_shape(r, head, present, rule);
  if (condition_shape(c.kind).takes(ConditionArgument::operand) && c.operands.size() != 1)
    fail(r.at("operands"), "`" + head + "` takes exactly one operand");
  if (c.kind == ConditionKind::extension) check_extension_type(r, c);
}

Action decode_action(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Action a;
  a.kind = decode_head(r, "action", a.name, ActionKind::extension, "action",
                       [](const std::string& n) -> std::optional<ActionKind> {
                         if (const ActionShape* s = find_action(n)) return s->kind;
                         return std::nullopt;
                       });
  if (const json* region = r.optional("region"))
    a.region = Box<Region>(decode_region(*region, r.at("region")));
  a.players = decode_players(r, "players");
  if (const json* type = r.optional("type")) a.type = read_word(*type, r.at("type"));
  read_array(r.optional("objects"), r.at("objects"), [&](const json& o, const Path& p) {
    a.objects.push_back(decode_object(o, p));
  });
  if (const json* value = r.optional("value")) a.value = decode_number(*value, r.at("value"));
  read_array(r.optional("actions"), r.at("actions"), [&](const json& sub, const Path& p) {
    a.actions.push_back(decode_action(sub, p));
  });
  a.span = read_span(r);
  r.finish();
  check_action_shape(r, a);
  return a;
}

Condition decode_condition(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Condition c;
  std::string head;
  c.kind = decode_head(r, "cond", head, ConditionKind::extension, "condition",
                       [](const std::string& n) -> std::optional<ConditionKind> {
                         if (const ConditionShape* s = find_condition_json(n)) return s->kind;
                         // A compare subject is no extension head either: `(time > 100)`.
                         if (find_condition(n)) return ConditionKind::compare;
                         return std::nullopt;
                       });
  if (c.kind == ConditionKind::compare && head != "compare")
    fail(r.at("cond"), "a comparison is written \"cond\": \"compare\" with \"subject\": \"" +
                           head + "\"");
  if (c.kind != ConditionKind::compare) c.name = head;
  c.players = decode_players(r, "players");
  c.to_players = decode_players(r, "to");
  if (const json* region = r.optional("region"))
    c.region = Box<Region>(decode_region(*region, r.at("region")));
  if (const json* min = r.optional("min")) c.min = read_uint32(*min, r.at("min"));
  if (const json* max = r.optional("max")) c.max = read_uint32(*max, r.at("max"));
  if (const json* mode = r.optional("playMode")) c.play_mode = read_word(*mode, r.at("playMode"));
  if (c.kind == ConditionKind::playm && c.play_mode.empty())
    fail(r.at("playMode"), "missing required field");
  const bool is_compare = c.kind == ConditionKind::compare;
  const auto read_compare_field = [&](const char* key) -> const json* {
    return is_compare ? &r.required(key) : r.optional(key);
  };
  if (const json* subject = read_compare_field("subject")) {
    c.subject = read_string(*subject, r.at("subject"));
    if (is_compare) {
      const auto subjects = compare_subjects();
      if (std::find(subjects.begin(), subjects.end(), c.subject) == subjects.end())
        fail(r.at("subject"), "expected " + joined(subjects, ", ", " or ") + ", got \"" +
                                  c.subject + "\"");
    }
  }
  if (is_compare) c.name = c.subject;  // the head as the text writes it: `(time > 100)`
  if (const json* op = read_compare_field("op")) {
    const std::string text = read_string(*op, r.at("op"));
    const auto parsed = parse_compare_op(text);
    if (!parsed)
      fail(r.at("op"), "expected one of " + joined(compare_ops(), " ", " ") + ", got \"" + text + "\"");
    c.op = *parsed;
  }
  if (const json* value = read_compare_field("value")) c.operand = read_int64(*value, r.at("value"));
  if (!is_compare)
    for (const char* key : {"op", "value"})
      if (j.contains(key)) fail(r.at(key), "`" + head + "` takes no `" + key + "`");
  if (const json* type = r.optional("type")) c.type = read_word(*type, r.at("type"));
  read_array(r.optional("operands"), r.at("operands"),
             [&](const json& sub, const Path& p) {
               c.operands.push_back(decode_condition(sub, p));
             });
  c.span = read_span(r);
  r.finish();
  check_condition_shape(r, c, head);
  return c;
}

Directive decode_directive(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Directive d;
  const std::string kind = read_string(r.required("kind"), r.at("kind"));
  if (kind == "do")
    d.forbid = false;
  else if (kind == "dont")
    d.forbid = true;
  else
    fail(r.at("kind"), "expected \"do\" or \"dont\", got \"" + kind + "\"");
  d.players = decode_players(r, key(SF::directive_players));
  read_array(r.optional(key(SF::directive_actions)), r.at(key(SF::directive_actions)), [&](const json& a, const Path& p) {
    d.actions.push_back(decode_action(a, p));
  });
  d.span = read_span(r);
  r.finish();
  return d;
}

Transition decode_transition(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Transition t;
  const std::string kind = read_string(r.required("kind"), r.at("kind"));
  if (kind == "nextStep") {
    t.kind = TransitionKind::next_step;
    t.next_step = read_uint32(r.required(key(SF::transition_id)), r.at(key(SF::transition_id)));
  } else if (kind == "finish") {
    t.kind = TransitionKind::finish;
  } else if (kind == "abort") {
    t.kind = TransitionKind::abort;
  } else {
    fail(r.at("kind"), "expected \"nextStep\", \"finish\" or \"abort\", got \"" + kind + "\"");
  }
  if (const json* c = r.optional(key(SF::transition_condition)))
    t.condition = decode_condition(*c, r.at(key(SF::transition_condition)));
  read_array(r.optional(key(SF::transition_directives)), r.at(key(SF::transition_directives)),
             [&](const json& d, const Path& p) {
               t.directives.push_back(decode_directive(d, p));
             });
  t.comments = decode_comments(r, "comments");
  t.span = read_span(r);
  r.finish();
  return t;
}

Participant decode_participant(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Participant p;
  p.player = decode_player(r.required("player"), r.at("player"));
  if (const json* at = r.optional("at")) p.at = decode_region(*at, r.at("at"));
  p.span = read_span(r);
  r.finish();
  return p;
}

Step decode_step(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Step s;
  s.id = read_uint32(r.required(key(SF::step_id)), r.at(key(SF::step_id)));
  if (const json* w = r.optional(key(SF::step_wait))) s.wait_time = read_uint32(*w, r.at(key(SF::step_wait)));
  if (const json* a = r.optional(key(SF::step_abort))) s.abort_time = read_uint32(*a, r.at(key(SF::step_abort)));
  read_array(r.optional(key(SF::step_participants)), r.at(key(SF::step_participants)),
             [&](const json& p, const Path& at) {
               s.participants.push_back(decode_participant(p, at));
             });
  if (const json* c = r.optional(key(SF::step_condition)))
    s.condition = decode_condition(*c, r.at(key(SF::step_condition)));
  if (const json* lead = r.optional(key(SF::step_lead)))
    s.lead_player = decode_player(*lead, r.at(key(SF::step_lead)));
  read_array(r.optional(key(SF::step_transitions)), r.at(key(SF::step_transitions)),
             [&](const json& t, const Path& at) {
               s.transitions.push_back(decode_transition(t, at));
             });
  s.comments = decode_comments(r, "comments");
  s.span = read_span(r);
  r.finish();
  return s;
}

Parameter decode_parameter(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Parameter p;
  p.name = read_name(r.required("name"), r.at("name"));
  const std::string type = read_string(r.required("type"), r.at("type"));
  const std::optional<ParamType> known = kParamTypeNames.parse(type);
  if (!known) fail(r.at("type"), "expected " + kParamTypeNames.list(" or ") + ", got \"" + type + "\"");
  p.type = *known;
  p.span = read_span(r);
  r.finish();
  return p;
}

Setplay decode_setplay(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Setplay s;
  s.name = read_name(r.required(key(SF::setplay_name)), r.at(key(SF::setplay_name)));
  if (const json* id = r.optional(key(SF::setplay_id))) s.id = read_uint32(*id, r.at(key(SF::setplay_id)));
  if (const json* inv = r.optional(key(SF::setplay_invertible)))
    s.invertible = read_bool(*inv, r.at(key(SF::setplay_invertible)));
  if (const json* v = r.optional(key(SF::setplay_version)))
    s.version = read_version(*v, r.at(key(SF::setplay_version)));
  if (const json* c = r.optional(key(SF::setplay_comment)))
    s.comment = normalized_free_text(read_line_text(*c, r.at(key(SF::setplay_comment)), false));
  read_array(r.optional(key(SF::setplay_parameters)), r.at(key(SF::setplay_parameters)),
             [&](const json& p, const Path& at) {
               s.parameters.push_back(decode_parameter(p, at));
             });
  s.players = decode_players(r, key(SF::setplay_players));
  if (const json* c = r.optional(key(SF::setplay_abort)))
    s.abort_condition = decode_condition(*c, r.at(key(SF::setplay_abort)));
  read_array(r.optional(key(SF::setplay_steps)), r.at(key(SF::setplay_steps)), [&](const json& st, const Path& at) {
    s.steps.push_back(decode_step(st, at));
  });
  s.comments = decode_comments(r, "comments");
  s.trailing_comments = decode_comments(r, "trailingComments");
  s.span = read_span(r);
  r.finish();
  return s;
}

Document decode_document(const json& j, const Path& path) {
  ObjectReader r(j, path);
  Document d;
  read_array(&r.required("setplays"), r.at("setplays"),
             [&](const json& s, const Path& at) {
               d.setplays.push_back(decode_setplay(s, at));
             });
  d.trailing_comments = decode_comments(r, "trailingComments");
  r.finish();
  // As a setplay file (E111): the text form has no empty document, so that what
  // decodes prints to text that parses (issue 23).
  if (d.setplays.empty()) fail(r.at("setplays"), "a document holds at least one setplay");
  return d;
}

// All public decoders share this.
template <class Node, class Decode>
Result<Node> decode_node(const json& j, Decode decode) {
  try {
    return decode(j, Path());
  } catch (const DecodeFailure& failure) {
    return Failure{failure.message, failure.path};
  } catch (const json::exception& e) {  // not expected: every access is checked first
    return Failure{e.what(), ""};
  }
}


}  // namespace

template <> Result<Document> from_json<Document>(const json& j) { return decode_node<Document>(j, decode_document); }
template <> Result<Setplay> from_json<Setplay>(const json& j) { return decode_node<Setplay>(j, decode_setplay); }
template <> Result<Step> from_json<Step>(const json& j) { return decode_node<Step>(j, decode_step); }
template <> Result<Transition> from_json<Transition>(const json& j) {
  return decode_node<Transition>(j, decode_transition);
}
template <> Result<Directive> from_json<Directive>(const json& j) {
  return decode_node<Directive>(j, decode_directive);
}
template <> Result<Participant> from_json<Participant>(const json& j) {
  return decode_node<Participant>(j, decode_participant);
}
template <> Result<Action> from_json<Action>(const json& j) { return decode_node<Action>(j, decode_action); }
template <> Result<Condition> from_json<Condition>(const json& j) {
  return decode_node<Condition>(j, decode_condition);
}
template <> Result<Region> from_json<Region>(const json& j) { return decode_node<Region>(j, decode_region); }
template <> Result<Point> from_json<Point>(const json& j) { return decode_node<Point>(j, decode_point); }
template <> Result<PlayerRef> from_json<PlayerRef>(const json& j) { return decode_node<PlayerRef>(j, decode_player); }

}  // namespace setplay
