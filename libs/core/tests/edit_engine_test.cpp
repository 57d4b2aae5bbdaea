// The edit engine on small texts whose exact results are known: what each command
// writes, that nothing else moves, and the errors it returns as values.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "setplay/core/edit.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// Hand-written layout (not the printer's) and a comment: both must survive every edit.
const std::string kText =
    "; a hand-laid-out play\n"
    "(setplay :name demo :id 3 :invertible true\n"
    "  :players (list kicker receiver)\n"
    "  :steps (seq\n"
    "    (step :id 0 :waitTime 5 :abortTime 50\n"
    "      :participants (list (at kicker (pt :x 1 :y 2)) receiver)\n"
    "      :condition (playm ko_our)   ; kick-off\n"
    "      :leadPlayer kicker\n"
    "      :transitions (list\n"
    "        (nextStep :id 1 :condition (true))))\n"
    "    (step :id 1 :waitTime 0 :abortTime 50\n"
    "      :participants (list (at kicker (regNamed :name far_left)) (at receiver (arc :center (pt :x 0 :y 0) :radius_small 1 :radius_large 3 :angle_begin 10 :angle_span 90)))\n"
    "      :condition (bpos :region (rec :points (list (pt :x 0 :y -5) (pt :x 10 :y 5))))\n"
    "      :leadPlayer receiver\n"
    "      :transitions (list\n"
    "        (finish :condition (bowner :players (list receiver)))))))\n";

std::string after(const std::string& text, const Result<edit::Edited>& r) {
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r ? edit::apply_patch(text, r->patch) : text;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(EditEngine, MovingAPlacedParticipantRewritesOnlyItsPoint) {
  const auto r = edit::apply(kText, edit::MoveParticipant{{0, 0, 0}, 10.5, -3});
  EXPECT_EQ(after(kText, r), replace_once(kText, "(pt :x 1 :y 2)", "(pt :x 10.5 :y -3)"));
  EXPECT_EQ(r->patch.replacement, "(pt :x 10.5 :y -3)");
  EXPECT_EQ(edit::apply_patch(after(kText, r), r->undo), kText);
}

// Issue 26 F4: the terminal gave (-6.5, 1.5) and the browser (-6.3, 1.4) for one Right.
TEST(EditEngine, ANudgeAlongXMovesByOneStepAndLeavesYAsWritten) {
  const std::string text = replace_once(kText, "(pt :x 1 :y 2)", "(pt :x -6.8 :y 1.39)");
  const auto right = edit::apply(text, edit::NudgeParticipant{{0, 0, 0}, edit::Direction::right, edit::NudgeSize::normal});
  EXPECT_EQ(after(text, right), replace_once(text, "(pt :x -6.8 :y 1.39)", "(pt :x -6.3 :y 1.39)"));
  const auto up = edit::apply(text, edit::NudgeParticipant{{0, 0, 0}, edit::Direction::up, edit::NudgeSize::fine});
  EXPECT_EQ(after(text, up), replace_once(text, "(pt :x -6.8 :y 1.39)", "(pt :x -6.8 :y 1.29)"));
  const auto left = edit::apply(text, edit::NudgeParticipant{{0, 0, 0}, edit::Direction::left, edit::NudgeSize::coarse});
  EXPECT_EQ(after(text, left), replace_once(text, "(pt :x -6.8 :y 1.39)", "(pt :x -11.8 :y 1.39)"));
  EXPECT_EQ(edit::nudge_metres(edit::NudgeSize::normal), 0.5);
  EXPECT_EQ(edit::nudge_delta(edit::Direction::down, edit::NudgeSize::coarse), (std::pair{0.0, 5.0}));
}

TEST(EditEngine, ANudgeMovesARegionWholeAndRefusesABareParticipant) {
  const auto arc = edit::apply(kText, edit::NudgeParticipant{{0, 1, 1}, edit::Direction::down, edit::NudgeSize::normal});
  EXPECT_EQ(arc->patch.replacement, "(pt :x 0 :y 0.5)");
  const auto bare = edit::apply(kText, edit::NudgeParticipant{{0, 0, 1}, edit::Direction::right, edit::NudgeSize::normal});
  ASSERT_FALSE(bare.ok());
  EXPECT_NE(bare.error().message.find("no position"), std::string::npos) << bare.error().message;
}

TEST(EditEngine, PlacingABareParticipantWritesItsAt) {
  const auto r = edit::apply(kText, edit::MoveParticipant{{0, 0, 1}, 4, 5});
  EXPECT_EQ(after(kText, r),
            replace_once(kText, "(pt :x 1 :y 2)) receiver)", "(pt :x 1 :y 2)) (at receiver (pt :x 4 :y 5)))"));
}

TEST(EditEngine, MovingAnArcParticipantMovesItsCentre) {
  const auto r = edit::apply(kText, edit::MoveParticipant{{0, 1, 1}, 2, 3});
  EXPECT_EQ(r->patch.replacement, "(pt :x 2 :y 3)");
}

TEST(EditEngine, ANamedRegionCannotBeDragged) {
  const auto r = edit::apply(kText, edit::MoveParticipant{{0, 1, 0}, 2, 3});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("literal"), std::string::npos) << r.error().message;
}

TEST(EditEngine, RegionHandles) {
  const auto rec = kText.find("(rec :points");
  const auto r = edit::apply(kText, edit::MoveRegionHandle{0, static_cast<std::uint32_t>(rec),
                                                          edit::RegionHandle::point, 1, 12, 7});
  EXPECT_EQ(r->patch.replacement, "(pt :x 12 :y 7)");
  const auto arc = kText.find("(arc");
  const auto big = edit::apply(kText, edit::MoveRegionHandle{0, static_cast<std::uint32_t>(arc),
                                                            edit::RegionHandle::radius_large, 0, 0, 8});
  EXPECT_NE(after(kText, big).find(":radius_large 8 "), std::string::npos);
  const auto none = edit::apply(kText, edit::MoveRegionHandle{0, 3, edit::RegionHandle::center, 0, 0, 0});
  EXPECT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no region starts at byte 3"), std::string::npos) << none.error().message;
}

TEST(EditEngine, StepIdFollowedByItsReferences) {
  const auto r = edit::apply(kText, edit::SetStepNumber{{0, 1}, edit::StepField::id, 7});
  const std::string text = after(kText, r);
  EXPECT_NE(text.find("(nextStep :id 7 :condition (true))"), std::string::npos) << text;
  EXPECT_NE(text.find("(step :id 7 :waitTime 0"), std::string::npos) << text;
  EXPECT_NE(text.find("(playm ko_our)   ; kick-off"), std::string::npos) << "the comment stays";
  const auto clash = edit::apply(kText, edit::SetStepNumber{{0, 1}, edit::StepField::id, 0});
  EXPECT_FALSE(clash.ok());
  EXPECT_EQ(clash.error().message, "step id 0 is already used in setplay `demo`");
}

TEST(EditEngine, AddAndRemoveTransitionsKeepTheirSiblings) {
  const auto added = edit::apply(kText, edit::AddTransition{{0, 0}, TransitionKind::abort, 0});
  const std::string text = after(kText, added);
  EXPECT_NE(text.find("        (nextStep :id 1 :condition (true))\n        (abort)))"),
            std::string::npos)
      << text;
  const auto removed = edit::apply(text, edit::RemoveTransition{{0, 0, 1}});
  EXPECT_EQ(after(text, removed), kText);
}

TEST(EditEngine, RemovingAStepDropsTheTransitionsToIt) {
  const auto r = edit::apply(kText, edit::RemoveStep{{0, 1}});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->document.setplays[0].steps[0].transitions.empty());
  EXPECT_EQ(r->document.setplays[0].steps.size(), 1u);
  EXPECT_EQ(edit::apply_patch(edit::apply_patch(kText, r->patch), r->undo), kText);
}

TEST(EditEngine, RenameRoleEverywhereAndNowhereElse) {
  const auto r = edit::apply(kText, edit::RenameRole{0, "receiver", "target"});
  const std::string text = after(kText, r);
  EXPECT_EQ(text.find("receiver"), std::string::npos) << text;
  // A declaration is written in the canonical form the library reads.
  EXPECT_NE(text.find(":players (list kicker (playerRole :roleName target))"), std::string::npos) << text;
  EXPECT_NE(text.find("(pt :x 1 :y 2)) target)"), std::string::npos) << text;
  EXPECT_NE(text.find(":leadPlayer target"), std::string::npos) << text;
  EXPECT_NE(text.find("(bowner :players (list target))"), std::string::npos) << text;
  EXPECT_FALSE(edit::apply(kText, edit::RenameRole{0, "receiver", "kicker"}).ok());
  EXPECT_FALSE(edit::apply(kText, edit::RenameRole{0, "nobody", "x"}).ok());
}

TEST(EditEngine, PrefixRolesAreWrittenAsDeclarationsInSplicedText) {
  // `kick` is a prefix of `kicker`: the old library would confuse them written bare.
  const auto r = edit::apply(kText, edit::AddParticipant{{0, 0}, PlayerRef{"kick", Team::our, 0, {}}, 3, 4});
  const std::string text = after(kText, r);
  EXPECT_NE(text.find("(at (playerRole :roleName kick) (pt :x 3 :y 4))"), std::string::npos) << text;
  EXPECT_NE(text.find(":leadPlayer (playerRole :roleName kicker)"), std::string::npos)
      << "every reference follows the rule\n" << text;
}

TEST(EditEngine, ConditionsFromTextAndFromStructure) {
  edit::SetCondition c;
  c.place = edit::ConditionPlace::transition;
  c.at = {0, 0, 0};
  c.condition = std::string("(and (playm play_on) (time > 20))");
  const auto r = edit::apply(kText, c);
  EXPECT_EQ(r->patch.replacement, "(and (playm play_on) (time > 20))");

  c.condition = std::string("(and (playm play_on)");
  const auto bad = edit::apply(kText, c);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("condition fragment"), std::string::npos) << bad.error().message;

  c.condition = std::string("(true)) (x");
  EXPECT_FALSE(edit::apply(kText, c).ok()) << "a fragment cannot reach outside its node";

  Condition structured;
  structured.kind = ConditionKind::false_;
  structured.name = "false";
  c.condition = structured;
  EXPECT_EQ(edit::apply(kText, c)->patch.replacement, "(false)");
}

TEST(EditEngine, MirrorNegatesYAndSwapsSides) {
  const auto r = edit::apply(kText, edit::Mirror{0});
  const std::string text = after(kText, r);
  EXPECT_NE(text.find("(pt :x 1 :y -2)"), std::string::npos) << text;
  EXPECT_NE(text.find("(regNamed :name far_right)"), std::string::npos) << text;
  EXPECT_NE(text.find(":angle_begin -100 :angle_span 90"), std::string::npos) << text;
  EXPECT_NE(text.find("(pt :x 0 :y 5) (pt :x 10 :y -5)"), std::string::npos) << text;
  // Twice is the identity.
  EXPECT_EQ(after(text, edit::apply(text, edit::Mirror{0})), kText);
  const std::string fixed = replace_once(kText, ":invertible true", ":invertible false");
  EXPECT_FALSE(edit::apply(fixed, edit::Mirror{0}).ok());
}

TEST(EditEngine, ReplaceNodeWritesOnlyWhatDiffers) {
  const ParseResult parsed = parse(kText);
  Step step = parsed.document.setplays[0].steps[1];
  step.wait_time = 9;
  const auto r = edit::apply(kText, edit::ReplaceNode{0, step.span.begin, step});
  // A step's own field: that step is written anew, nothing before or after it.
  EXPECT_EQ(r->patch.begin, step.span.begin);
  EXPECT_EQ(r->patch.end, step.span.end);
  EXPECT_EQ(r->document.setplays[0].steps[1].wait_time, 9u);
  // A point inside it: only the point.
  Step moved = parsed.document.setplays[0].steps[1];
  auto& rec = std::get<Rectangle>((*moved.condition->region)->value);
  rec.points[0] = std::get<Point>(parse("(setplay :name a :invertible false :steps (seq (step :id 0 :waitTime 0 :abortTime 0 :participants (list (at a (pt :x 4 :y 4))))))")
                                      .document.setplays[0].steps[0].participants[0].at->value);
  const auto p = edit::apply(kText, edit::ReplaceNode{0, moved.span.begin, moved});
  EXPECT_EQ(after(kText, p), replace_once(kText, "(pt :x 0 :y -5)", "(pt :x 4 :y 4)"));
}

TEST(EditEngine, ErrorsAreValues) {
  EXPECT_EQ(edit::apply(kText, edit::MoveParticipant{{0, 5, 0}, 0, 0}).error().message,
            "step 5 does not exist in setplay `demo` (it has 2 steps)");
  EXPECT_EQ(edit::apply(kText, edit::RenumberSteps{2}).error().message,
            "setplay 2 does not exist (the file has 1)");
  const auto broken = edit::apply("(setplay :name x", edit::RenumberSteps{0});
  EXPECT_FALSE(broken.ok());
  EXPECT_NE(broken.error().message.find("does not parse (1:"), std::string::npos) << broken.error().message;
  EXPECT_FALSE(edit::apply(kText, edit::MoveParticipant{{0, 0, 0}, std::nan(""), 0}).ok());
}

TEST(EditEngine, NothingToChangeIsAnEmptyPatch) {
  const auto r = edit::apply(kText, edit::MoveParticipant{{0, 0, 0}, 1, 2});
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r->patch.empty());
}

TEST(EditEngine, TheNewSetplayTemplateIsCanonicalAndValid) {
  const std::string text = edit::new_setplay_text("my corner!");
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics)) << text;
  EXPECT_EQ(parsed.document.setplays.at(0).name, "my_corner_");
  EXPECT_FALSE(has_errors(validate(parsed.document))) << text;
  EXPECT_EQ(print(parsed.document), text);
  // Its pitch is the default one: the receiver stands inside it, not off a smaller one.
  EXPECT_EQ(infer_profile(parsed.document).name, default_profile().name);
  const Transition& finish = parsed.document.setplays[0].steps.at(0).transitions.at(0);
  EXPECT_EQ(finish.kind, TransitionKind::finish);
  EXPECT_FALSE(finish.condition.has_value()) << "the pass is played, then the setplay finishes";
  ValidateOptions fcportugal;
  fcportugal.target = Target::fcportugal;
  EXPECT_FALSE(has_errors(validate(parsed.document, fcportugal))) << "the library reads it as it is";
}

// ------------------------------------------------------------ authoring: arrows, steps
PlayerRef role(const char* name) {
  PlayerRef p;
  p.role = name;
  return p;
}

TEST(EditEngine, AddActionStartsAPlayersDirectiveAndThenJoinsIt) {
  const auto pass = edit::apply(kText, edit::AddAction{{0, 0, 0}, role("kicker"),
                                                      std::string("(bto :players (list receiver))")});
  const std::string one = after(kText, pass);
  EXPECT_EQ(one, replace_once(kText, "(nextStep :id 1 :condition (true))",
                              "(nextStep :id 1 :condition (true)\n"
                              "          :directives (list \n"
                              "            (do :players (list kicker) :actions (list (bto :players (list receiver))))))"));
  // A second arrow of the same player: one more action of the same directive.
  Action run;
  run.kind = ActionKind::pos;
  run.name = "pos";
  Region point;
  Point pt;
  pt.value = PointXY{Number{5, {}}, Number{-2.5, {}}};
  point.value = pt;
  run.region = point;
  const auto then = edit::apply(one, edit::AddAction{{0, 0, 0}, role("kicker"), run});
  const std::string two = after(one, then);
  EXPECT_EQ(two, replace_once(one, "(bto :players (list receiver)))", "(bto :players (list receiver)) (pos :region (pt :x 5 :y -2.5)))"));
  // Another player: a directive of its own, after the first.
  const auto other = edit::apply(two, edit::AddAction{{0, 0, 0}, role("receiver"), std::string(" (shoot) ")});
  ASSERT_TRUE(other.ok()) << other.error().message;
  const auto& directives = other->document.setplays[0].steps[0].transitions[0].directives;
  ASSERT_EQ(directives.size(), 2u);
  EXPECT_EQ(directives[0].actions.size(), 2u);
  EXPECT_EQ(directives[1].players.at(0).role, "receiver");
  EXPECT_EQ(directives[1].actions.at(0).kind, ActionKind::shoot);
  EXPECT_EQ(edit::apply_patch(after(two, other), other->undo), two);
  EXPECT_NE(after(two, other).find("(playm ko_our)   ; kick-off"), std::string::npos) << "the comment stays";
}

TEST(EditEngine, AddActionRefusesWhatIsNotOneActionForAPlayer) {
  const PlayerRef kicker = role("kicker");
  EXPECT_EQ(edit::apply(kText, edit::AddAction{{0, 0, 4}, kicker, std::string("(shoot)")}).error().message,
            "transition 4 does not exist in step 0");
  const auto open = edit::apply(kText, edit::AddAction{{0, 0, 0}, kicker, std::string("(bto :players")});
  EXPECT_FALSE(open.ok());
  EXPECT_EQ(open.error().message.rfind("action fragment, column ", 0), 0u) << open.error().message;
  EXPECT_EQ(edit::apply(kText, edit::AddAction{{0, 0, 0}, kicker, std::string("(shoot) (hold)")}).error().message,
            "the action fragment is not one action");
  EXPECT_FALSE(edit::apply(kText, edit::AddAction{{0, 0, 0}, role("a b"), std::string("(shoot)")}).ok());
}

TEST(EditEngine, ANewStepFollowsTheBallOfTheStepItCopies) {
  // Without a pass: the positions and the lead player of step 0.
  const auto plain = edit::apply(kText, edit::AddStep{0, 0u});
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  const Step& copy = plain->document.setplays[0].steps.at(2);
  EXPECT_EQ(copy.id, 2u);
  EXPECT_EQ(copy.lead_player->role, "kicker");
  EXPECT_FALSE(copy.condition.has_value());
  ASSERT_EQ(copy.participants.size(), 2u);
  EXPECT_TRUE(copy.participants[0].at == plain->document.setplays[0].steps[0].participants[0].at);
  EXPECT_FALSE(copy.participants[1].at.has_value()) << "the receiver stays on the bench";
  // Step 0 passes to the receiver: the new step is the receiver's, begun when it has the ball.
  const std::string passing = after(kText, edit::apply(kText, edit::AddAction{{0, 0, 0}, role("kicker"),
                                                                              std::string("(bto :players (list receiver))")}));
  const auto next = edit::apply(passing, edit::AddStep{0, 0u});
  ASSERT_TRUE(next.ok()) << next.error().message;
  const Step& followed = next->document.setplays[0].steps.at(2);
  EXPECT_EQ(followed.lead_player->role, "receiver");
  ASSERT_TRUE(followed.condition.has_value());
  EXPECT_EQ(followed.condition->kind, ConditionKind::bowner);
  EXPECT_EQ(followed.condition->players.at(0).role, "receiver");
  const Step& from = next->document.setplays[0].steps.at(0);
  EXPECT_TRUE(followed.participants[0].at == from.participants[0].at) << "the kicker stands where it stood";
  EXPECT_NE(after(passing, next).find("(step :id 2 :waitTime 0 :abortTime 0 \n"), std::string::npos) << after(passing, next);
  EXPECT_NE(after(passing, next).find(":condition (bowner :players (list receiver))"), std::string::npos);
  // A forbidden pass (`dont`) gives no one the ball.
  const std::string forbidding = replace_once(passing, "(do :players", "(dont :players");
  const auto dont = edit::apply(forbidding, edit::AddStep{0, 0u});
  ASSERT_TRUE(dont.ok()) << dont.error().message;
  EXPECT_EQ(dont->document.setplays[0].steps.at(2).lead_player->role, "kicker");
}

}  // namespace
}  // namespace setplay
