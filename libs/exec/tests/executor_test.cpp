// setplay::exec: messages in, beliefs and directives out, for every rule of docs/engine.md
// (lost S, lost step message, duplicates, reordering, lead change, abort and finish
// broadcasts, giving up, the re-send rule), on a hand-driven world and channel.
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <memory>

#include "exec_test_support.hpp"
#include "setplay/exec/executor.hpp"

namespace setplay::exec {
namespace {

// Roles a (lead of step 0) and b (lead of step 1). Step 0 -> 1 when a owns the ball
// (a passes to b, b intercepts); step 1, entered when b owns the ball: abort in ki_opp,
// finish in play_on (b shoots), else nothing.
const char* kPlay = R"((setplay :name t :id 3
 :players (list (playerRole :roleName a) (playerRole :roleName b))
 :steps (seq
  (step :id 0 :abortTime 20 :condition (playm ck_our) :leadPlayer a
   :participants (list (at a (pt :x 1 :y 0)) (at b (pt :x 10 :y 0)))
   :transitions (list (nextStep :id 1 :condition (bowner :players a)
     :directives (list (do :players a :actions (bto :players b)) (do :players b :actions (intercept))))))
  (step :id 1 :abortTime 20 :condition (bowner :players b) :leadPlayer b
   :participants (list (at a (pt :x 2 :y 0)) (at b (pt :x 11 :y 0)))
   :transitions (list (abort :condition (playm ki_opp))
                      (finish :condition (playm play_on) :directives (list (do :players b :actions (shoot))))))))
)";

class FakeWorld : public WorldView {
 public:
  FakeWorld() : profile_(*find_profile("rcss2d")) {
    players_ = {{Team::our, 2, {1, 0}, {}}, {Team::our, 3, {10, 0}, {}}, {Team::our, 4, {-20, 0}, {}}};
  }
  const FieldProfile& profile() const override { return profile_; }
  Vec2 ball() const override { return ball_; }
  Vec2 ball_velocity() const override { return {}; }
  std::span<const PlayerState> players() const override { return players_; }
  std::optional<PlayerId> ball_owner() const override { return owner; }
  std::string_view play_mode() const override { return mode; }
  std::uint32_t time() const override { return now; }
  Score score() const override { return {}; }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

  std::optional<PlayerId> owner;
  std::string mode = "ck_our";
  std::uint32_t now = 0;

 private:
  const FieldProfile& profile_;
  std::vector<PlayerState> players_;
  Vec2 ball_{1, 0};
};

// A channel the test controls: what is sent waits in `sent` until the test delivers it.
class Bus {
 public:
  class End final : public TeamChannel {
   public:
    End(Bus& bus, std::uint32_t number) : bus_(bus), number_(number) {}
    void send(std::string_view text) override { bus_.sent.push_back({std::string(text), number_}); }
    std::optional<Heard> receive() override {
      if (inbox.empty()) return std::nullopt;
      Heard h = inbox.front();
      inbox.pop_front();
      return h;
    }
    std::deque<Heard> inbox;

   private:
    Bus& bus_;
    std::uint32_t number_;
  };
  End& join(std::uint32_t number) {
    ends[number] = std::make_unique<End>(*this, number);
    return *ends[number];
  }
  // Everything sent so far reaches everyone but the listed robots.
  void deliver_all(std::vector<std::uint32_t> deaf = {}) {
    for (const Heard& h : sent)
      for (auto& [number, end] : ends)
        if (number != h.sender && std::find(deaf.begin(), deaf.end(), number) == deaf.end()) end->inbox.push_back(h);
    sent.clear();
  }
  void drop_all() { sent.clear(); }
  std::vector<Heard> sent;
  std::map<std::uint32_t, std::unique_ptr<End>> ends;
};

class Team3 : public ::testing::Test {
 protected:
  Team3() : setplay(parse_one(kPlay)) {
    ExecutorOptions options;
    options.report_copies = true;  // the tests look at why a message was ignored
    for (std::uint32_t n : {2u, 3u, 4u}) robots[n] = std::make_unique<Executor>(setplay, n, bus.join(n), options);
  }
  Executor& r(std::uint32_t n) { return *robots[n]; }
  // One cycle: everyone updates, then hears what was sent (except the deaf), then time moves.
  void cycle(std::vector<std::uint32_t> deaf = {}) {
    for (auto& [n, e] : robots) e->update(world);
    bus.deliver_all(deaf);
    for (auto& [n, e] : robots) e->listen(world);
    ++world.now;
  }
  void start() {
    const auto roles = select_participants(setplay, world, {});
    ASSERT_TRUE(roles) << roles.error().message;
    r(2).start(*roles, world);
  }
  static bool has(const std::vector<ExecEvent>& events, ExecEvent::Kind kind, const std::string& text = "") {
    for (const ExecEvent& e : events)
      if (e.kind == kind && (text.empty() || e.text == text || e.reason == text)) return true;
    return false;
  }

  Setplay setplay;
  FakeWorld world;
  Bus bus;
  std::map<std::uint32_t, std::unique_ptr<Executor>> robots;
};

TEST(Messages, EncodeAndDecodeTheLibrarysForms) {
  TeamMessage start;
  start.players = {10, 7, 11};
  EXPECT_EQ(encode_message(start), "S0 10 7 11");
  EXPECT_EQ(decode_message("S0 10 7 11"), start);
  TeamMessage inverted = start;
  inverted.setplay_id = 6;
  inverted.inverted = true;
  EXPECT_EQ(encode_message(inverted), "S-6 10 7 11");
  EXPECT_EQ(decode_message("S-6 10 7 11"), inverted);
  TeamMessage step;
  step.kind = TeamMessage::Kind::transition;
  step.step = 1, step.next = 2;
  EXPECT_EQ(encode_message(step), "1 2");
  EXPECT_EQ(decode_message("1 2"), step);
  // `<s> -1`: in step s, no next step chosen yet (the thesis' old end form reads so too).
  TeamMessage waiting;
  waiting.kind = TeamMessage::Kind::waiting;
  waiting.step = 2;
  EXPECT_EQ(encode_message(waiting), "2 -1");
  EXPECT_EQ(decode_message("2 -1"), waiting);
  TeamMessage finished;
  finished.kind = TeamMessage::Kind::end;
  finished.finished = true;
  EXPECT_EQ(encode_message(finished), "-1 1");
  EXPECT_EQ(decode_message("-1 1"), finished);
  TeamMessage aborted = finished;
  aborted.finished = false;
  EXPECT_EQ(encode_message(aborted), "-1 -1");
  EXPECT_EQ(decode_message("-1 -1"), aborted);
  for (const char* bad : {"", "S", "S 1", "S-", "S- 6", "S--6", "S-6 -1", "1", "1 2 3", "1 -2", "-1 2", "-1 0",
                          "-2 1", "x y", "S1 -4", "1 2x", "99999999999 1"})
    EXPECT_FALSE(decode_message(bad)) << bad;
}

TEST(Participants, StartMessageRoundTripsThroughTheRoleOrder) {
  const Setplay setplay = parse_one(kPlay);
  const RoleTable roles = {{"a", 7}, {"b", 9}};
  const TeamMessage start = start_message(setplay, roles);
  EXPECT_EQ(encode_message(start), "S3 7 9");
  EXPECT_EQ(roles_from_start(setplay, start), roles);
  TeamMessage short_one = start;
  short_one.players.pop_back();
  EXPECT_FALSE(roles_from_start(setplay, short_one));
  TeamMessage other = start;
  other.setplay_id = 4;
  EXPECT_FALSE(roles_from_start(setplay, other));
}

TEST_F(Team3, TheSMessageGivesEveryRobotItsRoleAndTheStartingStep) {
  start();
  EXPECT_EQ(bus.sent.size(), 1u);
  EXPECT_EQ(bus.sent[0].text, "S3 2 3");
  cycle();  // heard at the end of cycle 0; everybody enters step 0 in cycle 1
  cycle();
  EXPECT_EQ(r(3).role(), "b");
  EXPECT_EQ(r(4).role(), "");  // heard it, takes no part
  for (std::uint32_t n : {2u, 3u, 4u}) {
    EXPECT_EQ(r(n).phase(), Phase::running) << n;
    EXPECT_EQ(r(n).step(), 0u) << n;
    EXPECT_EQ(r(n).lead(), 2u) << n;
  }
  ASSERT_NE(r(3).place(), nullptr);
  EXPECT_EQ(r(4).place(), nullptr);
}

TEST_F(Team3, ARobotThatMissesTheSMessageStaysOutsideUntilARepeatReachesIt) {
  start();
  cycle({3});  // robot 3 does not hear S
  EXPECT_EQ(r(3).phase(), Phase::outside);
  EXPECT_EQ(r(3).directives().actions.size(), 0u);
  cycle();  // the initiator re-sends it (no step change acknowledged yet)
  EXPECT_TRUE(has(r(2).take_events(), ExecEvent::Kind::resent, "S3 2 3"));
  EXPECT_EQ(r(3).phase(), Phase::waiting);
  EXPECT_EQ(r(3).role(), "b");
}

TEST_F(Team3, ALostStepMessageLeavesTheRobotInTheOldStepUntilTheReSend) {
  start();
  cycle();
  cycle();
  world.owner = PlayerId{Team::our, 2};
  cycle({3});  // a fires 0 -> 1; b does not hear it
  EXPECT_EQ(r(2).awaited(), 1u);
  EXPECT_EQ(r(4).awaited(), 1u);
  EXPECT_EQ(r(3).step(), 0u);
  EXPECT_FALSE(r(3).awaited());
  EXPECT_TRUE(r(3).directives().actions.empty());
  EXPECT_EQ(r(2).directives().actions.at(0).kind, ActionKind::bto);
  cycle();  // the re-send reaches b: it intercepts
  EXPECT_EQ(r(3).awaited(), 1u);
  ASSERT_EQ(r(3).directives().actions.size(), 1u);
  EXPECT_EQ(r(3).directives().actions[0].kind, ActionKind::intercept);
}

TEST_F(Team3, DuplicatesChangeNothing) {
  start();
  cycle();
  cycle();
  world.owner = PlayerId{Team::our, 2};
  cycle();
  const auto serial = r(3).directives().actions_serial;
  r(3).take_events();
  bus.ends[3]->inbox.push_back({"0 1", 2});
  bus.ends[3]->inbox.push_back({"S3 2 3", 2});
  r(3).listen(world);
  EXPECT_EQ(r(3).directives().actions_serial, serial);
  EXPECT_EQ(r(3).awaited(), 1u);
  const auto events = r(3).take_events();
  EXPECT_TRUE(has(events, ExecEvent::Kind::ignored, "already known"));
  EXPECT_TRUE(has(events, ExecEvent::Kind::ignored, "already started"));
  EXPECT_FALSE(has(events, ExecEvent::Kind::heard));
}

TEST_F(Team3, AReorderedOldMessageIsStaleAndALaterOneCatchesUp) {
  start();
  cycle();
  cycle();
  // Robot 4 hears step 1's news before step 0's.
  r(4).take_events();
  bus.ends[4]->inbox.push_back({"1 5", 3});  // from b, lead of step 1 (step 5 does not exist: only awaited)
  r(4).listen(world);
  EXPECT_EQ(r(4).step(), 1u);  // caught up: entered step 1 on b's word
  EXPECT_EQ(r(4).awaited(), 5u);
  EXPECT_EQ(r(4).lead(), 3u);
  bus.ends[4]->inbox.push_back({"0 1", 2});  // the older message arrives late
  r(4).listen(world);
  EXPECT_EQ(r(4).step(), 1u);
  EXPECT_EQ(r(4).awaited(), 5u);
  EXPECT_TRUE(has(r(4).take_events(), ExecEvent::Kind::ignored, "about a step this robot has left"));
}

TEST_F(Team3, TheLeadChangesWithTheStepAndOnlyTheLeadDecides) {
  start();
  cycle();
  cycle();
  world.owner = PlayerId{Team::our, 2};
  cycle();  // 0 -> 1 fired by a
  r(2).take_events();
  world.owner = PlayerId{Team::our, 3};
  world.mode = "play_on";
  cycle();  // step 1 entered by all: b leads, and finishes at once (waitTime 0)
  for (std::uint32_t n : {2u, 3u, 4u}) EXPECT_EQ(r(n).lead(), 3u) << n;
  EXPECT_FALSE(r(2).leads());
  const auto b_events = r(3).take_events();
  EXPECT_TRUE(has(b_events, ExecEvent::Kind::transition_fired));
  EXPECT_TRUE(has(b_events, ExecEvent::Kind::sent, "-1 1"));
  EXPECT_FALSE(has(r(2).take_events(), ExecEvent::Kind::transition_fired));
  EXPECT_EQ(r(3).phase(), Phase::finished);
  ASSERT_EQ(r(3).directives().actions.size(), 1u);
  EXPECT_EQ(r(3).directives().actions[0].kind, ActionKind::shoot);
  // The others heard "-1 1": finished, as the lead did.
  EXPECT_EQ(r(2).phase(), Phase::finished);
  EXPECT_EQ(r(4).phase(), Phase::finished);
}

TEST_F(Team3, AnAbortIsBroadcastAndEndsEveryRobot) {
  start();
  cycle();
  cycle();
  world.owner = PlayerId{Team::our, 2};
  cycle();
  world.owner = PlayerId{Team::our, 3};
  world.mode = "ki_opp";
  cycle();  // b enters step 1 and takes the abort transition
  const auto b_events = r(3).take_events();
  EXPECT_TRUE(has(b_events, ExecEvent::Kind::sent, "-1 -1"));
  EXPECT_TRUE(has(b_events, ExecEvent::Kind::aborted, "step 1 took its abort transition"));
  for (std::uint32_t n : {2u, 3u, 4u}) {
    EXPECT_EQ(r(n).phase(), Phase::aborted) << n;
    EXPECT_TRUE(r(n).directives().actions.empty()) << n;
  }
  EXPECT_EQ(r(2).end_reason(), "the lead ended step 1");
}

TEST_F(Team3, ARobotThatHearsNothingGivesUpAfterTheAbortTime) {
  start();
  cycle();
  cycle();  // all in step 0 since cycle 1
  world.owner = PlayerId{Team::our, 2};
  // a fires 0 -> 1 and nobody ever hears a step message again.
  for (int i = 0; i < 30; ++i) cycle({3, 4});
  EXPECT_EQ(r(3).phase(), Phase::aborted);
  EXPECT_EQ(r(3).end_reason(), "step 0 outlived its abortTime of 20 cycles");
  EXPECT_EQ(r(2).phase(), Phase::aborted);  // a, too: step 1 was never entered
  // Only the lead announces its end: a was still the lead of step 0.
  bool a_sent_end = false, b_sent = false;
  for (const ExecEvent& e : r(2).take_events()) a_sent_end = a_sent_end || (e.kind == ExecEvent::Kind::sent && e.text == "-1 -1");
  for (const ExecEvent& e : r(3).take_events()) b_sent = b_sent || e.kind == ExecEvent::Kind::sent;
  EXPECT_TRUE(a_sent_end);
  EXPECT_FALSE(b_sent);
}

TEST_F(Team3, TheLeadReSendsUntilTheNextLeadIsHeardAndTheEndAFewTimes) {
  start();
  cycle();
  cycle();
  world.owner = PlayerId{Team::our, 2};
  cycle();  // "0 1"
  r(2).take_events();
  cycle();
  EXPECT_TRUE(has(r(2).take_events(), ExecEvent::Kind::resent, "0 1"));
  world.owner = PlayerId{Team::our, 3};
  world.mode = "play_on";
  cycle();  // b enters step 1 and sends "-1 1": a hears the next lead, stops
  r(2).take_events();
  cycle();
  EXPECT_FALSE(has(r(2).take_events(), ExecEvent::Kind::resent));
  int end_resends = 0;
  for (int i = 0; i < 100; ++i) {  // 1, 2, 4, 8, then every 8 cycles
    cycle();
    for (const ExecEvent& e : r(3).take_events()) end_resends += e.kind == ExecEvent::Kind::resent;
  }
  EXPECT_EQ(end_resends, 10);
}

TEST_F(Team3, TheOldEndFormIsReadAsWaitingAndNeverEndsTheSetplay) {
  start();
  cycle();
  cycle();
  world.owner = PlayerId{Team::our, 2};
  cycle({3});  // a fires 0 -> 1; b does not hear it and stays in step 0
  r(4).take_events();
  // The library's lead of step 1 says "1 -1" (in step 1, no next step chosen yet): robot 4,
  // awaiting step 1, learns that the lead is there; nobody ends.
  bus.ends[4]->inbox.push_back({"1 -1", 3});
  r(4).listen(world);
  EXPECT_EQ(r(4).phase(), Phase::running);
  EXPECT_EQ(r(4).step(), 1u);
  EXPECT_EQ(r(4).lead(), 3u);
  EXPECT_TRUE(has(r(4).take_events(), ExecEvent::Kind::heard, "1 -1"));
  bus.ends[4]->inbox.push_back({"1 -1", 3});  // repeated while the lead waits
  r(4).listen(world);
  EXPECT_EQ(r(4).phase(), Phase::running);
  EXPECT_TRUE(has(r(4).take_events(), ExecEvent::Kind::ignored, "already known"));
  bus.ends[3]->inbox.push_back({"1 -1", 2});  // robot 3 awaits nothing: it is in step 0
  r(3).listen(world);
  EXPECT_EQ(r(3).phase(), Phase::running);
  EXPECT_EQ(r(3).step(), 0u);
}

TEST(Messages, TheInvertedCopyStartsWithSMinusItsIdAndOnlyTheCopyFollowsIt) {
  const Setplay play = parse_one(kPlay);
  FakeWorld world;
  Bus bus;
  ExecutorOptions mirrored;
  mirrored.inverted = true;
  Executor starter(play, 2, bus.join(2), mirrored);
  Executor copy(play, 3, bus.join(3), mirrored);
  Executor original(play, 4, bus.join(4));
  const auto roles = select_participants(play, world, {});
  ASSERT_TRUE(roles) << roles.error().message;
  starter.start(*roles, world);
  ASSERT_EQ(bus.sent.size(), 1u);
  EXPECT_EQ(bus.sent[0].text, "S-3 2 3");
  bus.deliver_all();
  copy.listen(world);
  original.listen(world);
  EXPECT_EQ(copy.phase(), Phase::waiting);
  EXPECT_EQ(copy.role(), "b");
  EXPECT_EQ(original.phase(), Phase::outside);
}

TEST_F(Team3, TheInitiatorChoosesParticipantsByDistanceAndTheGoalkeeperNever) {
  SelectionOptions options;
  auto roles = select_participants(setplay, world, options);
  ASSERT_TRUE(roles) << roles.error().message;
  EXPECT_EQ(*roles, (RoleTable{{"a", 2}, {"b", 3}}));
  options.goalkeeper = 3;
  roles = select_participants(setplay, world, options);
  ASSERT_TRUE(roles) << roles.error().message;
  EXPECT_EQ(*roles, (RoleTable{{"a", 2}, {"b", 4}}));
}

// What the rules evaluate, node by node: abortCond every cycle, the awaited step's
// condition until it holds, the lead's transitions in order up to the one that fires.
TEST(EvaluatedConditions, TheRulesOfAnUpdateAreRecordedWithEveryNode) {
  const Setplay play = parse_one(R"((setplay :name w :id 1
 :players (list (playerRole :roleName a) (playerRole :roleName b))
 :abortCond (playm ki_opp)
 :steps (seq
  (step :id 0 :waitTime 1 :condition (playm ck_our) :leadPlayer a
   :participants (list (at a (pt :x 1 :y 0)) (at b (pt :x 10 :y 0)))
   :transitions (list (abort :condition (and (playm gk_our) (not (bowner :players b))))
                      (nextStep :id 1 :condition (or (bowner :players b) (bowner :players a)))))
  (step :id 1 :condition (bowner :players b) :leadPlayer b
   :participants (list (at a (pt :x 2 :y 0)) (at b (pt :x 11 :y 0))))))
)");
  FakeWorld world;
  Bus bus;
  ExecutorOptions options;
  options.record_conditions = true;
  Executor a(play, 2, bus.join(2), options);
  Executor quiet(play, 2, bus.join(5));  // the same robot without recording
  const auto roles = select_participants(play, world, {});
  ASSERT_TRUE(roles) << roles.error().message;
  a.start(*roles, world);
  quiet.start(*roles, world);
  using Source = EvaluatedCondition::Source;
  auto sources = [&] {
    std::vector<std::pair<Source, std::uint32_t>> out;
    for (const EvaluatedCondition& c : a.evaluated()) out.emplace_back(c.source, c.step * 10 + c.transition);
    return out;
  };

  // Cycle 0: abortCond, then step 0's condition (it holds: entered); waitTime 1 not over.
  a.update(world);
  quiet.update(world);
  EXPECT_EQ(sources(), (std::vector<std::pair<Source, std::uint32_t>>{{Source::abort_condition, 0},
                                                                      {Source::step_condition, 0}}));
  EXPECT_FALSE(a.evaluated()[0].report.value);
  EXPECT_TRUE(a.evaluated()[1].report.value);
  EXPECT_TRUE(quiet.evaluated().empty());

  // Cycle 1: the lead's transitions, every operand of and/or/not evaluated, none holds.
  world.now = 1;
  a.update(world);
  quiet.update(world);
  ASSERT_EQ(sources(), (std::vector<std::pair<Source, std::uint32_t>>{{Source::abort_condition, 0},
                                                                      {Source::transition, 0},
                                                                      {Source::transition, 1}}));
  const ConditionReport& abort = a.evaluated()[1].report;
  EXPECT_EQ(abort.name, "and");
  EXPECT_FALSE(abort.value);
  ASSERT_EQ(abort.operands.size(), 2u);  // (playm gk_our) is false; (not ...) is still evaluated
  EXPECT_FALSE(abort.operands[0].value);
  EXPECT_TRUE(abort.operands[1].value);
  ASSERT_EQ(abort.operands[1].operands.size(), 1u);
  EXPECT_FALSE(abort.operands[1].operands[0].value);
  EXPECT_FALSE(a.evaluated()[2].report.value);
  EXPECT_EQ(a.evaluated()[2].report.operands.size(), 2u);

  // Cycle 2: b owns the ball; the second transition fires, and its event carries the
  // very report that was recorded. Recording changes no decision.
  world.now = 2;
  world.owner = PlayerId{Team::our, 3};
  a.update(world);
  quiet.update(world);
  EXPECT_EQ(a.awaited(), std::optional<std::uint32_t>(1));
  EXPECT_EQ(quiet.awaited(), a.awaited());
  ASSERT_EQ(a.evaluated().size(), 3u);
  EXPECT_TRUE(a.evaluated()[2].report.value);
  EXPECT_TRUE(a.evaluated()[2].report.operands[0].value);
  EXPECT_FALSE(a.evaluated()[2].report.operands[1].value);
  bool fired = false;
  for (const ExecEvent& e : a.take_events())
    if (e.kind == ExecEvent::Kind::transition_fired) {
      fired = true;
      ASSERT_TRUE(e.report);
      EXPECT_TRUE(e.report->value);
      EXPECT_EQ(e.report->operands.size(), 2u);
    }
  EXPECT_TRUE(fired);

  // Cycle 3: awaiting step 1: abortCond and step 1's condition, then its entry.
  world.now = 3;
  a.update(world);
  EXPECT_EQ(sources(), (std::vector<std::pair<Source, std::uint32_t>>{{Source::abort_condition, 0},
                                                                      {Source::step_condition, 10}}));
  EXPECT_EQ(a.step(), std::optional<std::uint32_t>(1));
}

}  // namespace
}  // namespace setplay::exec
