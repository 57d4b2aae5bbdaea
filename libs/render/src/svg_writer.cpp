#include "setplay/render/svg_writer.hpp"

#include <cmath>
#include <cstdio>

namespace setplay::render {

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows only tab, newline and carriage return below 0x20.
        if (byte < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

std::string format_coordinate(double value) {
  if (!std::isfinite(value)) return "0";
  double rounded = std::round(value * 100.0) / 100.0;
  if (rounded == 0) rounded = 0;  // no "-0"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", rounded);
  std::string text = buffer;
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

SvgWriter::SvgWriter(double width, double height) {
  out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
               {"width", format_coordinate(width)},
               {"height", format_coordinate(height)},
               {"viewBox", "0 0 " + format_coordinate(width) + " " + format_coordinate(height)}});
}

void SvgWriter::indent() { out_.append(open_.size() * 2, ' '); }

void SvgWriter::write_attributes(const Attributes& attributes) {
  for (const auto& attribute : attributes) {
    out_ += ' ';
    out_ += attribute.name;
    out_ += "=\"";
    out_ += escape_xml(attribute.value);
    out_ += '"';
  }
}

void SvgWriter::open(std::string_view tag, const Attributes& attributes) {
  indent();
  out_ += '<';
  out_ += tag;
  write_attributes(attributes);
  out_ += ">\n";
  open_.emplace_back(tag);
}

void SvgWriter::close() {
  if (open_.empty()) return;
  std::string tag = std::move(open_.back());
  open_.pop_back();
  indent();
  out_ += "</" + tag + ">\n";
}

void SvgWriter::empty(std::string_view tag, const Attributes& attributes) {
  indent();
  out_ += '<';
  out_ += tag;
  write_attributes(attributes);
  out_ += "/>\n";
}

void SvgWriter::text(std::string_view tag, const Attributes& attributes,
                     std::string_view content) {
  indent();
  out_ += '<';
  out_ += tag;
  write_attributes(attributes);
  out_ += '>';
  out_ += escape_xml(content);
  out_ += "</";
  out_ += tag;
  out_ += ">\n";
}

void SvgWriter::raw_comment(std::string_view text) {
  std::string safe(text);
  for (std::size_t at = safe.find("--"); at != std::string::npos; at = safe.find("--"))
    safe.replace(at, 2, "- -");
  if (!safe.empty() && safe.back() == '-') safe += ' ';
  indent();
  out_ += "<!-- " + escape_xml(safe) + " -->\n";
}

std::string SvgWriter::finish() {
  while (!open_.empty()) close();
  return std::move(out_);
}

}  // namespace setplay::render
