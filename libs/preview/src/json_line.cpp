#include "json_line.hpp"

#include <cmath>
#include <cstdio>

namespace setplay::preview {

void append_number(std::string& out, double number, int decimals) {
  if (!std::isfinite(number)) {
    out += "null";
    return;
  }
  double scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const double rounded = std::round(number * scale);
  if (std::fabs(rounded) >= 9.0e15) {  // beyond exact integers: plain printf
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.0f", number);
    out += buffer;
    return;
  }
  auto units = static_cast<long long>(rounded);
  if (units < 0) {
    out += '-';
    units = -units;
  }
  const auto whole = static_cast<long long>(units / static_cast<long long>(scale));
  auto fraction = static_cast<long long>(units % static_cast<long long>(scale));
  out += std::to_string(whole);
  if (fraction == 0) return;
  char digits[24];
  int count = decimals;
  while (fraction % 10 == 0) {
    fraction /= 10;
    --count;
  }
  std::snprintf(digits, sizeof digits, "%0*lld", count, fraction);
  out += '.';
  out += digits;
}

void append_json_string(std::string& out, std::string_view text) {
  out += '"';
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void JsonLine::separate() {
  if (need_comma_) text_ += ',';
  need_comma_ = true;
}

JsonLine& JsonLine::begin_object() {
  separate();
  text_ += '{';
  need_comma_ = false;
  return *this;
}
JsonLine& JsonLine::end_object() {
  text_ += '}';
  need_comma_ = true;
  return *this;
}
JsonLine& JsonLine::begin_array() {
  separate();
  text_ += '[';
  need_comma_ = false;
  return *this;
}
JsonLine& JsonLine::end_array() {
  text_ += ']';
  need_comma_ = true;
  return *this;
}
JsonLine& JsonLine::key(std::string_view name) {
  separate();
  append_json_string(text_, name);
  text_ += ':';
  need_comma_ = false;
  return *this;
}
JsonLine& JsonLine::value(std::string_view text) {
  separate();
  append_json_string(text_, text);
  return *this;
}
JsonLine& JsonLine::value(double number, int decimals) {
  separate();
  append_number(text_, number, decimals);
  return *this;
}
JsonLine& JsonLine::value(std::int64_t number) {
  separate();
  text_ += std::to_string(number);
  return *this;
}
JsonLine& JsonLine::value(bool flag) {
  separate();
  text_ += flag ? "true" : "false";
  return *this;
}
JsonLine& JsonLine::null() {
  separate();
  text_ += "null";
  return *this;
}

}  // namespace setplay::preview
