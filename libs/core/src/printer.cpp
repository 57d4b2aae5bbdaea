// The canonical printer: the one spelling our tools write, chosen so that the FC Portugal
// library and SPlanner 1.5 load it (docs/language.md, "Canonical form").
//
// Layout: a setplay's header scalars on its first line, every other header field on a
// line of its own, one step per block, one transition per block, one directive per
// line; everything below a directive stays on its line. The old library joins lines
// with no separator, so a line that would end in a token gets a trailing space.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <string_view>
#include <variant>

#include "setplay/core/setplay.hpp"
#include "model_walk.hpp"
#include "printer_fragment.hpp"
#include "structure_fields.hpp"
#include "text_rules.hpp"

namespace setplay {
namespace {

using SF = structure::Field;

using text_rules::Overloaded;

// The old library matches a bare role name by prefix (`Player1` finds `Player10`).
bool some_role_is_prefix_of_another(const Setplay& s) {
  std::set<std::string> names;
  walk::players(s, [&](const PlayerRef& p) {
    if (p.is_role()) names.insert(p.role);
  });
  // In sorted order a name's extensions follow it directly.
  for (auto it = names.begin(); it != names.end(); ++it) {
    auto next = std::next(it);
    if (next != names.end() && next->starts_with(*it)) return true;
  }
  return false;
}

// ------------------------------------------------------------------------- the writer
class Writer {
 public:
  explicit Writer(const PrintOptions& options) : options_(options) {}

  std::string take() { return std::move(out_); }
  void set_roles_as_declarations(bool on) { roles_as_declarations_ = on; }

  // ----------------------------------------------------------------- inline nodes
  void number(const Number& n) {
    if (n.is_param())
      out_ += n.param;
    else
      out_ += print_number(n.value);
  }

  void role_declaration(const std::string& role) {
    out_ += "(playerRole :roleName ";
    out_ += role;
    out_ += ')';
  }

  void player(const PlayerRef& p) {
    if (p.is_role()) {
      if (roles_as_declarations_)
        role_declaration(p.role);
      else
        out_ += p.role;
      return;
    }
    out_ += "(player :team ";
    out_ += p.team == Team::our ? "our" : "opp";
    out_ += " :number ";
    out_ += std::to_string(p.number);
    out_ += ')';
  }

  void declaration(const PlayerRef& p) {
    if (p.is_role())
      role_declaration(p.role);
    else
      player(p);
  }

  void player_list(const std::vector<PlayerRef>& list) {
    out_ += "(list";
    for (const PlayerRef& p : list) {
      out_ += ' ';
      player(p);
    }
    out_ += ')';
  }

  void point(const Point& pt) {
    std::visit(Overloaded{
                   [&](const PointXY& v) {
                     out_ += "(pt :x ";
                     number(v.x);
                     out_ += " :y ";
                     number(v.y);
                     out_ += ')';
                   },
                   [&](const PointBall&) { out_ += "(pt ball)"; },
                   [&](const PointOfPlayer& v) {
                     out_ += "(pt :player ";
                     player(v.player);
                     out_ += ')';
                   },
                   [&](const PointRelative& v) {
                     out_ += "(ptRel :x ";
                     number(v.x);
                     out_ += " :y ";
                     number(v.y);
                     out_ += " :pt ";
                     point(*v.origin);
                     out_ += ')';
                   },
                   [&](const PointVariable& v) {
                     out_ += "(ptVar :name ";
                     out_ += v.name;
                     if (v.value) {
                       out_ += " :value ";
                       point(**v.value);
                     }
                     out_ += ')';
                   },
                   [&](const PointParam& v) { out_ += v.name; },
                   [&](const PointArithmetic& v) {
                     out_ += '(';
                     out_ += v.op;
                     out_ += ' ';
                     point(*v.lhs);
                     out_ += ' ';
                     point(*v.rhs);
                     out_ += ')';
                   },
               },
               pt.value);
  }

  // Nothing between the last point and the list's `)`: the FC Portugal library rejects
  // `(pt :x 3 :y 4) ))` (W106), although its own writer puts that space there.
  void point_list(const std::vector<Point>& points) {
    out_ += "(list";
    for (const Point& p : points) {
      out_ += ' ';
      point(p);
    }
    out_ += ')';
  }

  void region(const Region& r) {
    std::visit(Overloaded{
                   [&](const Point& v) { point(v); },
                   [&](const RegionNamed& v) {
                     out_ += "(regNamed :name ";
                     out_ += v.name;
                     out_ += ')';
                   },
                   [&](const RegionVariable& v) {
                     out_ += "(regVar :name ";
                     out_ += v.name;
                     if (v.value) {
                       out_ += " :value ";
                       region(**v.value);
                     }
                     out_ += ')';
                   },
                   [&](const RegionParam& v) { out_ += v.name; },
                   [&](const Arc& v) {
                     // Every field: the library crashes on an arc without :radius_large.
                     out_ += "(arc :center ";
                     point(v.center);
                     out_ += " :radius_small ";
                     number(v.radius_small);
                     out_ += " :radius_large ";
                     number(v.radius_large);
                     out_ += " :angle_begin ";
                     number(v.angle_begin);
                     out_ += " :angle_span ";
                     number(v.angle_span);
                     out_ += ')';
                   },
                   [&](const Triangle& v) {
                     out_ += "(triang :points ";
                     point_list(v.points);
                     out_ += ')';
                   },
                   [&](const Rectangle& v) {
                     out_ += "(rec :points ";
                     point_list(v.points);
                     out_ += ')';
                   },
               },
               r.value);
  }

  void attention_object(const AttentionObject& o) {
    switch (o.kind) {
      case AttentionObject::Kind::ball: out_ += "(ball)"; break;
      case AttentionObject::Kind::opp_goal: out_ += "(oppGoal)"; break;
      case AttentionObject::Kind::own_goal: out_ += "(ownGoal)"; break;
      case AttentionObject::Kind::player: player(o.player); break;
    }
  }

  void action(const Action& a) {
    out_ += '(';
    out_ += a.kind == ActionKind::extension ? std::string_view(a.name)
                                            : action_shape(a.kind).name;
    switch (a.kind) {
      case ActionKind::seq:
        for (const Action& sub : a.actions) {
          out_ += ' ';
          action(sub);
        }
        out_ += ')';
        return;
      case ActionKind::htype:
        if (a.value) {
          out_ += ' ';
          number(*a.value);
        }
        out_ += ')';
        return;
      case ActionKind::moveToOffSideLine:
        if (a.value) {
          out_ += " :y ";
          number(*a.value);
        }
        out_ += ')';
        return;
      default: break;
    }
    // Every other action, extensions included, is keyword arguments.
    if (a.region) {
      out_ += " :region ";
      region(**a.region);
    }
    if (!a.players.empty()) {
      out_ += " :players ";
      player_list(a.players);
    }
    if (!a.objects.empty()) {
      out_ += " :object ";
      if (a.objects.size() == 1) {
        attention_object(a.objects.front());
      } else {
        out_ += "(list";
        for (const AttentionObject& o : a.objects) {
          out_ += ' ';
          attention_object(o);
        }
        out_ += ')';
      }
    }
    if (a.type) {
      out_ += " :type ";
      out_ += *a.type;
    }
    out_ += ')';
  }

  void action_list(const std::vector<Action>& actions) {
    out_ += "(list";
    for (const Action& a : actions) {
      out_ += ' ';
      action(a);
    }
    out_ += ')';
  }

  // The arguments in the order of the kind's row in vocabulary.hpp.
  void condition(const Condition& c) {
    out_ += '(';
    if (c.kind == ConditionKind::compare) {
      out_ += c.subject;
      out_ += ' ';
      out_ += compare_op_text(c.op);
      out_ += ' ';
      out_ += std::to_string(c.operand);
      out_ += ')';
      return;
    }
    const ConditionShape& shape = condition_shape(c.kind);
    out_ += c.kind == ConditionKind::extension ? std::string_view(c.name) : shape.name;
    for (const ConditionParameter& p : shape.arguments()) {
      if (!has_argument(c, p.argument)) continue;
      const std::string_view keyword = condition_argument(p.argument).keyword;
      out_ += ' ';
      if (!keyword.empty()) {
        out_ += ':';
        out_ += keyword;
        out_ += ' ';
      }
      switch (p.argument) {
        case ConditionArgument::players:
        case ConditionArgument::from: player_list(c.players); break;
        case ConditionArgument::to_players: player_list(c.to_players); break;
        case ConditionArgument::region:
        case ConditionArgument::to_region: region(**c.region); break;
        case ConditionArgument::min: out_ += std::to_string(*c.min); break;
        case ConditionArgument::max: out_ += std::to_string(*c.max); break;
        case ConditionArgument::type: out_ += *c.type; break;
        case ConditionArgument::play_mode: out_ += c.play_mode; break;
        case ConditionArgument::operands:
        case ConditionArgument::operand:
          for (std::size_t i = 0; i < c.operands.size(); ++i) {
            if (i > 0) out_ += ' ';
            condition(c.operands[i]);
          }
          break;
        case ConditionArgument::comparison: break;  // written as the head, above
      }
    }
    out_ += ')';
  }

  // Both fields even when empty: the parser (and the library) require them.
  void directive(const Directive& d) {
    out_ += d.forbid ? "(dont " : "(do ";
    key(SF::directive_players);
    player_list(d.players);
    out_ += ' ';
    key(SF::directive_actions);
    action_list(d.actions);
    out_ += ')';
  }

  void participant(const Participant& p) {
    if (!p.at) {
      player(p.player);
      return;
    }
    out_ += "(at ";
    player(p.player);
    out_ += ' ';
    region(*p.at);
    out_ += ')';
  }

  // ------------------------------------------------------------------ block nodes
  void transition(const Transition& t, int indent) {
    switch (t.kind) {
      case TransitionKind::next_step:
        out_ += "(nextStep ";
        key(SF::transition_id);
        out_ += std::to_string(t.next_step);
        break;
      case TransitionKind::finish: out_ += "(finish"; break;
      case TransitionKind::abort: out_ += "(abort"; break;
    }
    if (t.condition) {
      out_ += ' ';
      key(SF::transition_condition);
      condition(*t.condition);
    }
    if (!t.directives.empty()) {
      line_break(indent + 2);
      key(SF::transition_directives);
      out_ += "(list";
      for (const Directive& d : t.directives) {
        line_break(indent + 4);
        directive(d);
      }
      out_ += ')';
    }
    out_ += ')';
  }

  void step(const Step& s, int indent) {
    out_ += "(step ";
    key(SF::step_id);
    out_ += std::to_string(s.id);
    out_ += ' ';
    key(SF::step_wait);
    out_ += std::to_string(s.wait_time);
    out_ += ' ';
    key(SF::step_abort);
    out_ += std::to_string(s.abort_time);
    if (!s.participants.empty()) {
      line_break(indent + 2);
      key(SF::step_participants);
      out_ += "(list";
      for (const Participant& p : s.participants) {
        out_ += ' ';
        participant(p);
      }
      out_ += ')';
    }
    if (s.condition) {
      line_break(indent + 2);
      key(SF::step_condition);
      condition(*s.condition);
    }
    if (s.lead_player) {
      line_break(indent + 2);
      key(SF::step_lead);
      player(*s.lead_player);
    }
    if (!s.transitions.empty()) {
      line_break(indent + 2);
      key(SF::step_transitions);
      out_ += "(list";
      for (const Transition& t : s.transitions) {
        line_break(indent + 4);
        comments(t.comments, indent + 4);
        transition(t, indent + 4);
      }
      out_ += ')';
    }
    out_ += ')';
  }

  void parameter(const Parameter& p) {
    // The library's spellings; the BNF's (parameter :name N :type T) it cannot read.
    switch (p.type) {
      case ParamType::integer: out_ += "(integer :name "; break;
      case ParamType::decimal: out_ += "(decimal :name "; break;
      case ParamType::region: out_ += "(regVar :name "; break;
      case ParamType::point: out_ += "(ptVar :name "; break;
    }
    out_ += p.name;
    out_ += ')';
  }

  void setplay(const Setplay& s) {
    comments(s.comments, 0);
    set_roles_as_declarations(some_role_is_prefix_of_another(s));
    out_ += "(setplay ";
    key(SF::setplay_name);
    out_ += s.name;
    if (s.id) {
      out_ += ' ';
      key(SF::setplay_id);
      out_ += std::to_string(*s.id);
    }
    out_ += ' ';
    key(SF::setplay_invertible);
    out_ += s.invertible ? "true" : "false";
    if (!s.version.empty()) {
      out_ += ' ';
      key(SF::setplay_version);
      out_ += s.version;
    }
    if (s.comment) {
      line_break(2);
      // Written as the parser reads it back (trimmed, whitespace runs one space), so
      // that parse(print(x)) == x holds for a comment from any source.
      key(SF::setplay_comment);
      out_ += '(';
      out_ += text_rules::normalized_free_text(*s.comment);
      out_ += ')';
    }
    if (!s.parameters.empty()) {
      line_break(2);
      key(SF::setplay_parameters);
      out_ += "(list";
      for (const Parameter& p : s.parameters) {
        out_ += ' ';
        parameter(p);
      }
      out_ += ')';
    }
    if (!s.players.empty()) {
      line_break(2);
      key(SF::setplay_players);
      out_ += "(list";
      for (const PlayerRef& p : s.players) {
        out_ += ' ';
        declaration(p);
      }
      out_ += ')';
    }
    if (s.abort_condition) {
      line_break(2);
      key(SF::setplay_abort);
      condition(*s.abort_condition);
    }
    line_break(2);
    key(SF::setplay_steps);
    out_ += "(seq";
    for (const Step& st : s.steps) {
      line_break(4);
      comments(st.comments, 4);
      step(st, 4);
    }
    out_ += ')';
    // Trailing comments at the header's indentation, the closing `)` under `(setplay`.
    if (options_.keep_comments && !s.trailing_comments.empty()) {
      for (const Comment& c : s.trailing_comments) {
        out_ += "\n  ;";
        out_ += one_line(c.text);
      }
      out_ += '\n';
    }
    out_ += ')';
    set_roles_as_declarations(false);
  }

  void document(const Document& d) {
    for (std::size_t i = 0; i < d.setplays.size(); ++i) {
      if (i > 0) out_ += '\n';  // a blank line between setplays
      setplay(d.setplays[i]);
      out_ += '\n';
    }
    comments(d.trailing_comments, 0);
  }

 private:
  // `:keyword ` of a structural node's field (structure_fields.hpp).
  void key(SF field) {
    out_ += ':';
    out_ += structure::keyword(field);
    out_ += ' ';
  }

  // Ends the line so that the next one cannot glue onto its last token.
  void line_break(int indent) {
    if (!out_.empty()) {
      const char last = out_.back();
      if (last != ' ' && last != '(' && last != ')' && last != '\n') out_ += ' ';
    }
    out_ += '\n';
    out_.append(static_cast<std::size_t>(indent), ' ');
  }

  // Each comment on its own line, at the indentation of what it precedes; the cursor is
  // at the start of that node's line, after its indentation.
  void comments(const std::vector<Comment>& list, int indent) {
    if (!options_.keep_comments) return;
    for (const Comment& c : list) {
      out_ += ';';
      out_ += one_line(c.text);
      out_ += '\n';
      out_.append(static_cast<std::size_t>(indent), ' ');
    }
  }

  // Free text never spans lines in the output (a model from JSON might try).
  static std::string one_line(std::string_view text) {
    std::string s(text);
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
  }

  PrintOptions options_;
  bool roles_as_declarations_ = false;
  std::string out_;
};

template <class Node, class Method>
std::string print_inline(const Node& node, Method method, bool roles_as_declarations = false) {
  Writer writer(PrintOptions{});
  writer.set_roles_as_declarations(roles_as_declarations);
  (writer.*method)(node);
  return writer.take();
}

template <class Node>
std::string print_block(const Node& node, void (Writer::*method)(const Node&, int),
                        bool roles_as_declarations) {
  Writer writer(PrintOptions{});
  writer.set_roles_as_declarations(roles_as_declarations);
  (writer.*method)(node, 0);
  return writer.take();
}

}  // namespace

std::string print(const Document& document, const PrintOptions& options) {
  Writer writer(options);
  writer.document(document);
  return writer.take();
}

std::string print(const Setplay& setplay, const PrintOptions& options) {
  Writer writer(options);
  writer.setplay(setplay);
  return writer.take();
}

std::string print(const Step& step) {
  Writer writer(PrintOptions{});
  writer.step(step, 0);
  return writer.take();
}

std::string print(const Transition& transition) {
  Writer writer(PrintOptions{});
  writer.transition(transition, 0);
  return writer.take();
}

std::string print(const Directive& directive) { return print_inline(directive, &Writer::directive); }
std::string print(const Participant& participant) {
  return print_inline(participant, &Writer::participant);
}
std::string print(const Action& action) { return print_inline(action, &Writer::action); }
std::string print(const Condition& condition) { return print_inline(condition, &Writer::condition); }
std::string print(const Region& region) { return print_inline(region, &Writer::region); }
std::string print(const Point& point) { return print_inline(point, &Writer::point); }
std::string print(const PlayerRef& player) { return print_inline(player, &Writer::player); }

}  // namespace setplay

namespace setplay::fragment {

bool some_role_is_prefix_of_another(const Setplay& setplay) {
  return setplay::some_role_is_prefix_of_another(setplay);
}

std::string print(const Step& step, bool roles) { return print_block(step, &Writer::step, roles); }
std::string print(const Transition& transition, bool roles) {
  return print_block(transition, &Writer::transition, roles);
}
std::string print(const Directive& directive, bool roles) {
  return print_inline(directive, &Writer::directive, roles);
}
std::string print(const Participant& participant, bool roles) {
  return print_inline(participant, &Writer::participant, roles);
}
std::string print(const Action& action, bool roles) { return print_inline(action, &Writer::action, roles); }
std::string print(const Condition& condition, bool roles) {
  return print_inline(condition, &Writer::condition, roles);
}
std::string print(const Region& region, bool roles) { return print_inline(region, &Writer::region, roles); }
std::string print(const Point& point, bool roles) { return print_inline(point, &Writer::point, roles); }
std::string print(const PlayerRef& player, bool roles) {
  return print_inline(player, &Writer::player, roles);
}
std::string print_declaration(const PlayerRef& player) {
  return print_inline(player, &Writer::declaration);
}
std::string print_setplay_body(const Setplay& setplay) {
  if (setplay.comments.empty()) return setplay::print(setplay);
  Setplay copy = setplay;
  copy.comments.clear();
  return setplay::print(copy);
}

}  // namespace setplay::fragment
