// rcssserver's s-expressions (the trainer's messages, the .rcg game log): atoms, quoted
// strings and lists, read into a small tree. Private to eval's real trials.
#pragma once

#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::eval::rcss {

struct Node {
  std::string atom;  // empty for a list
  std::vector<Node> list;
  bool is_list = false;
};

// Reads one s-expression at `i` (which it moves past it); false on a malformed or too
// deeply nested one, `i` then at the point where reading stopped.
inline bool parse_node(std::string_view text, std::size_t& i, Node& out, int depth = 0) {
  while (i < text.size() && (text[i] == ' ' || text[i] == '\n' || text[i] == '\0')) ++i;
  if (i >= text.size() || depth > 16) return false;
  if (text[i] == '(') {
    out.is_list = true;
    ++i;
    for (;;) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\n')) ++i;
      if (i >= text.size()) return false;
      if (text[i] == ')') {
        ++i;
        return true;
      }
      Node child;
      if (!parse_node(text, i, child, depth + 1)) return false;
      out.list.push_back(std::move(child));
    }
  }
  if (text[i] == '"') {
    const std::size_t end = text.find('"', i + 1);
    if (end == std::string_view::npos) return false;
    out.atom = std::string(text.substr(i + 1, end - i - 1));
    i = end + 1;
    return true;
  }
  const std::size_t begin = i;
  while (i < text.size() && text[i] != ' ' && text[i] != '(' && text[i] != ')' && text[i] != '\0') ++i;
  out.atom = std::string(text.substr(begin, i - begin));
  return i > begin;
}

inline double number(const Node& n) { return std::strtod(n.atom.c_str(), nullptr); }

}  // namespace setplay::eval::rcss
