// cbr.conf: reading (strict, located), writing, recording trials, and ranking.
#include "setplay/eval/cases.hpp"
#include "setplay/eval/eval.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "setplay/core/geometry.hpp"

namespace setplay::eval {
namespace {

constexpr std::array<std::string_view, 3> kTransverse = {"leftwing", "middle", "rightwing"};
constexpr std::array<std::string_view, 6> kLongitudinal = {"our_back",    "our_middle",   "our_front",
                                                           "their_front", "their_middle", "their_back"};
constexpr std::array<std::string_view, 3> kRadial = {"near", "mid", "far"};

template <std::size_t N>
bool one_of(const std::array<std::string_view, N>& names, std::string_view value) {
  for (std::string_view name : names)
    if (name == value) return true;
  return false;
}

template <std::size_t N>
std::string listed(const std::array<std::string_view, N>& names) {
  std::string out;
  for (std::string_view name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

// One line's tokens: "(", ")", or a word, each with its 1-based column.
struct Token {
  std::string_view text;
  std::size_t column = 0;
};

std::vector<Token> tokens_of(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '(' || c == ')') {
      tokens.push_back({line.substr(i, 1), i + 1});
      ++i;
    } else {
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '(' &&
             line[i] != ')')
        ++i;
      tokens.push_back({line.substr(start, i - start), start + 1});
    }
  }
  return tokens;
}

}  // namespace

Features features_at(const FieldProfile& profile, Vec2 ball, std::string_view play_mode, std::string_view adversary) {
  Features f;
  const double lane = profile.penalty_area_width / 2;  // the thesis' lanes
  f.transverse = ball.y < -lane ? "leftwing" : ball.y > lane ? "rightwing" : "middle";
  const double half = profile.length / 2;
  const double band = profile.length / 6;  // the agent2d x-bands
  const int index = std::clamp(static_cast<int>(std::floor((ball.x + half) / band)), 0, 5);
  f.longitudinal = std::string(kLongitudinal[static_cast<std::size_t>(index)]);
  const double d = distance(ball, Vec2{half, 0});  // the sl_/sr_ slices reach length / 3
  f.radial = d < profile.length / 6 ? "near" : d < profile.length / 3 ? "mid" : "far";
  f.game_mode = std::string(play_mode.empty() ? "play_on" : play_mode);
  f.adversary = adversary.empty() ? "any" : std::string(adversary);
  return f;
}

std::optional<Vec2> band_centre(const FieldProfile& profile, const Features& features) {
  const double lane = profile.penalty_area_width / 2, hw = profile.width / 2;
  double y = 0;
  if (features.transverse == "leftwing") y = -(hw + lane) / 2;
  else if (features.transverse == "rightwing") y = (hw + lane) / 2;
  else if (features.transverse != "middle") return std::nullopt;
  for (std::size_t i = 0; i < kLongitudinal.size(); ++i)
    if (kLongitudinal[i] == features.longitudinal)
      return Vec2{-profile.length / 2 + profile.length / 6 * (static_cast<double>(i) + 0.5), y};
  return std::nullopt;
}

Result<void> check_features(const Features& f) {
  if (!one_of(kTransverse, f.transverse))
    return Failure{"transverse `" + f.transverse + "`: expected " + listed(kTransverse)};
  if (!one_of(kLongitudinal, f.longitudinal))
    return Failure{"longitudinal `" + f.longitudinal + "`: expected " + listed(kLongitudinal)};
  if (!one_of(kRadial, f.radial)) return Failure{"radial `" + f.radial + "`: expected " + listed(kRadial)};
  if (!is_play_mode(f.game_mode)) return Failure{"gameMode `" + f.game_mode + "`: not a play mode"};
  if (f.adversary.empty()) return Failure{"adversary: empty"};
  return {};
}

Result<CaseBase> parse_case_base(std::string_view text) {
  CaseBase base;
  std::size_t line_number = 0;
  while (!text.empty() || line_number == 0) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++line_number;
    const auto fail = [&](std::size_t column, std::string message) {
      return Failure{std::move(message), std::to_string(line_number) + ":" + std::to_string(column)};
    };
    const std::vector<Token> tokens = tokens_of(line);
    if (tokens.empty()) {
      if (!line.empty() || !text.empty()) base.lines.push_back({std::nullopt, std::string(line)});
      if (text.empty()) break;
      continue;
    }
    if (tokens[0].text != "(") return fail(tokens[0].column, "expected `(case`");
    if (tokens.size() < 2 || tokens[1].text != "case")
      return fail(tokens.size() < 2 ? line.size() + 1 : tokens[1].column, "expected `case` after `(`");
    Case c;
    struct Field {
      std::string_view key;
      std::string* text = nullptr;
      std::uint64_t* number = nullptr;
      bool seen = false;
    };
    std::array<Field, 10> fields = {{{":setplayName", &c.setplay_name},
                                     {":transverse", &c.features.transverse},
                                     {":longitudinal", &c.features.longitudinal},
                                     {":radial", &c.features.radial},
                                     {":gameMode", &c.features.game_mode},
                                     {":adversary", &c.features.adversary},
                                     {":numTries", nullptr, &c.num_tries},
                                     {":numFail", nullptr, &c.num_fail},
                                     {":numTriesThisGame", nullptr, &c.num_tries_this_game},
                                     {":numFailThisGame", nullptr, &c.num_fail_this_game}}};
    std::size_t i = 2;
    for (; i < tokens.size() && tokens[i].text != ")"; i += 2) {
      Field* field = nullptr;
      for (Field& candidate : fields)
        if (candidate.key == tokens[i].text) field = &candidate;
      if (!field) return fail(tokens[i].column, "`" + std::string(tokens[i].text) + "` is not a field of a case");
      if (field->seen) return fail(tokens[i].column, "`" + std::string(field->key) + "` given twice");
      field->seen = true;
      if (i + 1 >= tokens.size() || tokens[i + 1].text == ")" || tokens[i + 1].text == "(")
        return fail(i + 1 < tokens.size() ? tokens[i + 1].column : line.size() + 1,
                    "expected a value after `" + std::string(field->key) + "`");
      const Token& value = tokens[i + 1];
      if (field->text) {
        *field->text = std::string(value.text);
      } else {
        const auto [end_ptr, ec] =
            std::from_chars(value.text.data(), value.text.data() + value.text.size(), *field->number);
        if (ec != std::errc() || end_ptr != value.text.data() + value.text.size())
          return fail(value.column, "expected a non-negative integer after `" + std::string(field->key) + "`");
      }
    }
    if (i >= tokens.size()) return fail(line.size() + 1, "expected `)` to close the case");
    if (i + 1 < tokens.size()) return fail(tokens[i + 1].column, "text after the case; one case a line");
    for (const Field& field : fields)
      if (!field.seen) return fail(tokens[i].column, "the case has no `" + std::string(field.key) + "`");
    if (c.num_fail > c.num_tries) return fail(tokens[0].column, "numFail is larger than numTries");
    if (const auto checked = check_features(c.features); !checked) return fail(tokens[0].column, checked.error().message);
    base.lines.push_back({std::move(c), std::string(line)});
    if (text.empty()) break;
  }
  return base;
}

std::string print_case(const Case& c) {
  return "(case :setplayName " + c.setplay_name + " :transverse " + c.features.transverse + " :longitudinal " +
         c.features.longitudinal + " :radial " + c.features.radial + " :gameMode " + c.features.game_mode +
         " :adversary " + c.features.adversary + " :numTries " + std::to_string(c.num_tries) + " :numFail " +
         std::to_string(c.num_fail) + " :numTriesThisGame " + std::to_string(c.num_tries_this_game) +
         " :numFailThisGame " + std::to_string(c.num_fail_this_game) + ")";
}

std::string print_case_base(const CaseBase& base) {
  std::string out;
  for (const auto& line : base.lines) {
    out += !line.text.empty() || !line.value ? line.text : print_case(*line.value);
    out += '\n';
  }
  return out;
}

void record_trials(CaseBase& base, const std::string& setplay_name, const Features& features, std::uint64_t tries,
                   std::uint64_t fails) {
  for (auto& line : base.lines) {
    if (!line.value || line.value->setplay_name != setplay_name || !(line.value->features == features)) continue;
    line.value->num_tries += tries;
    line.value->num_fail += fails;
    line.text.clear();
    return;
  }
  Case c;
  c.setplay_name = setplay_name;
  c.features = features;
  c.num_tries = tries;
  c.num_fail = fails;
  base.lines.push_back({std::move(c), std::string()});
}

namespace {

// A case's weight in a situation: 0 in another play mode; else halved for each of the
// ball's bands and the adversary that differ.
double weight(const Features& c, const Features& situation) {
  if (c.game_mode != situation.game_mode) return 0;
  double w = 1;
  if (c.transverse != situation.transverse) w /= 2;
  if (c.longitudinal != situation.longitudinal) w /= 2;
  if (c.radial != situation.radial) w /= 2;
  if (c.adversary != situation.adversary && c.adversary != "any" && situation.adversary != "any") w /= 2;
  return w;
}

}  // namespace

double weighted_tries(const CaseBase& base, const std::string& setplay_name, const Features& situation) {
  double tries = 0;
  for (const auto& line : base.lines)
    if (line.value && line.value->setplay_name == setplay_name)
      tries += weight(line.value->features, situation) * static_cast<double>(line.value->num_tries);
  return tries;
}

Ranking rank_setplay(const CaseBase& base, const std::string& setplay_name, const Features& situation,
                     double total_tries) {
  Ranking r;
  r.setplay_name = setplay_name;
  for (const auto& line : base.lines) {
    if (!line.value || line.value->setplay_name != setplay_name) continue;
    const double w = weight(line.value->features, situation);
    if (w == 0) continue;
    const double tries = static_cast<double>(line.value->num_tries);
    const double successes = static_cast<double>(line.value->num_tries - line.value->num_fail);
    r.tries += w * tries;
    r.successes += w * successes;
    char reason[256];
    std::snprintf(reason, sizeof reason, "case %s/%s/%s %s vs %s: %llu of %llu worked, weight %g",
                  line.value->features.transverse.c_str(), line.value->features.longitudinal.c_str(),
                  line.value->features.radial.c_str(), line.value->features.game_mode.c_str(),
                  line.value->features.adversary.c_str(),
                  static_cast<unsigned long long>(line.value->num_tries - line.value->num_fail),
                  static_cast<unsigned long long>(line.value->num_tries), w);
    r.reasons.emplace_back(reason);
  }
  if (r.reasons.empty()) r.reasons.emplace_back("no case in this play mode: the estimate is the prior, 1/2");
  r.estimate = (r.successes + 1) / (r.tries + 2);
  r.bonus = kExploration * std::sqrt(std::log(total_tries + 1) / (r.tries + 1));
  r.score = r.estimate + r.bonus;
  const Interval interval = weighted_wilson_interval(r.successes, r.tries);
  r.low = interval.low;
  r.high = interval.high;
  return r;
}

}  // namespace setplay::eval
