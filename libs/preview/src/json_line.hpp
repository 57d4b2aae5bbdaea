// A small writer for the trace's JSON lines. Numbers are printed with a fixed number of
// decimals (millimetres for positions), so traces are short and byte-identical.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace setplay::preview {

class JsonLine {
 public:
  JsonLine& begin_object();
  JsonLine& end_object();
  JsonLine& begin_array();
  JsonLine& end_array();
  JsonLine& key(std::string_view name);
  JsonLine& value(std::string_view text);
  JsonLine& value(const char* text) { return value(std::string_view(text)); }
  JsonLine& value(const std::string& text) { return value(std::string_view(text)); }
  JsonLine& value(double number, int decimals = 3);
  JsonLine& value(std::int64_t number);
  JsonLine& value(std::uint32_t number) { return value(static_cast<std::int64_t>(number)); }
  JsonLine& value(int number) { return value(static_cast<std::int64_t>(number)); }
  JsonLine& value(bool flag);
  JsonLine& null();
  // Shorthands for "key": value.
  template <class T>
  JsonLine& field(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }
  JsonLine& field(std::string_view name, double number, int decimals) {
    key(name);
    return value(number, decimals);
  }

  const std::string& str() const { return text_; }
  std::string take() { return std::move(text_); }

 private:
  void separate();
  std::string text_;
  bool need_comma_ = false;
};

// Shortest decimal with at most `decimals` places: 52, -29.5, 0.125; never "-0".
void append_number(std::string& out, double number, int decimals);
void append_json_string(std::string& out, std::string_view text);

}  // namespace setplay::preview
