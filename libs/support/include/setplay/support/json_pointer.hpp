// JSON Pointers (RFC 6901) as every decoder names the field it refuses: "/steps/0/name".
// One escaping of a reference token for all of them ("~" is "~0", "/" is "~1").
#pragma once

#include <string>
#include <string_view>

namespace setplay {

inline void append_pointer_token(std::string& out, std::string_view token) {
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
}

inline std::string pointer_token(std::string_view token) {
  std::string out;
  append_pointer_token(out, token);
  return out;
}

// `pointer` + "/" + the escaped key.
inline std::string pointer_child(std::string_view pointer, std::string_view key) {
  std::string out(pointer);
  out += '/';
  append_pointer_token(out, key);
  return out;
}

}  // namespace setplay
