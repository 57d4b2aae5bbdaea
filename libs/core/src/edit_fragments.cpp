// The edit commands whose value is a node (setplay/core/edit.hpp): a condition, a directive
// or an action, given as a fragment of text or in structured form and read as the parser
// reads it; and ReplaceNode, a node of any kind put where one begins at a byte offset.
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "edit_command.hpp"
#include "setplay/core/new_node.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::edit::detail {

// --------------------------------------------------------------- fragments
namespace {

// A fragment is parsed inside a minimal setplay; its own span must then be the whole
// fragment, so that text like `(true)) (x` cannot reach outside the node.
constexpr std::string_view kStepHead =
    "(setplay :name fragment :invertible false :steps (seq (step :id 0 :waitTime 0 "
    ":abortTime 0 ";

std::string_view trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

Outcome<Document> parse_wrapped(std::string_view what, std::string_view fragment,
                                const std::string& prefix, std::string_view suffix) {
  std::string text = prefix;
  text += fragment;
  text += suffix;
  ParseResult parsed = parse(text);
  for (const Diagnostic& d : parsed.diagnostics) {
    if (d.severity != Severity::error) continue;
    const std::uint32_t at = d.span.begin > prefix.size()
                                 ? d.span.begin - static_cast<std::uint32_t>(prefix.size())
                                 : 0;
    return Failure{std::string(what) + " fragment, column " +
                   num(std::min<std::uint32_t>(at, static_cast<std::uint32_t>(fragment.size())) +
                       1) +
                   ": " + d.message};
  }
  return std::move(parsed.document);
}

Outcome<Condition> parse_condition(std::string_view source) {
  const std::string_view fragment = trimmed(source);
  if (fragment.empty()) return Failure{"the condition fragment is empty"};
  const std::string prefix = std::string(kStepHead) + ":condition ";
  auto doc = parse_wrapped("condition", fragment, prefix, ")))");
  if (auto* f = std::get_if<Failure>(&doc)) return *f;
  Document& d = std::get<Document>(doc);
  if (d.setplays.size() != 1 || d.setplays[0].steps.size() != 1 ||
      !d.setplays[0].steps[0].condition)
    return Failure{"the condition fragment is not one condition"};
  Condition c = *d.setplays[0].steps[0].condition;
  if (c.span.begin != prefix.size() || c.span.end != prefix.size() + fragment.size())
    return Failure{"the condition fragment must be exactly one condition, `(...)`"};
  return c;
}

Outcome<Directive> parse_directive(std::string_view source) {
  const std::string_view fragment = trimmed(source);
  if (fragment.empty()) return Failure{"the directive fragment is empty"};
  const std::string prefix = std::string(kStepHead) + ":transitions (list (finish :directives (list ";
  auto doc = parse_wrapped("directive", fragment, prefix, "))))))");
  if (auto* f = std::get_if<Failure>(&doc)) return *f;
  Document& d = std::get<Document>(doc);
  if (d.setplays.size() != 1 || d.setplays[0].steps.size() != 1 ||
      d.setplays[0].steps[0].transitions.size() != 1 ||
      d.setplays[0].steps[0].transitions[0].directives.size() != 1)
    return Failure{"the directive fragment is not one directive"};
  Directive r = d.setplays[0].steps[0].transitions[0].directives[0];
  if (r.span.begin != prefix.size() || r.span.end != prefix.size() + fragment.size())
    return Failure{"the directive fragment must be exactly one `(do ...)` or `(dont ...)`"};
  return r;
}

// An action fragment, parsed inside a directive as the directive's one action.
Outcome<Action> parse_action(std::string_view source) {
  const std::string_view fragment = trimmed(source);
  if (fragment.empty()) return Failure{"the action fragment is empty"};
  const std::string prefix = std::string(kStepHead) +
                             ":transitions (list (finish :directives (list (do :players (list p) "
                             ":actions (list ";
  auto doc = parse_wrapped("action", fragment, prefix, "))))))))");
  if (auto* f = std::get_if<Failure>(&doc)) return *f;
  const Document& d = std::get<Document>(doc);
  if (d.setplays.size() != 1 || d.setplays[0].steps.size() != 1 ||
      d.setplays[0].steps[0].transitions.size() != 1 ||
      d.setplays[0].steps[0].transitions[0].directives.size() != 1 ||
      d.setplays[0].steps[0].transitions[0].directives[0].actions.size() != 1)
    return Failure{"the action fragment is not one action"};
  Action a = d.setplays[0].steps[0].transitions[0].directives[0].actions[0];
  if (a.span.begin != prefix.size() || a.span.end != prefix.size() + fragment.size())
    return Failure{"the action fragment must be exactly one action, `(...)`"};
  return a;
}

}  // namespace

// A structured node is taken as the parser would read its print: what the text will say.
Outcome<Condition> resolve(const Source<Condition>& source) {
  if (const auto* text = std::get_if<std::string>(&source)) return parse_condition(*text);
  return parse_condition(print(std::get<Condition>(source)));
}
Outcome<Directive> resolve(const Source<Directive>& source) {
  if (const auto* text = std::get_if<std::string>(&source)) return parse_directive(*text);
  return parse_directive(print(std::get<Directive>(source)));
}
Outcome<Action> resolve(const Source<Action>& source) {
  if (const auto* text = std::get_if<std::string>(&source)) return parse_action(*text);
  return parse_action(print(std::get<Action>(source)));
}

// ----------------------------------------------------------- every node, mutable
namespace {

// Calls visit(node) for every node with a span below (and including) the argument.
template <class Visit>
void every_node(PlayerRef& p, Visit&& visit) {
  visit(p);
}
template <class Visit>
void every_node(Point& p, Visit&& visit) {
  visit(p);
  std::visit(Overloaded{
                 [&](PointOfPlayer& v) { every_node(v.player, visit); },
                 [&](PointRelative& v) { every_node(*v.origin, visit); },
                 [&](PointVariable& v) {
                   if (v.value) every_node(**v.value, visit);
                 },
                 [&](PointArithmetic& v) {
                   every_node(*v.lhs, visit);
                   every_node(*v.rhs, visit);
                 },
                 [](auto&) {},
             },
             p.value);
}
template <class Visit>
void every_node(Region& r, Visit&& visit) {
  visit(r);
  std::visit(Overloaded{
                 [&](Point& p) { every_node(p, visit); },
                 [&](RegionVariable& v) {
                   if (v.value) every_node(**v.value, visit);
                 },
                 [&](Arc& a) { every_node(a.center, visit); },
                 [&](Triangle& t) {
                   for (Point& p : t.points) every_node(p, visit);
                 },
                 [&](Rectangle& t) {
                   for (Point& p : t.points) every_node(p, visit);
                 },
                 [](auto&) {},
             },
             r.value);
}
template <class Visit>
void every_node(Action& a, Visit&& visit) {
  visit(a);
  if (a.region) every_node(**a.region, visit);
  for (PlayerRef& p : a.players) every_node(p, visit);
  for (AttentionObject& o : a.objects)
    if (o.kind == AttentionObject::Kind::player) every_node(o.player, visit);
  for (Action& sub : a.actions) every_node(sub, visit);
}
template <class Visit>
void every_node(Condition& c, Visit&& visit) {
  visit(c);
  for (PlayerRef& p : c.players) every_node(p, visit);
  for (PlayerRef& p : c.to_players) every_node(p, visit);
  if (c.region) every_node(**c.region, visit);
  for (Condition& sub : c.operands) every_node(sub, visit);
}
template <class Visit>
void every_node(Directive& d, Visit&& visit) {
  visit(d);
  for (PlayerRef& p : d.players) every_node(p, visit);
  for (Action& a : d.actions) every_node(a, visit);
}
template <class Visit>
void every_node(Participant& p, Visit&& visit) {
  visit(p);
  every_node(p.player, visit);
  if (p.at) every_node(*p.at, visit);
}
template <class Visit>
void every_node(Transition& t, Visit&& visit) {
  visit(t);
  if (t.condition) every_node(*t.condition, visit);
  for (Directive& d : t.directives) every_node(d, visit);
}
template <class Visit>
void every_node(Step& s, Visit&& visit) {
  visit(s);
  for (Participant& p : s.participants) every_node(p, visit);
  if (s.condition) every_node(*s.condition, visit);
  if (s.lead_player) every_node(*s.lead_player, visit);
  for (Transition& t : s.transitions) every_node(t, visit);
}
template <class Visit>
void every_node(Setplay& s, Visit&& visit) {
  visit(s);
  for (PlayerRef& p : s.players) every_node(p, visit);
  if (s.abort_condition) every_node(*s.abort_condition, visit);
  for (Step& st : s.steps) every_node(st, visit);
}

std::string_view node_kind_name(const AnyNode& node) {
  static constexpr std::string_view kNames[] = {"setplay", "step", "transition", "directive",
                                                "participant", "action", "condition", "region",
                                                "point", "player"};
  return kNames[node.index()];
}

}  // namespace

Change run(Setplay& s, const SetCondition& c) {
  OptionalBox<Condition>* slot = nullptr;
  if (c.place == ConditionPlace::abort) {
    slot = &s.abort_condition;
  } else {
    TRY_ASSIGN(step, find_step(s, c.at.step));
    if (c.place == ConditionPlace::step) {
      slot = &step->condition;
    } else {
      TRY_ASSIGN(t, find_transition(*step, c.at.transition));
      slot = &t->condition;
    }
  }
  if (!c.condition) {
    if (c.place == ConditionPlace::step) return Failure{"a step's condition cannot be removed; set (true)"};
    slot->reset();
    return std::nullopt;
  }
  TRY_ASSIGN(condition, resolve(*c.condition));
  *slot = std::move(condition);
  return std::nullopt;
}

Change run(Setplay& s, const SetDirective& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  if (c.directive > t->directives.size())
    return Failure{"directive " + num(c.directive) + " does not exist in that transition"};
  TRY_ASSIGN(directive, resolve(c.value));
  if (c.directive == t->directives.size())
    t->directives.push_back(std::move(directive));
  else
    t->directives[c.directive] = std::move(directive);
  return std::nullopt;
}

Change run(Setplay& s, const RemoveDirective& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  if (c.directive >= t->directives.size())
    return Failure{"directive " + num(c.directive) + " does not exist in that transition"};
  t->directives.erase(t->directives.begin() + c.directive);
  return std::nullopt;
}

Change run(Setplay& s, const AddAction& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  if (auto f = check_player(c.player)) return f;
  TRY_ASSIGN(action, resolve(c.action));
  PlayerRef player = c.player;
  player.span = {};
  for (auto d = t->directives.rbegin(); d != t->directives.rend(); ++d) {
    if (!d->forbid && d->players.size() == 1 && same_player(d->players.front(), player)) {
      d->actions.push_back(std::move(action));
      return std::nullopt;
    }
  }
  Directive directive;
  directive.players.push_back(std::move(player));
  directive.actions.push_back(std::move(action));
  t->directives.push_back(std::move(directive));
  return std::nullopt;
}

Change run(Setplay& s, const ReplaceNode& c) {
  bool found = false;
  std::visit(
      [&](const auto& replacement) {
        using Node = std::decay_t<decltype(replacement)>;
        every_node(s, [&](auto& n) {
          if constexpr (std::is_same_v<std::decay_t<decltype(n)>, Node>) {
            if (!found && n.span.begin == c.offset) {
              found = true;
              const Span keep = n.span;
              if constexpr (std::is_same_v<Node, Setplay>) {
                // The comments before a setplay lie outside its text: they stay.
                auto comments = std::move(n.comments);
                n = replacement;
                n.comments = std::move(comments);
              } else {
                n = replacement;
              }
              n.span = keep;
            }
          }
        });
      },
      c.node);
  if (!found)
    return Failure{"no " + std::string(node_kind_name(c.node)) + " starts at byte " +
                   num(c.offset) + " of setplay `" + s.name + "`"};
  return std::nullopt;
}

Change run(Setplay& s, const NewNode& c) {
  if (c.kind == NewNodeKind::condition) {
    if (c.append) return Failure{"only an action is appended to a directive"};
    const std::optional<Condition> fresh = new_condition(c.name, s);
    if (!fresh) return Failure{"no condition is written `" + c.name + "`"};
    return run(s, ReplaceNode{c.setplay, c.offset, *fresh});
  }
  const std::optional<Action> fresh = new_action(c.name, s);
  if (!fresh) return Failure{"no action is written `" + c.name + "`"};
  if (!c.append) return run(s, ReplaceNode{c.setplay, c.offset, *fresh});
  bool found = false;
  every_node(s, [&](auto& n) {
    if constexpr (std::is_same_v<std::decay_t<decltype(n)>, Directive>) {
      if (!found && n.span.begin == c.offset) {
        found = true;
        n.actions.push_back(*fresh);
      }
    }
  });
  if (!found) return Failure{"no directive starts at byte " + num(c.offset) + " of setplay `" + s.name + "`"};
  return std::nullopt;
}

}  // namespace setplay::edit::detail
