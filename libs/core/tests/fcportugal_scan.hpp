// Test helper: scans exported text for what the FC Portugal library refuses, on the text
// itself (not through our parser), so that an export test cannot agree with a parser bug.
#pragma once

#include <cctype>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::test_support {

// Every violation found, one line each; empty when the text obeys the rules.
inline std::vector<std::string> fcportugal_violations(std::string_view text) {
  std::vector<std::string> found;
  const auto at = [&](std::size_t i) { return " at byte " + std::to_string(i); };
  // Matching parentheses, skipping `:comment ( ... )` free text (a `)` ends it).
  std::vector<std::size_t> opens;
  std::vector<std::size_t> match(text.size(), std::string_view::npos);
  std::vector<bool> in_free_text(text.size(), false);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 9, ":comment ") == 0 || text.compare(i, 9, ":comment(") == 0) {
      std::size_t j = text.find('(', i);
      const std::size_t close = text.find(')', j);
      for (std::size_t k = j; k <= close && k < text.size(); ++k) in_free_text[k] = true;
      i = close;
      continue;
    }
    if (text[i] == ';') found.push_back("`;` comment" + at(i));
    if (text[i] == '(') opens.push_back(i);
    if (text[i] == ')' && !opens.empty()) {
      match[opens.back()] = i;
      match[i] = opens.back();
      opens.pop_back();
    }
  }
  const auto word_at = [&](std::size_t i, std::string_view w) { return text.compare(i, w.size(), w) == 0; };
  std::set<std::string> ids;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (in_free_text[i] || text[i] != '(') continue;
    if (word_at(i, "(true)") || word_at(i, "(false)")) found.push_back("constant condition" + at(i));
    if (word_at(i, "(clear ") || word_at(i, "(clear)")) found.push_back("clear" + at(i));
    if (word_at(i, "(attentionTo ")) {
      const std::size_t object = text.find(":object (list", i);
      if (object != std::string_view::npos && object < match[i]) found.push_back("attentionTo list" + at(i));
    }
    if (word_at(i, "(rec :points (list") || word_at(i, "(triang :points (list")) {
      const std::size_t list_open = text.find("(list", i);
      const std::size_t list_close = match[list_open];
      if (list_close != std::string_view::npos && list_close > 0 &&
          std::isspace(static_cast<unsigned char>(text[list_close - 1])))
        found.push_back("space before a rec/triang `))`" + at(list_close));
    }
    if (word_at(i, "(setplay ")) {
      // `(setplay :name NAME :id N` and nothing else in between.
      std::size_t p = i + 9;
      if (!word_at(p, ":name ")) {
        found.push_back("setplay without `:name` first" + at(i));
        continue;
      }
      p = text.find(' ', p + 6);
      if (p == std::string_view::npos || !word_at(p, " :id ")) {
        found.push_back("setplay without `:id` after its name" + at(i));
        continue;
      }
      std::size_t end = p + 5;
      while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
      if (!ids.insert(std::string(text.substr(p + 5, end - p - 5))).second)
        found.push_back("setplay id used twice" + at(i));
    }
  }
  if (text.find(":invertable") != std::string_view::npos) found.push_back("`:invertable`");
  return found;
}

}  // namespace setplay::test_support
