// A small streaming XML writer for SVG: elements are opened and closed in order, text
// and attribute values are escaped, numbers are written short (two decimals at most).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace setplay::render {

// Escapes & < > " ' for use in XML text and attribute values; drops control characters
// that XML 1.0 forbids.
std::string escape_xml(std::string_view text);

// 12.5, -3, 0.33: at most two decimals, no trailing zeros, never "-0".
std::string format_coordinate(double value);

struct Attribute {
  std::string name;
  std::string value;  // unescaped
};
using Attributes = std::vector<Attribute>;

class SvgWriter {
 public:
  SvgWriter(double width, double height);

  void open(std::string_view tag, const Attributes& attributes = {});
  void close();  // closes the innermost open element
  void empty(std::string_view tag, const Attributes& attributes = {});
  void text(std::string_view tag, const Attributes& attributes, std::string_view content);
  void raw_comment(std::string_view text);  // <!-- text -->, with "--" made safe

  // Closes what is still open and returns the document.
  std::string finish();

 private:
  void indent();
  void write_attributes(const Attributes& attributes);

  std::string out_;
  std::vector<std::string> open_;
};

}  // namespace setplay::render
