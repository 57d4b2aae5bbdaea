#include "setplay_generator.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "setplay/core/setplay.hpp"
#include "setplay/core/vocabulary.hpp"
#include "test_random.hpp"

namespace setplay::testgen {
namespace {


// Pools of names that are identifiers and clash with no keyword, action, condition,
// play mode or region name.
constexpr std::array<std::string_view, 12> kRoleNames = {
    "cornerP", "receiver", "shooter", "striker", "winger", "keeper",
    "libero",  "pivot",    "target",  "runner",  "decoy",  "anchor"};
// Roles of which some are prefixes of others, as in real files (`Player1`, `Player10`).
constexpr std::array<std::string_view, 5> kPrefixRoleNames = {"Player1", "Player10", "Player2",
                                                              "Player11", "Player"};
// Names the parser reads as names although they look odd: a leading digit, `-` or `_`
// (text -> JSON -> text once lost some of them).
constexpr std::array<std::string_view, 8> kUnusualRoleNames = {"3x", "9", "-", "_", "2nd-runner",
                                                               "_wide_", "-7", "a-"};
constexpr std::array<std::string_view, 10> kParamStems = {"Depth", "Spot", "Zone", "Count", "Target",
                                                          "Lane", "Gap", "Angle", "_gap", "lane-"};
constexpr std::array<std::string_view, 7> kSetplayStems = {"corner", "freeKick", "kickIn", "goalKick",
                                                           "throughBall", "3on2-", "_drill"};
constexpr std::array<std::string_view, 5> kExtensionActions = {"chipPass", "screenRun", "feint",
                                                               "celebrate", "3dRun"};
constexpr std::array<std::string_view, 4> kExtensionConditions = {"windy", "tiredDefence",
                                                                  "ballFast", "1v1"};
constexpr std::array<std::string_view, 4> kCustomTypes = {"high", "curved", "lob", "driven"};
constexpr std::array<std::string_view, 14> kCommentWords = {
    "near", "post", "run", "(late)", "keep", "wide", "-", "step", "2:", "ok;", "look", "at",
    "the", "ball"};

struct ParamPools {
  std::vector<std::string> numbers;  // integer and decimal
  std::vector<std::string> integers;
  std::vector<std::string> points;
  std::vector<std::string> regions;
};

class Generator {
 public:
  Generator(std::uint64_t seed, const GeneratorOptions& options)
      : random_(seed), options_(options) {}

  Setplay setplay() {
    Setplay s;
    s.name = std::string(random_.pick(kSetplayStems)) + std::to_string(random_.below(1000));
    if (random_.percent(60)) s.id = random_.below(random_.percent(90) ? 100 : 70000);
    s.invertible = random_.percent(50);
    if (random_.percent(40)) s.version = random_.percent(70) ? "splanner_1.5" : "v2-beta+1";
    if (random_.percent(35)) s.comment = comment_words(false);
    make_parameters(s);
    make_roles(s);
    if (random_.percent(50)) s.abort_condition = condition(0);
    const std::uint32_t step_count =
        1 + random_.below(static_cast<std::uint32_t>(std::max<std::size_t>(options_.max_steps, 1)));
    std::vector<std::uint32_t> ids;
    std::uint32_t id = random_.percent(80) ? 0 : random_.below(10);
    for (std::uint32_t i = 0; i < step_count; ++i) {
      ids.push_back(id);
      id += random_.percent(85) ? 1 : 1 + random_.below(5);
    }
    step_ids_ = ids;
    for (std::uint32_t step_id : ids) s.steps.push_back(step(step_id));
    s.comments = comments(2);
    s.trailing_comments = comments(2);
    return s;
  }

  Document document() {
    Document d;
    const auto span = options_.max_setplays >= options_.min_setplays
                          ? options_.max_setplays - options_.min_setplays
                          : 0;
    const std::size_t count =
        options_.min_setplays + random_.below(static_cast<std::uint32_t>(span + 1));
    for (std::size_t i = 0; i < count; ++i) d.setplays.push_back(setplay());
    d.trailing_comments = comments(2);
    return d;
  }

 private:
  // ------------------------------------------------------------------ the header
  void make_parameters(Setplay& s) {
    params_ = {};
    const std::uint32_t count = random_.percent(60) ? random_.below(6) : 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      Parameter p;
      p.name = std::string(random_.pick(kParamStems)) + std::to_string(i);
      p.type = static_cast<ParamType>(random_.below(4));
      switch (p.type) {
        case ParamType::integer:
          params_.integers.push_back(p.name);
          params_.numbers.push_back(p.name);
          break;
        case ParamType::decimal: params_.numbers.push_back(p.name); break;
        case ParamType::point: params_.points.push_back(p.name); break;
        case ParamType::region: params_.regions.push_back(p.name); break;
      }
      s.parameters.push_back(std::move(p));
    }
  }

  void make_roles(Setplay& s) {
    roles_.clear();
    const bool prefixed = random_.percent(20);
    const std::uint32_t count = 1 + random_.below(prefixed ? 5 : 6);
    for (std::uint32_t i = 0; i < count; ++i) {
      std::string name(prefixed            ? kPrefixRoleNames[i % kPrefixRoleNames.size()]
                       : random_.percent(20) ? random_.pick(kUnusualRoleNames)
                                             : kRoleNames[random_.below(kRoleNames.size())]);
      if (std::find(roles_.begin(), roles_.end(), name) == roles_.end()) roles_.push_back(name);
    }
    for (const std::string& r : roles_) s.players.push_back(role(r));
    if (random_.percent(30)) s.players.push_back(explicit_player());
  }

  // ------------------------------------------------------------------- players
  static PlayerRef role(std::string name) {
    PlayerRef p;
    p.role = std::move(name);
    return p;
  }
  PlayerRef explicit_player() {
    PlayerRef p;
    p.team = random_.percent(50) ? Team::our : Team::opp;
    p.number = random_.below(12);  // 0 is the all-eleven wildcard
    return p;
  }
  PlayerRef any_player() {
    return random_.percent(85) ? role(random_.pick(roles_)) : explicit_player();
  }
  std::vector<PlayerRef> players(std::uint32_t max) {
    std::vector<PlayerRef> out;
    const std::uint32_t count = 1 + random_.below(max);
    for (std::uint32_t i = 0; i < count; ++i) out.push_back(any_player());
    return out;
  }

  // ------------------------------------------------------------------- numbers
  double plain_value() {
    switch (random_.below(6)) {
      case 0: return static_cast<double>(random_.between(-52, 52));
      case 1: return static_cast<double>(random_.between(-210, 210)) / 4;
      case 2: return static_cast<double>(random_.between(-525, 525)) / 10;
      case 3: return static_cast<double>(random_.between(-3400, 3400)) / 100;
      case 4: return static_cast<double>(random_.between(1, 99)) / 1000;  // 0.0xx
      default: {
        // Awkward doubles: long shortest forms, tiny and huge magnitudes.
        static constexpr std::array<double, 6> kAwkward = {1.0 / 3,  0.1 + 0.2, 1e-7,
                                                           123456.789, 5e15, -2.5e-5};
        return random_.pick(kAwkward);
      }
    }
  }
  Number number() {
    if (!params_.numbers.empty() && random_.percent(12)) return Number{0, random_.pick(params_.numbers)};
    return Number{plain_value(), {}};
  }
  Number non_negative_number() {
    if (!params_.numbers.empty() && random_.percent(12)) return Number{0, random_.pick(params_.numbers)};
    return Number{static_cast<double>(random_.between(0, 400)) / 4, {}};
  }

  // -------------------------------------------------------------------- points
  Point point(std::size_t depth) {
    const bool leaf = depth >= options_.max_depth;
    Point p;
    switch (random_.below(leaf ? 4 : 7)) {
      case 0: p.value = PointXY{number(), number()}; break;
      case 1: p.value = PointBall{}; break;
      case 2: p.value = PointOfPlayer{any_player()}; break;
      case 3:
        if (!params_.points.empty() && random_.percent(60)) {
          p.value = PointParam{random_.pick(params_.points)};
        } else {
          PointVariable v;
          v.name = params_.points.empty() ? "Spot" : random_.pick(params_.points);
          p.value = std::move(v);
        }
        break;
      case 4: p.value = PointRelative{number(), number(), Box<Point>(point(depth + 1))}; break;
      case 5: {
        PointVariable v;
        v.name = params_.points.empty() ? "Mark" : random_.pick(params_.points);
        v.value = Box<Point>(point(depth + 1));
        p.value = std::move(v);
        break;
      }
      default: {
        static constexpr std::array<char, 4> kOps = {'+', '-', '*', '/'};
        p.value = PointArithmetic{random_.pick(kOps), Box<Point>(point(depth + 1)),
                                  Box<Point>(point(depth + 1))};
        break;
      }
    }
    return p;
  }

  // A point as a region: a bare name there reads back as a region parameter.
  Point region_point(std::size_t depth) {
    for (;;) {
      Point p = point(depth);
      if (!std::holds_alternative<PointParam>(p.value)) return p;
    }
  }

  // ------------------------------------------------------------------- regions
  Region region(std::size_t depth) {
    const bool leaf = depth >= options_.max_depth;
    Region r;
    switch (random_.below(leaf ? 4 : 8)) {
      case 0: r.value = region_point(depth + 1); break;
      case 1: r.value = RegionNamed{named_region()}; break;
      case 2:
        if (!params_.regions.empty()) {
          r.value = RegionParam{random_.pick(params_.regions)};
        } else {
          r.value = RegionNamed{named_region()};
        }
        break;
      case 3: r.value = RegionVariable{"Area" + std::to_string(random_.below(3)), std::nullopt}; break;
      case 4:
        r.value = RegionVariable{params_.regions.empty() ? "Zone" : random_.pick(params_.regions),
                                 Box<Region>(region(depth + 1))};
        break;
      case 5:
        r.value = Arc{point(depth + 1), non_negative_number(), non_negative_number(), number(),
                      number()};
        break;
      case 6: r.value = Triangle{{point(depth + 1), point(depth + 1), point(depth + 1)}}; break;
      default: r.value = Rectangle{{point(depth + 1), point(depth + 1)}}; break;
    }
    return r;
  }

  std::string named_region() {
    const FieldProfile& profile = default_profile();
    if (profile.named_regions.empty()) return "field";
    return std::string(
        profile.named_regions[random_.below(static_cast<std::uint32_t>(profile.named_regions.size()))]
            .name);
  }

  // ------------------------------------------------------------------- actions
  Action action(std::size_t depth) {
    const auto shapes = action_shapes();
    Action a;
    // One in ten is a team extension; seq only while depth allows.
    if (random_.percent(10)) return extension_action(depth);
    const ActionShape* shape = nullptr;
    do {
      shape = &shapes[random_.below(static_cast<std::uint32_t>(shapes.size()))];
    } while (shape->takes(ActionArgument::actions) && depth >= options_.max_depth);
    a.kind = shape->kind;
    a.name = std::string(shape->name);
    // Every argument from the kind's row: one of its `either` group, each optional one
    // half of the time.
    std::vector<ActionArgument> either;
    for (const ActionParameter& p : shape->arguments())
      if (p.either) either.push_back(p.argument);
    const std::optional<ActionArgument> chosen =
        either.empty() ? std::nullopt
                       : std::optional(either[random_.below(static_cast<std::uint32_t>(either.size()))]);
    for (const ActionParameter& p : shape->arguments()) {
      if (p.either ? p.argument != chosen : !p.required && !random_.percent(50)) continue;
      action_argument_value(p.argument, depth, a);
    }
    return a;
  }

  void action_argument_value(ActionArgument argument, std::size_t depth, Action& a) {
    switch (argument) {
      case ActionArgument::region: a.region = Box<Region>(region(depth + 1)); break;
      case ActionArgument::players: a.players = players(3); break;
      case ActionArgument::type: a.type = pass_type(); break;
      case ActionArgument::objects: {
        const std::uint32_t count = 1 + random_.below(3);
        for (std::uint32_t i = 0; i < count; ++i) {
          AttentionObject o;
          o.kind = static_cast<AttentionObject::Kind>(random_.below(4));
          if (o.kind == AttentionObject::Kind::player) o.player = any_player();
          a.objects.push_back(o);
        }
        break;
      }
      case ActionArgument::y: a.value = number(); break;
      case ActionArgument::value:
        if (!params_.integers.empty() && random_.percent(20))
          a.value = Number{0, random_.pick(params_.integers)};
        else
          a.value = Number{static_cast<double>(random_.below(10)), {}};
        break;
      case ActionArgument::actions: {
        const std::uint32_t count = 1 + random_.below(3);
        for (std::uint32_t i = 0; i < count; ++i) a.actions.push_back(action(depth + 1));
        break;
      }
    }
  }

  std::string pass_type() {
    if (random_.percent(80)) {
      const auto types = pass_types();
      return std::string(types[random_.below(static_cast<std::uint32_t>(types.size()))]);
    }
    return std::string(random_.pick(kCustomTypes));
  }

  // The three shapes the parser keeps: (name), (name :region R [:type T]),
  // (name :players L [:type T]).
  Action extension_action(std::size_t depth) {
    Action a;
    a.kind = ActionKind::extension;
    a.name = std::string(random_.pick(kExtensionActions));
    switch (random_.below(3)) {
      case 0: break;
      case 1: a.region = Box<Region>(region(depth + 1)); break;
      default: a.players = players(2); break;
    }
    if ((a.region || !a.players.empty()) && random_.percent(50)) a.type = pass_type();
    return a;
  }

  // ---------------------------------------------------------------- conditions
  Condition condition(std::size_t depth) {
    const bool leaf = depth >= options_.max_depth;
    static constexpr std::array<ConditionKind, 15> kAll = {
        ConditionKind::true_,     ConditionKind::false_,     ConditionKind::ppos,
        ConditionKind::bpos,      ConditionKind::bowner,     ConditionKind::playm,
        ConditionKind::canShoot,  ConditionKind::canPassPl,  ConditionKind::canPassReg,
        ConditionKind::compare,   ConditionKind::nearOffsideLine, ConditionKind::extension,
        ConditionKind::and_,      ConditionKind::or_,        ConditionKind::not_};
    const std::uint32_t choices = leaf ? 12 : 15;  // the last three nest
    Condition c;
    c.kind = kAll[random_.below(choices)];
    c.name = std::string(condition_shape(c.kind).name);
    switch (c.kind) {
      case ConditionKind::true_:
      case ConditionKind::false_: break;
      case ConditionKind::ppos:
        c.players = players(3);
        if (random_.percent(50)) c.min = random_.below(3);
        if (random_.percent(50)) c.max = 1 + random_.below(11);
        c.region = Box<Region>(region(depth + 1));
        break;
      case ConditionKind::bpos: c.region = Box<Region>(region(depth + 1)); break;
      case ConditionKind::bowner:
      case ConditionKind::canShoot:
      case ConditionKind::nearOffsideLine: c.players = players(3); break;
      case ConditionKind::playm: {
        const auto modes = play_modes();
        c.play_mode = std::string(modes[random_.below(static_cast<std::uint32_t>(modes.size()))]);
        break;
      }
      case ConditionKind::canPassPl:
        c.players = players(2);
        c.to_players = players(3);
        break;
      case ConditionKind::canPassReg:
        c.players = players(2);
        c.region = Box<Region>(region(depth + 1));
        break;
      case ConditionKind::compare: {
        const auto subjects = compare_subjects();
        c.subject = std::string(subjects[random_.below(static_cast<std::uint32_t>(subjects.size()))]);
        c.name = c.subject;  // the head as written: `(time > 100)`
        c.op = static_cast<CompareOp>(random_.below(6));
        c.operand = c.subject == "time" ? random_.between(0, 6000) : random_.between(-5, 5);
        break;
      }
      case ConditionKind::extension:
        c.name = std::string(random_.pick(kExtensionConditions));
        switch (random_.below(3)) {
          case 0: break;
          case 1: c.region = Box<Region>(region(depth + 1)); break;
          default: c.players = players(2); break;
        }
        if ((c.region || !c.players.empty()) && random_.percent(50))
          c.type = std::string(random_.pick(kCustomTypes));
        break;
      case ConditionKind::and_:
      case ConditionKind::or_: {
        const std::uint32_t count = 1 + random_.below(3);
        for (std::uint32_t i = 0; i < count; ++i) c.operands.push_back(condition(depth + 1));
        break;
      }
      case ConditionKind::not_: c.operands.push_back(condition(depth + 1)); break;
    }
    return c;
  }

  // ------------------------------------------------------- steps and transitions
  Directive directive() {
    Directive d;
    d.forbid = random_.percent(20);
    d.players = players(2);
    const std::uint32_t count = 1 + random_.below(3);
    for (std::uint32_t i = 0; i < count; ++i) d.actions.push_back(action(0));
    return d;
  }

  Transition transition() {
    Transition t;
    t.kind = static_cast<TransitionKind>(random_.percent(60) ? 0 : 1 + random_.below(2));
    if (t.kind == TransitionKind::next_step) t.next_step = random_.pick(step_ids_);
    if (random_.percent(75)) t.condition = condition(0);
    const std::uint32_t count = random_.below(4);
    for (std::uint32_t i = 0; i < count; ++i) t.directives.push_back(directive());
    t.comments = comments(1);
    return t;
  }

  Step step(std::uint32_t id) {
    Step s;
    s.id = id;
    s.wait_time = random_.below(60);
    s.abort_time = random_.percent(20) ? 0 : random_.below(300);
    const std::uint32_t participants = random_.below(5);
    for (std::uint32_t i = 0; i < participants; ++i) {
      Participant p;
      p.player = any_player();
      if (random_.percent(70)) p.at = region(0);
      s.participants.push_back(std::move(p));
    }
    if (random_.percent(70)) s.condition = condition(0);
    if (random_.percent(90)) s.lead_player = any_player();
    const std::uint32_t transitions = random_.below(4);
    for (std::uint32_t i = 0; i < transitions; ++i) s.transitions.push_back(transition());
    s.comments = comments(2);
    return s;
  }

  // ------------------------------------------------------------------ comments
  std::vector<Comment> comments(std::uint32_t max) {
    std::vector<Comment> out;
    if (!options_.with_comments || !random_.percent(25)) return out;
    const std::uint32_t count = 1 + random_.below(max);
    for (std::uint32_t i = 0; i < count; ++i) {
      Comment c;
      // Raw text after the `;`: usually a leading space, sometimes nothing at all.
      if (!random_.percent(10)) c.text = (random_.percent(85) ? " " : "") + comment_words(true);
      out.push_back(std::move(c));
    }
    return out;
  }

  // Words for free text; `;` comments may carry any character, `:comment ( )` no `)`.
  std::string comment_words(bool any_character) {
    std::string text;
    const std::uint32_t count = 1 + random_.below(6);
    for (std::uint32_t i = 0; i < count; ++i) {
      std::string_view word = random_.pick(kCommentWords);
      if (!any_character && (word.find_first_of("();") != std::string_view::npos)) word = "note";
      if (i > 0) text += ' ';
      text += word;
    }
    return text;
  }

  Random random_;
  GeneratorOptions options_;
  ParamPools params_;
  std::vector<std::string> roles_;
  std::vector<std::uint32_t> step_ids_;
};

}  // namespace

Setplay generate_setplay(std::uint64_t seed, const GeneratorOptions& options) {
  return Generator(seed, options).setplay();
}

Document generate_document(std::uint64_t seed, const GeneratorOptions& options) {
  return Generator(seed, options).document();
}

std::string generate_setplay_file(std::uint64_t seed, std::size_t approx_bytes) {
  GeneratorOptions options;
  options.max_steps = 6;
  std::string out;
  out.reserve(approx_bytes + 4096);
  for (std::uint64_t i = 0; out.size() < approx_bytes; ++i) {
    out += print(generate_setplay(seed * 1000003 + i, options));
    out += "\n\n";
  }
  return out;
}

}  // namespace setplay::testgen
