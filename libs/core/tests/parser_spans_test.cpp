// Spans: every node's [begin, end) is exactly its own text, so that the web editor can
// replace one node by its printed fragment without touching anything around it.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "repository_files.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

std::string read_fixture(const std::string& name) {
  return test_support::read_repository_file("tests/fixtures/" + name);
}

std::string_view text_of(std::string_view text, Span span) {
  return text.substr(span.begin, span.end - span.begin);
}

// Walks a document and checks, for every node, that its span covers one whole form
// (balanced parentheses, the right head) or one bare word, inside its parent's span.
class SpanChecker {
 public:
  explicit SpanChecker(std::string_view text) : text_(text) {}
  std::size_t nodes = 0;

  void document(const Document& d) {
    for (const Setplay& s : d.setplays) setplay(s);
    for (const Comment& c : d.trailing_comments) comment(c);
  }

 private:
  void form(Span span, Span parent, std::string_view head, const char* what) {
    ++nodes;
    const std::string_view t = text_of(text_, span);
    ASSERT_FALSE(t.empty()) << what;
    EXPECT_TRUE(span.begin >= parent.begin && span.end <= parent.end) << what << ": " << t;
    if (t[0] != '(') {  // a bare word
      for (char c : t) {
        EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') << what << ": " << t;
      }
      return;
    }
    EXPECT_EQ(t.back(), ')') << what << ": " << t;
    int depth = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      depth += t[i] == '(' ? 1 : t[i] == ')' ? -1 : 0;
      if (depth == 0) {
        EXPECT_EQ(i + 1, t.size()) << what << " closes early: " << t;
      }
    }
    if (!head.empty()) {
      EXPECT_EQ(t.substr(1, head.size()), head) << what << ": " << t;
      const char after = t[1 + head.size()];
      EXPECT_TRUE(after == ' ' || after == ')' || after == ':' || after == '\n' || after == '(')
          << what << ": " << t;
    }
  }

  void comment(const Comment& c) {
    ++nodes;
    EXPECT_EQ(text_of(text_, c.span), ";" + c.text);
  }

  void setplay(const Setplay& s) {
    const Span all{0, static_cast<std::uint32_t>(text_.size())};
    form(s.span, all, "setplay", "setplay");
    for (const Comment& c : s.comments) comment(c);
    for (const Comment& c : s.trailing_comments) comment(c);
    for (const Parameter& p : s.parameters) form(p.span, s.span, "", "parameter");
    for (const PlayerRef& p : s.players) player(p, s.span);
    if (s.abort_condition) condition(*s.abort_condition, s.span);
    for (const Step& st : s.steps) step(st, s.span);
  }

  void player(const PlayerRef& p, Span parent) {
    form(p.span, parent, p.is_role() ? "" : "player", "player");
    const std::string_view t = text_of(text_, p.span);
    if (p.is_role() && t[0] != '(') {
      EXPECT_EQ(t, p.role);
    }
  }

  void step(const Step& s, Span parent) {
    form(s.span, parent, "step", "step");
    for (const Comment& c : s.comments) comment(c);
    for (const Participant& p : s.participants) {
      form(p.span, s.span, p.at ? "at" : "", "participant");
      player(p.player, p.span);
      if (p.at) region(*p.at, p.span);
    }
    if (s.condition) condition(*s.condition, s.span);
    if (s.lead_player) player(*s.lead_player, s.span);
    for (const Transition& t : s.transitions) {
      const char* head = t.kind == TransitionKind::next_step ? "nextStep"
                         : t.kind == TransitionKind::finish  ? "finish"
                                                             : "abort";
      form(t.span, s.span, head, "transition");
      for (const Comment& c : t.comments) comment(c);
      if (t.condition) condition(*t.condition, t.span);
      for (const Directive& d : t.directives) {
        form(d.span, t.span, d.forbid ? "dont" : "do", "directive");
        for (const PlayerRef& p : d.players) player(p, d.span);
        for (const Action& a : d.actions) action(a, d.span);
      }
    }
  }

  void action(const Action& a, Span parent) {
    form(a.span, parent, a.name, "action");
    if (a.region) region(**a.region, a.span);
    for (const PlayerRef& p : a.players) player(p, a.span);
    for (const AttentionObject& o : a.objects) {
      if (o.kind == AttentionObject::Kind::player) {
        EXPECT_EQ(text_of(text_, o.span), text_of(text_, o.player.span));
        player(o.player, a.span);
      } else {
        form(o.span, a.span, o.kind == AttentionObject::Kind::ball ? "ball" : "", "object");
      }
    }
    for (const Action& inner : a.actions) action(inner, a.span);
  }

  void condition(const Condition& c, Span parent) {
    form(c.span, parent, c.kind == ConditionKind::compare ? "" : c.name, "condition");
    for (const PlayerRef& p : c.players) player(p, c.span);
    for (const PlayerRef& p : c.to_players) player(p, c.span);
    if (c.region) region(**c.region, c.span);
    for (const Condition& inner : c.operands) condition(inner, c.span);
  }

  void region(const Region& r, Span parent) {
    form(r.span, parent, "", "region");
    if (const Point* p = std::get_if<Point>(&r.value)) {
      EXPECT_EQ(p->span.begin, r.span.begin);
      EXPECT_EQ(p->span.end, r.span.end);
      point(*p, r.span);
    } else if (const Arc* arc = std::get_if<Arc>(&r.value)) {
      point(arc->center, r.span);
    } else if (const Triangle* t = std::get_if<Triangle>(&r.value)) {
      for (const Point& corner : t->points) point(corner, r.span);
    } else if (const Rectangle* rec = std::get_if<Rectangle>(&r.value)) {
      for (const Point& corner : rec->points) point(corner, r.span);
    } else if (const RegionVariable* var = std::get_if<RegionVariable>(&r.value)) {
      if (var->value) region(**var->value, r.span);
    }
  }

  void point(const Point& p, Span parent) {
    form(p.span, parent, "", "point");
    if (const auto* rel = std::get_if<PointRelative>(&p.value)) point(*rel->origin, p.span);
    if (const auto* of = std::get_if<PointOfPlayer>(&p.value)) player(of->player, p.span);
    if (const auto* var = std::get_if<PointVariable>(&p.value); var && var->value)
      point(**var->value, p.span);
    if (const auto* arithmetic = std::get_if<PointArithmetic>(&p.value)) {
      point(*arithmetic->lhs, p.span);
      point(*arithmetic->rhs, p.span);
    }
  }

  std::string_view text_;
};

TEST(ParserSpans, ThePointInsideAParticipantIsExact) {
  const std::string text = read_fixture("thesis_corner.setplay");
  const ParseResult result = parse(text);
  ASSERT_FALSE(result.document.setplays.empty());
  const Participant& receiver = result.document.setplays[0].steps[0].participants[1];
  EXPECT_EQ(text_of(text, receiver.span), "(at receiver (pt :x 40 :y 25))");
  EXPECT_EQ(text_of(text, receiver.player.span), "receiver");
  ASSERT_TRUE(receiver.at.has_value());
  EXPECT_EQ(text_of(text, receiver.at->span), "(pt :x 40 :y 25)");
  EXPECT_EQ(text_of(text, std::get<Point>(receiver.at->value).span), "(pt :x 40 :y 25)");
}

TEST(ParserSpans, EveryNodeOfEveryFixtureCoversExactlyItsText) {
  for (const char* name : {"thesis_corner.setplay", "library_freekick.setplay",
                           "splanner_1_0_kickin.setplay"}) {
    const std::string text = read_fixture(name);
    const ParseResult result = parse(text);
    ASSERT_FALSE(has_errors(result.diagnostics)) << name;
    SpanChecker checker(text);
    checker.document(result.document);
    EXPECT_GT(checker.nodes, 50u) << name;
  }
}

TEST(ParserSpans, SpansOfSmallNodes) {
  const std::string text =
      "(setplay :name t :players (list a (player :team opp :number 0))\n"
      " :steps (seq (step :id 0 :leadPlayer a :condition (time>100)\n"
      "  :transitions (list (finish :directives (list (do :players a :actions (seq (moveToOffSideLine :y-29.5)"
      " (attentionTo :object (list (ball) a)))))))))) ; end";
  const ParseResult result = parse(text);
  ASSERT_TRUE(result.diagnostics.empty());
  const Setplay& s = result.document.setplays[0];
  EXPECT_EQ(text_of(text, s.span), std::string_view(text).substr(0, text.rfind(')') + 1));
  EXPECT_EQ(text_of(text, s.players[1].span), "(player :team opp :number 0)");
  const Step& st = s.steps[0];
  EXPECT_EQ(text_of(text, st.lead_player->span), "a");
  EXPECT_EQ(text_of(text, st.condition->span), "(time>100)");
  const Action& seq = st.transitions[0].directives[0].actions[0];
  EXPECT_EQ(text_of(text, seq.actions[0].span), "(moveToOffSideLine :y-29.5)");
  EXPECT_EQ(text_of(text, seq.actions[1].objects[0].span), "(ball)");
  EXPECT_EQ(text_of(text, seq.actions[1].objects[1].span), "a");
  ASSERT_EQ(result.document.trailing_comments.size(), 1u);
  EXPECT_EQ(text_of(text, result.document.trailing_comments[0].span), "; end");
}

TEST(ParserSpans, ReplacingASpanWithThePrintedFragmentKeepsTheModel) {
  // What the web editor does when a point is dragged: splice print(point) into the text.
  const std::string text = read_fixture("library_freekick.setplay");
  ParseResult result = parse(text);
  ASSERT_FALSE(has_errors(result.diagnostics));
  Participant& winger = result.document.setplays[0].steps[0].participants[1];
  Point& p = std::get<Point>(winger.at->value);
  std::get<PointXY>(p.value).x.value = 41.25;
  const std::string edited = text.substr(0, p.span.begin) + print(p) + text.substr(p.span.end);
  const ParseResult again = parse(edited);
  ASSERT_FALSE(has_errors(again.diagnostics));
  EXPECT_EQ(again.document, result.document);
}

TEST(ParserSpans, DiagnosticSpansOfMultiByteCharactersCountCodePoints) {
  const std::string text = "; ⚽⚽\n(setplay :name t :players a :steps (step :id 0 :waitTime é))";
  const ParseResult result = parse(text);
  ASSERT_FALSE(result.diagnostics.empty());
  EXPECT_EQ(result.diagnostics[0].code, "E101");
  EXPECT_EQ(text_of(text, result.diagnostics[0].span), "é");
  const LineColumn at = SourceMap(text).locate(result.diagnostics[0].span.begin);
  EXPECT_EQ(at.line, 2u);
  EXPECT_EQ(at.column, 58u);
}

}  // namespace
}  // namespace setplay
