// The generator is only as good as what it covers: over a few thousand seeds it must
// produce every construct of the model at least once, or the round-trip property test
// proves less than it claims.
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>
#include <variant>

#include "setplay/core/setplay.hpp"
#include "setplay/core/vocabulary.hpp"
#include "setplay_generator.hpp"

namespace setplay {
namespace {

class Census {
 public:
  std::set<std::string> seen;

  void number(const Number& n) { seen.insert(n.is_param() ? "number:param" : "number:value"); }
  void player(const PlayerRef& p) {
    if (p.is_role()) {
      seen.insert("player:role");
      if (std::isdigit(static_cast<unsigned char>(p.role[0]))) seen.insert("role:digit-first");
      if (p.role[0] == '-') seen.insert("role:dash-first");
      if (p.role[0] == '_') seen.insert("role:underscore-first");
    } else {
      seen.insert(p.team == Team::our ? "player:our" : "player:opp");
      if (p.number == 0) seen.insert("player:wildcard");
    }
  }
  void point(const Point& p, int depth) {
    const char* names[] = {"xy", "ball", "player", "rel", "var", "param", "arith"};
    seen.insert(std::string("point:") + names[p.value.index()]);
    if (depth >= 2) seen.insert("point:nested");
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, PointXY>) {
            number(v.x);
            number(v.y);
          } else if constexpr (std::is_same_v<T, PointOfPlayer>) {
            player(v.player);
          } else if constexpr (std::is_same_v<T, PointRelative>) {
            number(v.x);
            point(*v.origin, depth + 1);
          } else if constexpr (std::is_same_v<T, PointVariable>) {
            if (v.value) {
              seen.insert("point:var_value");
              point(**v.value, depth + 1);
            }
          } else if constexpr (std::is_same_v<T, PointArithmetic>) {
            seen.insert(std::string("point:arith") + v.op);
            point(*v.lhs, depth + 1);
            point(*v.rhs, depth + 1);
          }
        },
        p.value);
  }
  void region(const Region& r) {
    const char* names[] = {"point", "named", "var", "param", "arc", "triang", "rec"};
    seen.insert(std::string("region:") + names[r.value.index()]);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Point>) {
            point(v, 0);
          } else if constexpr (std::is_same_v<T, RegionVariable>) {
            if (v.value) {
              seen.insert("region:var_value");
              region(**v.value);
            }
          } else if constexpr (std::is_same_v<T, Arc>) {
            point(v.center, 0);
          } else if constexpr (std::is_same_v<T, Triangle> || std::is_same_v<T, Rectangle>) {
            for (const Point& p : v.points) point(p, 0);
          }
        },
        r.value);
  }
  void action(const Action& a) {
    seen.insert("action:" + (a.kind == ActionKind::extension ? std::string("extension")
                                                             : std::string(action_shape(a.kind).name)));
    if (a.type) seen.insert("action:type");
    if (a.kind == ActionKind::extension) {
      if (a.region) seen.insert("action:extension_region");
      if (!a.players.empty()) seen.insert("action:extension_players");
    }
    if (a.kind == ActionKind::attentionTo) {
      for (const AttentionObject& o : a.objects) seen.insert("object:" + std::to_string(static_cast<int>(o.kind)));
      if (a.region) seen.insert("action:attentionTo_region");
    }
    for (const Action& sub : a.actions) {
      if (sub.kind == ActionKind::seq) seen.insert("action:nested_seq");
      action(sub);
    }
    if (a.region) region(**a.region);
    for (const PlayerRef& p : a.players) player(p);
  }
  void condition(const Condition& c, int depth) {
    seen.insert("cond:" + (c.kind == ConditionKind::extension ? std::string("extension")
                           : c.kind == ConditionKind::compare ? "compare:" + c.subject
                                                              : std::string(condition_shape(c.kind).name)));
    if (c.kind == ConditionKind::compare)
      seen.insert("compare_op:" + std::string(compare_op_text(c.op)));
    if (c.min) seen.insert("cond:ppos_min");
    if (c.max) seen.insert("cond:ppos_max");
    if (c.type) seen.insert("cond:extension_type");
    if (depth >= 2) seen.insert("cond:nested");
    if (c.region) region(**c.region);
    for (const PlayerRef& p : c.players) player(p);
    for (const Condition& sub : c.operands) condition(sub, depth + 1);
  }
  void setplay(const Setplay& s) {
    if (s.id) seen.insert("setplay:id");
    seen.insert(s.invertible ? "setplay:invertible" : "setplay:not_invertible");
    if (!s.version.empty()) seen.insert("setplay:version");
    if (s.comment) seen.insert("setplay:comment");
    if (s.abort_condition) condition(*s.abort_condition, 0);
    if (!s.comments.empty()) seen.insert("comments:setplay");
    if (!s.trailing_comments.empty()) seen.insert("comments:trailing");
    for (const Parameter& p : s.parameters)
      seen.insert("param:" + std::string(param_type_name(p.type)));
    for (const PlayerRef& p : s.players) player(p);
    for (std::size_t i = 0; i < s.players.size(); ++i)
      for (std::size_t j = 0; j < s.players.size(); ++j)
        if (i != j && s.players[i].is_role() && s.players[j].is_role() &&
            s.players[j].role.starts_with(s.players[i].role))
          seen.insert("roles:prefix");
    for (const Step& st : s.steps) {
      if (!st.comments.empty()) seen.insert("comments:step");
      if (st.condition) condition(*st.condition, 0);
      if (!st.lead_player) seen.insert("step:no_lead");
      if (st.abort_time == 0) seen.insert("step:no_timeout");
      for (const Participant& p : st.participants) {
        seen.insert(p.at ? "participant:at" : "participant:bare");
        if (p.at) region(*p.at);
      }
      for (const Transition& t : st.transitions) {
        seen.insert("transition:" + std::to_string(static_cast<int>(t.kind)));
        if (!t.comments.empty()) seen.insert("comments:transition");
        if (t.condition) condition(*t.condition, 0);
        for (const Directive& d : t.directives) {
          seen.insert(d.forbid ? "directive:dont" : "directive:do");
          for (const Action& a : d.actions) action(a);
        }
      }
    }
  }
};

TEST(GeneratorCoverage, EveryConstructAppearsOverAFewThousandSeeds) {
  Census census;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    const Document d = testgen::generate_document(seed);
    if (!d.trailing_comments.empty()) census.seen.insert("comments:document");
    for (const Setplay& s : d.setplays) census.setplay(s);
  }
  std::set<std::string> expected = {
      "number:param", "number:value", "player:role", "player:our", "player:opp",
      "player:wildcard", "point:xy", "point:ball", "point:player", "point:rel", "point:var",
      "point:var_value", "point:param", "point:arith", "point:arith+", "point:arith-",
      "point:arith*", "point:arith/", "point:nested", "region:point", "region:named",
      "region:var", "region:var_value", "region:param", "region:arc", "region:triang",
      "region:rec", "action:extension", "action:extension_region", "action:extension_players",
      "action:type", "action:nested_seq", "action:attentionTo_region", "object:0", "object:1",
      "object:2", "object:3", "cond:extension", "cond:ppos_min", "cond:ppos_max",
      "cond:extension_type", "cond:nested", "setplay:id", "setplay:invertible",
      "setplay:not_invertible", "setplay:version", "setplay:comment", "comments:setplay",
      "comments:trailing", "comments:step", "comments:transition", "comments:document",
      "param:integer", "param:decimal", "param:region", "param:point", "roles:prefix",
      "role:digit-first", "role:dash-first", "role:underscore-first",
      "step:no_lead", "step:no_timeout", "participant:at", "participant:bare", "transition:0",
      "transition:1", "transition:2", "directive:do", "directive:dont"};
  for (const ActionShape& shape : action_shapes()) expected.insert("action:" + std::string(shape.name));
  for (const ConditionShape& shape : condition_shapes())
    if (shape.kind != ConditionKind::compare) expected.insert("cond:" + std::string(shape.name));
  for (std::string_view subject : compare_subjects())
    expected.insert("cond:compare:" + std::string(subject));
  for (CompareOp op : {CompareOp::lt, CompareOp::le, CompareOp::eq, CompareOp::ne, CompareOp::ge,
                       CompareOp::gt})
    expected.insert("compare_op:" + std::string(compare_op_text(op)));
  for (const std::string& feature : expected)
    EXPECT_TRUE(census.seen.count(feature)) << "the generator never makes " << feature;
}

}  // namespace
}  // namespace setplay
