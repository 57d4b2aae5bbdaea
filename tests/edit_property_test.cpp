// The edit engine's promises over the library files and many generated setplays, under
// random command sequences: the text outside the patch is unchanged (and the patch lies
// inside the node the command addresses), the new text parses without errors to the
// model the command describes, and the undo patch restores the text byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "setplay/core/edit.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay_generator.hpp"
#include "test_random.hpp"
#include "valid_setplay.hpp"

namespace setplay {
namespace {

constexpr std::uint64_t kGenerated = 1200;
constexpr int kCommandsPerText = 6;

using testgen::Random;

// A coordinate from -50 to 50 in steps of 0.05.
double coordinate(Random& rng) { return static_cast<double>(rng.below(2001)) / 20.0 - 50.0; }

std::vector<std::string> roles_of(const Setplay& s) {
  std::vector<std::string> roles;
  for (const PlayerRef& p : s.players)
    if (p.is_role()) roles.push_back(p.role);
  return roles;
}

std::vector<std::uint32_t> region_offsets(const Setplay& s) {
  std::vector<std::uint32_t> out;
  for (const Step& st : s.steps)
    for (const Participant& p : st.participants)
      if (p.at) out.push_back(p.at->span.begin);
  return out;
}

// A command that is mostly meaningful for `doc`, sometimes not (an error is fine then).
edit::Command random_command(Random& rng, const Document& doc) {
  const std::uint32_t sp = rng.below(doc.setplays.size());
  const Setplay& s = doc.setplays[sp];
  const std::uint32_t st = rng.percent(95) ? rng.below(s.steps.size()) : 99;
  const Step* step = st < s.steps.size() ? &s.steps[st] : nullptr;
  const std::uint32_t participants = step ? static_cast<std::uint32_t>(step->participants.size()) : 1;
  const std::uint32_t transitions = step ? static_cast<std::uint32_t>(step->transitions.size()) : 1;
  const std::uint32_t pa = rng.below(participants + 1);
  const std::uint32_t tr = rng.below(transitions + (rng.percent(10) ? 1 : 0));
  const std::vector<std::string> roles = roles_of(s);
  switch (rng.below(23)) {
    case 22:  // an arrow key on the field
      return edit::NudgeParticipant{{sp, st, pa}, static_cast<edit::Direction>(rng.below(4)),
                                    static_cast<edit::NudgeSize>(rng.below(3))};
    case 20: {  // an arrow drawn on the field: one more action for a player
      static const char* const kActions[] = {
          "(bto :players (list a))", "(pos :region (pt :x 12 :y -3.5))", "(shoot)",
          "(bto :region (pt :x 20 :y 4))", "(dribble :region (pt", "(hold) (shoot)"};
      edit::AddAction c{{sp, st, tr}, PlayerRef{}, std::string(kActions[rng.below(std::size(kActions))])};
      c.player.role = !roles.empty() && rng.percent(90) ? roles[rng.below(roles.size())] : "a";
      return c;
    }
    case 19: {  // the inspector's form edit: a step with another waitTime and one participant fewer
      if (step == nullptr) return edit::RenumberSteps{sp};
      Step changed = *step;
      changed.wait_time += 3;
      if (!changed.participants.empty() && rng.percent(50)) changed.participants.pop_back();
      return edit::ReplaceNode{sp, step->span.begin, changed};
    }
    case 0: return edit::MoveParticipant{{sp, st, pa}, coordinate(rng), coordinate(rng)};
    case 1: return edit::TranslateParticipant{{sp, st, pa}, coordinate(rng) / 10, coordinate(rng) / 10};
    case 2: {
      const auto offsets = region_offsets(s);
      edit::MoveRegionHandle c;
      c.setplay = sp;
      c.region_offset = offsets.empty() ? 0 : offsets[rng.below(offsets.size())];
      c.handle = static_cast<edit::RegionHandle>(rng.below(7));
      c.index = rng.below(3);
      c.x = coordinate(rng);
      c.y = coordinate(rng);
      if (c.handle == edit::RegionHandle::body) c.x /= 10, c.y /= 10;
      return c;
    }
    case 3:
      return edit::SetStepNumber{{sp, st}, static_cast<edit::StepField>(rng.below(3)), rng.below(40)};
    case 4: {
      edit::SetLeadPlayer c{{sp, st}, std::nullopt};
      if (!roles.empty() && rng.percent(80)) {
        c.player = PlayerRef{};
        c.player->role = roles[rng.below(roles.size())];
      }
      return c;
    }
    case 5: {
      edit::AddStep c{sp, std::nullopt};
      if (rng.percent(70)) c.copy_from = st;
      return c;
    }
    case 6: return edit::RemoveStep{{sp, st}};
    case 7: return edit::RenumberSteps{sp};
    case 8: {
      edit::AddParticipant c{{sp, st}, PlayerRef{}, std::nullopt, std::nullopt};
      c.player.role = rng.percent(50) && !roles.empty() ? roles[rng.below(roles.size())]
                                                       : "newRole" + std::to_string(rng.below(5));
      if (rng.percent(60)) c.x = coordinate(rng), c.y = coordinate(rng);
      return c;
    }
    case 9: return edit::RemoveParticipant{{sp, st, pa}};
    case 10: {
      const std::uint32_t target = s.steps.empty() ? 0 : s.steps[rng.below(s.steps.size())].id;
      return edit::AddTransition{{sp, st}, static_cast<TransitionKind>(rng.below(3)), target};
    }
    case 11: return edit::RemoveTransition{{sp, st, tr}};
    case 12: return edit::MoveTransition{{sp, st, tr}, rng.below(transitions)};
    case 13: {
      const std::uint32_t target = s.steps.empty() ? 0 : s.steps[rng.below(s.steps.size())].id;
      return edit::SetTransitionTarget{{sp, st, tr}, static_cast<TransitionKind>(rng.below(3)), target};
    }
    case 14: {
      static const char* const kConditions[] = {
          "(true)", "(playm play_on)", "(and (time > 5) (not (false)))", "(bpos :region (regNamed :name far_left))",
          "(canShoot", "(true)) (x", "(ppos :players (list a) :min 1 :max 2 :region (pt :x 1 :y 2))"};
      edit::SetCondition c;
      c.place = static_cast<edit::ConditionPlace>(rng.below(3));
      c.at = {sp, st, tr};
      if (rng.percent(90)) c.condition = std::string(kConditions[rng.below(std::size(kConditions))]);
      return c;
    }
    case 15: {
      static const char* const kDirectives[] = {
          "(do :players (list a) :actions (list (hold)))",
          "(dont :players (list (player :team our :number 3)) :actions (list (shoot)))",
          "(do :players (list a)", "(do :players (list b) :actions (list (pos :region (pt :x 3 :y -4)))))"};
      const std::uint32_t directives =
          step && tr < step->transitions.size() ? static_cast<std::uint32_t>(step->transitions[tr].directives.size()) : 0;
      return edit::SetDirective{{sp, st, tr}, rng.below(directives + 1),
                                std::string(kDirectives[rng.below(std::size(kDirectives))])};
    }
    case 16: return edit::RemoveDirective{{sp, st, tr}, rng.below(3)};
    case 17: {
      edit::RenameRole c{sp, roles.empty() ? "nobody" : roles[rng.below(roles.size())], ""};
      c.to = rng.percent(15) && !roles.empty() ? roles[rng.below(roles.size())]
             : rng.percent(20) && !c.from.empty() ? c.from + "x"
                                                 : "renamed" + std::to_string(rng.below(9));
      return c;
    }
    default: return edit::Mirror{sp};
  }
}

// The span of the node a command addresses, in the text before it: the patch lies inside.
Span addressed_span(const Document& doc, const edit::Command& command) {
  auto setplay_span = [&](std::uint32_t sp) { return doc.setplays.at(sp).span; };
  auto step_span = [&](std::uint32_t sp, std::uint32_t st) {
    const Setplay& s = doc.setplays.at(sp);
    return st < s.steps.size() ? s.steps[st].span : s.span;
  };
  if (const auto* c = std::get_if<edit::MoveParticipant>(&command)) {
    const Step& st = doc.setplays.at(c->at.setplay).steps.at(c->at.step);
    return st.participants.at(c->at.participant).span;
  }
  if (const auto* c = std::get_if<edit::TranslateParticipant>(&command)) {
    const Step& st = doc.setplays.at(c->at.setplay).steps.at(c->at.step);
    return st.participants.at(c->at.participant).span;
  }
  if (const auto* c = std::get_if<edit::NudgeParticipant>(&command)) {
    const Step& st = doc.setplays.at(c->at.setplay).steps.at(c->at.step);
    return st.participants.at(c->at.participant).span;
  }
  if (const auto* c = std::get_if<edit::SetStepNumber>(&command)) {
    // A new id also changes the nextSteps that lead to the step.
    return c->field == edit::StepField::id ? setplay_span(c->at.setplay)
                                           : step_span(c->at.setplay, c->at.step);
  }
  if (const auto* c = std::get_if<edit::SetLeadPlayer>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::RemoveTransition>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::MoveTransition>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::SetTransitionTarget>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::AddTransition>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::SetDirective>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::RemoveDirective>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::AddAction>(&command)) return step_span(c->at.setplay, c->at.step);
  if (const auto* c = std::get_if<edit::ReplaceNode>(&command)) {
    for (const Step& st : doc.setplays.at(c->setplay).steps)
      if (st.span.begin == c->offset) return st.span;
  }
  std::uint32_t sp = 0;
  std::visit([&](const auto& c) {
    if constexpr (requires { c.at.setplay; }) sp = c.at.setplay;
    else sp = c.setplay;
  }, command);
  return setplay_span(sp);
}

// What the command says about the new model, checked apart from the engine's own check.
void check_described(const Document& before, const Document& after, const edit::Command& command,
                     const std::string& where) {
  if (const auto* c = std::get_if<edit::MoveParticipant>(&command)) {
    const Participant& p = after.setplays[c->at.setplay].steps[c->at.step].participants[c->at.participant];
    ASSERT_TRUE(p.at.has_value()) << where;
    if (const auto* point = std::get_if<Point>(&p.at->value)) {
      if (const auto* xy = std::get_if<PointXY>(&point->value)) {
        EXPECT_NEAR(xy->x.value, c->x, 1e-6) << where;
        EXPECT_NEAR(xy->y.value, c->y, 1e-6) << where;
      }
    }
  }
  if (const auto* c = std::get_if<edit::SetStepNumber>(&command)) {
    const Step& st = after.setplays[c->at.setplay].steps[c->at.step];
    const std::uint32_t got = c->field == edit::StepField::id ? st.id
                              : c->field == edit::StepField::wait_time ? st.wait_time : st.abort_time;
    EXPECT_EQ(got, c->value) << where;
  }
  if (const auto* c = std::get_if<edit::AddStep>(&command)) {
    EXPECT_EQ(after.setplays[c->setplay].steps.size(), before.setplays[c->setplay].steps.size() + 1) << where;
    if (c->copy_from) {
      // The context defaults: the copied step's positions; the pass's receiver leads.
      const Step& from = before.setplays[c->setplay].steps[*c->copy_from];
      const Step& added = after.setplays[c->setplay].steps.back();
      ASSERT_EQ(added.participants.size(), from.participants.size()) << where;
      for (std::size_t i = 0; i < from.participants.size(); ++i)
        EXPECT_TRUE(added.participants[i].at == from.participants[i].at) << where;
      std::optional<PlayerRef> receiver;
      auto find = [&](auto&& self, const Action& a) -> void {
        if (receiver) return;
        if (a.kind == ActionKind::bto && !a.players.empty()) receiver = a.players[0];
        for (const Action& sub : a.actions) self(self, sub);
      };
      for (const Transition& t : from.transitions)
        for (const Directive& d : t.directives)
          if (!d.forbid)
            for (const Action& a : d.actions) find(find, a);
      EXPECT_TRUE(added.lead_player == (receiver ? receiver : from.lead_player)) << where;
      EXPECT_EQ(added.condition.has_value(), receiver.has_value()) << where;
    }
  }
  if (const auto* c = std::get_if<edit::RemoveStep>(&command)) {
    EXPECT_EQ(after.setplays[c->at.setplay].steps.size() + 1, before.setplays[c->at.setplay].steps.size()) << where;
  }
  if (const auto* c = std::get_if<edit::RenumberSteps>(&command)) {
    const auto& steps = after.setplays[c->setplay].steps;
    for (std::uint32_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i].id, i) << where;
  }
  if (const auto* c = std::get_if<edit::RenameRole>(&command)) {
    std::size_t old_before = 0, old_after = 0, new_after = 0;
    // Role references, through the JSON form: every "role" field.
    auto count = [](const Setplay& s, const std::string& role) {
      std::size_t n = 0;
      auto walk = [&](auto&& self, const nlohmann::json& j) -> void {
        if (j.is_object()) {
          for (auto it = j.begin(); it != j.end(); ++it) {
            if (it.key() == "role" && it.value() == role) ++n;
            self(self, it.value());
          }
        } else if (j.is_array()) {
          for (const auto& e : j) self(self, e);
        }
      };
      walk(walk, to_json(s));
      return n;
    };
    old_before = count(before.setplays[c->setplay], c->from);
    old_after = count(after.setplays[c->setplay], c->from);
    new_after = count(after.setplays[c->setplay], c->to);
    EXPECT_EQ(old_after, 0u) << where;
    EXPECT_EQ(new_after, old_before) << where;
  }
  if (const auto* c = std::get_if<edit::ReplaceNode>(&command)) {
    const Step& wanted = std::get<Step>(c->node);
    bool found = false;
    for (const Step& st : after.setplays[c->setplay].steps) found = found || st == wanted;
    EXPECT_TRUE(found) << where << ": the replaced step is not in the new text";
  }
  if (const auto* c = std::get_if<edit::AddAction>(&command)) {
    // One action more in the transition, and it is the player's.
    auto actions_of = [&](const Document& d, bool player_only) {
      std::size_t n = 0;
      for (const Directive& dir : d.setplays[c->at.setplay].steps[c->at.step].transitions[c->at.transition].directives)
        if (!player_only || (!dir.forbid && dir.players.size() == 1 && dir.players[0].role == c->player.role))
          n += dir.actions.size();
      return n;
    };
    EXPECT_EQ(actions_of(after, false), actions_of(before, false) + 1) << where;
    EXPECT_EQ(actions_of(after, true), actions_of(before, true) + 1) << where;
  }
  if (const auto* c = std::get_if<edit::AddParticipant>(&command)) {
    EXPECT_EQ(after.setplays[c->at.setplay].steps[c->at.step].participants.size(),
              before.setplays[c->at.setplay].steps[c->at.step].participants.size() + 1) << where;
  }
  // Every other setplay of the file is untouched.
  std::uint32_t sp = 0;
  std::visit([&](const auto& c) {
    if constexpr (requires { c.at.setplay; }) sp = c.at.setplay;
    else sp = c.setplay;
  }, command);
  for (std::size_t i = 0; i < before.setplays.size(); ++i)
    if (i != sp) {
      EXPECT_TRUE(before.setplays[i] == after.setplays[i]) << where << ": setplay " << i << " changed";
    }
}

struct Tally {
  std::size_t applied = 0, refused = 0, unchanged = 0, whole = 0;
  std::map<std::string, std::size_t> whole_by, refused_by;
};

void exercise(const std::string& name, std::string text, std::uint64_t seed, Tally& tally) {
  Random rng(seed);
  for (int i = 0; i < kCommandsPerText; ++i) {
    const ParseResult parsed = parse(text);
    ASSERT_FALSE(has_errors(parsed.diagnostics)) << name << ": the text before command " << i << " does not parse";
    if (parsed.document.setplays.empty()) return;
    const edit::Command command = random_command(rng, parsed.document);
    const std::string where = name + " seed " + std::to_string(seed) + " command " + std::to_string(i) +
                              " (" + std::string(edit::command_name(command)) + ")";
    const Result<edit::Edited> applied = edit::apply(text, command);
    if (!applied) {
      ASSERT_FALSE(applied.error().message.empty()) << where;
      ++tally.refused;
      ++tally.refused_by[std::string(edit::command_name(command))];
      continue;
    }
    const edit::Edited& result = *applied;
    if (result.patch.empty()) {
      ++tally.unchanged;
      continue;
    }
    ++tally.applied;
    const edit::Patch& patch = result.patch;
    ASSERT_LE(patch.begin, patch.end) << where;
    ASSERT_LE(patch.end, text.size()) << where;
    const std::string after = edit::apply_patch(text, patch);
    // Outside the patch, byte for byte the old text.
    ASSERT_EQ(after.substr(0, patch.begin), text.substr(0, patch.begin)) << where;
    ASSERT_EQ(after.substr(patch.begin + patch.replacement.size()), text.substr(patch.end)) << where;
    // The patch stays inside what the command addresses (a whole-setplay rewrite is the
    // fallback when the prefix-role rule flips).
    const Span node = addressed_span(parsed.document, command);
    const Span setplay_span = std::visit([&](const auto& c) {
      if constexpr (requires { c.at.setplay; }) return parsed.document.setplays[c.at.setplay].span;
      else return parsed.document.setplays[c.setplay].span;
    }, command);
    if (patch.begin == setplay_span.begin && patch.end == setplay_span.end) {
      ++tally.whole;
      ++tally.whole_by[std::string(edit::command_name(command))];
    } else {
      EXPECT_GE(patch.begin, node.begin) << where;
      EXPECT_LE(patch.end, node.end) << where;
    }
    // Parses without errors to the model the command describes.
    const ParseResult reparsed = parse(after);
    ASSERT_FALSE(has_errors(reparsed.diagnostics)) << where << "\n--- after ---\n" << after;
    ASSERT_TRUE(reparsed.document == result.document) << where;
    check_described(parsed.document, reparsed.document, command, where);
    // Undo restores the text byte for byte.
    ASSERT_EQ(edit::apply_patch(after, result.undo), text) << where;
    ASSERT_EQ(edit::inverse(text, patch), result.undo) << where;
    text = after;
  }
}

TEST(EditProperty, LibraryFiles) {
  Tally tally;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_SOURCE_DIR "/setplays")) {
    if (entry.path().extension() != ".setplay") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    ++files;
    for (std::uint64_t seed = 1; seed <= 40; ++seed)
      exercise(entry.path().filename().string(), buffer.str(), seed, tally);
  }
  EXPECT_GE(files, 5u);
  EXPECT_GT(tally.applied, 400u) << "too few commands changed anything";
}

TEST(EditProperty, GeneratedSetplays) {
  Tally tally;
  for (std::uint64_t seed = 0; seed < kGenerated; ++seed) {
    testgen::GeneratorOptions options;
    options.max_setplays = 2;
    Document doc = testgen::generate_document(seed, options);
    for (Setplay& s : doc.setplays) testgen::make_valid(s);
    exercise("generated", print(doc), seed, tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.applied, kGenerated * 2) << "too few commands changed anything";
  EXPECT_LT(tally.whole * 4, tally.applied) << "the whole setplay was rewritten too often";
  std::cout << "applied " << tally.applied << ", refused " << tally.refused << ", unchanged "
            << tally.unchanged << ", whole setplay " << tally.whole << '\n';
  for (const auto& [name, n] : tally.whole_by) std::cout << "  whole " << name << ": " << n << '\n';
  for (const auto& [name, n] : tally.refused_by) std::cout << "  refused " << name << ": " << n << '\n';
}

}  // namespace
}  // namespace setplay
