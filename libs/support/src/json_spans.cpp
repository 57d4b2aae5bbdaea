// The span reader and splice helpers of setplay/support/json_spans.hpp.
#include "setplay/support/json_spans.hpp"

#include <algorithm>

namespace setplay::json_spans {

namespace {

constexpr std::string_view blanks_chars = " \t\r\n";

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  bool value(Node& out, int depth = 0) {
    if (depth > 600) return false;
    blanks();
    if (at_ >= text_.size()) return false;
    out.span.begin = offset();
    const char c = text_[at_];
    if (c == '{') {
      out.kind = '{';
      ++at_;
      blanks();
      if (peek('}')) return close(out);
      for (;;) {
        blanks();
        std::string key;
        if (!string(key)) return false;
        blanks();
        if (!peek(':')) return false;
        ++at_;
        Node member;
        if (!value(member, depth + 1)) return false;
        out.members.push_back(Member{std::move(key), std::move(member)});
        blanks();
        if (peek(',')) { ++at_; continue; }
        if (peek('}')) return close(out);
        return false;
      }
    }
    if (c == '[') {
      out.kind = '[';
      ++at_;
      blanks();
      if (peek(']')) return close(out);
      for (;;) {
        Node element;
        if (!value(element, depth + 1)) return false;
        out.elements.push_back(std::move(element));
        blanks();
        if (peek(',')) { ++at_; continue; }
        if (peek(']')) return close(out);
        return false;
      }
    }
    if (c == '"') {
      out.kind = '"';
      std::string ignored;
      if (!string(ignored)) return false;
      out.span.end = offset();
      return true;
    }
    out.kind = (c == '-' || (c >= '0' && c <= '9')) ? '0' : 'l';
    while (at_ < text_.size() && std::string_view(",}] \t\r\n").find(text_[at_]) == std::string_view::npos) ++at_;
    out.span.end = offset();
    return out.span.end > out.span.begin;
  }

 private:
  std::uint32_t offset() const { return static_cast<std::uint32_t>(at_); }
  bool peek(char c) const { return at_ < text_.size() && text_[at_] == c; }
  void blanks() {
    while (at_ < text_.size() && blanks_chars.find(text_[at_]) != std::string_view::npos) ++at_;
  }
  bool close(Node& out) {
    ++at_;
    out.span.end = offset();
    return true;
  }
  // The raw text between the quotes (escapes kept as written).
  bool string(std::string& raw) {
    if (!peek('"')) return false;
    const std::size_t start = ++at_;
    while (at_ < text_.size() && text_[at_] != '"') at_ += text_[at_] == '\\' ? 2 : 1;
    if (at_ >= text_.size()) return false;
    raw.assign(text_.substr(start, at_ - start));
    ++at_;
    return true;
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

}  // namespace

std::optional<Node> scan(std::string_view text) {
  if (text.size() > 0xFFFFFFF0u) return std::nullopt;
  Node root;
  Scanner scanner(text);
  if (!scanner.value(root)) return std::nullopt;
  return root;
}

std::string leading_blanks(std::string_view text, const Node& container) {
  Span first{container.span.end, container.span.end};
  if (!container.members.empty()) first = container.members.front().value.span;
  if (!container.elements.empty()) first = container.elements.front().span;
  // For an object the member's key precedes its value: step back over `"key": `.
  std::uint32_t at = first.begin;
  if (!container.members.empty()) {
    while (at > container.span.begin && text[at - 1] != ',' && text[at - 1] != '{') --at;
    std::uint32_t end = at;
    while (end < first.begin && blanks_chars.find(text[end]) != std::string_view::npos) ++end;
    return end > at ? std::string(text.substr(at, end - at)) : std::string(" ");
  }
  std::uint32_t begin = at;
  while (begin > container.span.begin + 1 && blanks_chars.find(text[begin - 1]) != std::string_view::npos) --begin;
  const std::string blanks(text.substr(begin, at - begin));
  return blanks.empty() ? " " : blanks;
}

Splice append_item(std::string_view text, const Node& container, const std::string& item) {
  const bool empty = container.members.empty() && container.elements.empty();
  const std::uint32_t close = container.span.end - 1;  // the `}` or `]`
  if (empty) return {container.span.begin + 1, close, item};
  const std::uint32_t last_end =
      container.members.empty() ? container.elements.back().span.end : container.members.back().value.span.end;
  std::string inserted = ",";
  inserted += leading_blanks(text, container);
  inserted += item;
  return {last_end, last_end, std::move(inserted)};
}

}  // namespace setplay::json_spans
