// A tiny XML well-formedness checker for the SVG tests: balanced tags, one root,
// quoted attributes, no raw `<` or `&` outside entities. Not a parser: enough to catch
// what a hand-written writer can get wrong.
#pragma once

#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::render::testing {

struct XmlCheck {
  bool ok = true;
  std::string problem;  // "offset 120: </g> closes <path>"
  std::size_t elements = 0;
};

inline bool valid_entity(std::string_view text, std::size_t at) {
  const std::size_t end = text.find(';', at);
  if (end == std::string_view::npos || end - at > 10) return false;
  const std::string_view name = text.substr(at + 1, end - at - 1);
  if (name == "amp" || name == "lt" || name == "gt" || name == "quot" || name == "apos") return true;
  if (name.size() >= 2 && name[0] == '#') {
    for (std::size_t i = 1; i < name.size(); ++i)
      if (!std::isxdigit(static_cast<unsigned char>(name[i])) && !(i == 1 && name[i] == 'x'))
        return false;
    return true;
  }
  return false;
}

inline XmlCheck check_xml(std::string_view text) {
  XmlCheck result;
  std::vector<std::string> open;
  bool root_seen = false;
  auto fail = [&](std::size_t at, std::string message) {
    result.ok = false;
    result.problem = "offset " + std::to_string(at) + ": " + std::move(message);
    return result;
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '&') {
      if (!valid_entity(text, i)) return fail(i, "bare `&`");
      ++i;
      continue;
    }
    if (c != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(c)))
        return fail(i, "text outside the root element");
      ++i;
      continue;
    }
    if (text.substr(i, 5) == "<?xml") {
      if (i != 0) return fail(i, "XML declaration not at the start");
      const std::size_t end = text.find("?>", i);
      if (end == std::string_view::npos) return fail(i, "unterminated declaration");
      i = end + 2;
      continue;
    }
    if (text.substr(i, 4) == "<!--") {
      const std::size_t end = text.find("-->", i + 4);
      if (end == std::string_view::npos) return fail(i, "unterminated comment");
      if (text.substr(i + 4, end - i - 4).find("--") != std::string_view::npos)
        return fail(i, "`--` inside a comment");
      i = end + 3;
      continue;
    }
    const bool closing = i + 1 < text.size() && text[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_begin = j;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '-' ||
                               text[j] == ':' || text[j] == '_'))
      ++j;
    const std::string name(text.substr(name_begin, j - name_begin));
    if (name.empty()) return fail(i, "tag without a name");
    if (closing) {
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || text[j] != '>') return fail(j, "bad closing tag");
      if (open.empty()) return fail(i, "</" + name + "> closes nothing");
      if (open.back() != name) return fail(i, "</" + name + "> closes <" + open.back() + ">");
      open.pop_back();
      i = j + 1;
      continue;
    }
    if (open.empty()) {
      if (root_seen) return fail(i, "a second root element");
      root_seen = true;
    }
    // Attributes: name="value" with the value free of `<` and bare `&`.
    bool self_closing = false;
    for (;;) {
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size()) return fail(i, "unterminated tag <" + name);
      if (text[j] == '>') {
        ++j;
        break;
      }
      if (text[j] == '/' && j + 1 < text.size() && text[j + 1] == '>') {
        self_closing = true;
        j += 2;
        break;
      }
      const std::size_t attribute_begin = j;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '-' ||
                                 text[j] == ':' || text[j] == '_'))
        ++j;
      if (j == attribute_begin) return fail(j, "bad attribute in <" + name + ">");
      if (j >= text.size() || text[j] != '=') return fail(j, "attribute without `=`");
      ++j;
      if (j >= text.size() || (text[j] != '"' && text[j] != '\'')) return fail(j, "unquoted attribute");
      const char quote = text[j++];
      const std::size_t value_end = text.find(quote, j);
      if (value_end == std::string_view::npos) return fail(j, "unterminated attribute value");
      for (std::size_t k = j; k < value_end; ++k) {
        if (text[k] == '<') return fail(k, "`<` in an attribute value");
        if (text[k] == '&' && !valid_entity(text, k)) return fail(k, "bare `&` in an attribute value");
      }
      j = value_end + 1;
    }
    ++result.elements;
    if (!self_closing) open.push_back(name);
    i = j;
  }
  if (!open.empty()) return fail(text.size(), "<" + open.back() + "> is never closed");
  if (!root_seen) return fail(0, "no root element");
  return result;
}

}  // namespace setplay::render::testing
