#include "request_guard.hpp"

#include "setplay/server/server.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <stdexcept>

#include <sys/random.h>

namespace setplay::server {

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool is_ipv4_literal(std::string_view name) {
  int parts = 0;
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t dot = name.find('.', start);
    if (dot == std::string_view::npos) dot = name.size();
    std::string_view part = name.substr(start, dot - start);
    if (part.empty() || part.size() > 3) return false;
    int value = 0;
    for (char c : part) {
      if (c < '0' || c > '9') return false;
      value = value * 10 + (c - '0');
    }
    if (value > 255) return false;
    ++parts;
    start = dot + 1;
    if (dot == name.size()) break;
  }
  return parts == 4;
}

// "[...]" with only hex digits, colons and dots inside.
bool is_bracketed_ipv6_literal(std::string_view name) {
  if (name.size() < 3 || name.front() != '[' || name.back() != ']') return false;
  for (char c : name.substr(1, name.size() - 2)) {
    if (!std::isxdigit(static_cast<unsigned char>(c)) && c != ':' && c != '.') return false;
  }
  return true;
}

// Splits "name[:port]" (name possibly "[v6]"); false when malformed.
bool split_authority(std::string_view authority, std::string& name, std::optional<int>& port) {
  std::string_view rest;
  if (!authority.empty() && authority.front() == '[') {
    auto close = authority.find(']');
    if (close == std::string_view::npos) return false;
    name = lower(authority.substr(0, close + 1));
    rest = authority.substr(close + 1);
  } else {
    auto colon = authority.find(':');
    name = lower(authority.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view() : authority.substr(colon);
  }
  if (name.empty()) return false;
  port.reset();
  if (rest.empty()) return true;
  if (rest.front() != ':' || rest.size() < 2 || rest.size() > 6) return false;
  int value = 0;
  auto [end, error] = std::from_chars(rest.data() + 1, rest.data() + rest.size(), value);
  if (error != std::errc() || end != rest.data() + rest.size()) return false;
  port = value;
  return true;
}

// The media type of a Content-Type value, without parameters, lower case.
std::string media_type(std::string_view content_type) {
  return lower(trim(content_type.substr(0, content_type.find(';'))));
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

RequestGuard::RequestGuard(std::string_view bound_host, int port, std::size_t max_body_bytes)
    : port_(port), max_body_bytes_(max_body_bytes) {
  names_ = {"127.0.0.1", "localhost", "[::1]"};
  std::string bound = lower(bound_host);
  if (bound.find(':') != std::string::npos && bound.front() != '[') bound = "[" + bound + "]";
  if (bound.empty() || bound == "0.0.0.0" || bound == "[::]") {
    any_ip_literal_ = true;  // any interface: no name is known, but an IP literal cannot be rebound
  } else if (std::find(names_.begin(), names_.end(), bound) == names_.end()) {
    names_.push_back(bound);
  }
}

RequestGuard::RequestGuard(std::string_view bound_host, int port, std::size_t max_body_bytes, std::string token)
    : RequestGuard(bound_host, port, max_body_bytes) {
  token_ = std::move(token);
}

bool RequestGuard::token_matches(std::string_view candidate) const {
  if (token_.empty() || candidate.size() != token_.size()) return false;
  unsigned char differ = 0;  // every byte compared: the time tells nothing of the prefix
  for (std::size_t i = 0; i < token_.size(); ++i)
    differ |= static_cast<unsigned char>(candidate[i] ^ token_[i]);
  return differ == 0;
}

std::string RequestGuard::cookie_name() const { return "setplay-token-" + std::to_string(port_); }

std::string RequestGuard::set_cookie_value() const {
  return cookie_name() + "=" + token_ + "; Path=/; HttpOnly; SameSite=Strict";
}

bool RequestGuard::token_shown(const RequestFacts& request) const {
  if (token_.empty()) return true;
  if (request.query_token && token_matches(*request.query_token)) return true;
  if (request.authorization) {
    std::string_view value = trim(*request.authorization);
    constexpr std::string_view scheme = "bearer ";
    if (value.size() > scheme.size() && lower(value.substr(0, scheme.size())) == scheme &&
        token_matches(trim(value.substr(scheme.size()))))
      return true;
  }
  if (request.cookie) {
    const std::string name = cookie_name();
    std::string_view rest = *request.cookie;
    while (!rest.empty()) {
      const std::size_t semicolon = rest.find(';');
      std::string_view pair = trim(rest.substr(0, semicolon));
      rest = semicolon == std::string_view::npos ? std::string_view() : rest.substr(semicolon + 1);
      const std::size_t equals = pair.find('=');
      if (equals != std::string_view::npos && pair.substr(0, equals) == name &&
          token_matches(pair.substr(equals + 1)))
        return true;
    }
  }
  return false;
}

bool is_api_path(std::string_view path) { return path == "/api" || path.rfind("/api/", 0) == 0; }

bool is_loopback_host(std::string_view host) {
  std::string name = lower(trim(host));
  if (name.size() > 2 && name.front() == '[' && name.back() == ']') name = name.substr(1, name.size() - 2);
  if (name == "localhost" || name == "::1") return true;
  return is_ipv4_literal(name) && starts_with(name, "127.");
}

std::string random_token() {
  unsigned char bytes[24];
  std::size_t filled = 0;
  while (filled < sizeof bytes) {
    const ssize_t got = ::getrandom(bytes + filled, sizeof bytes - filled, 0);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("getrandom failed: no token can be made");
    }
    filled += static_cast<std::size_t>(got);
  }
  static constexpr char hex[] = "0123456789abcdef";
  std::string token;
  for (unsigned char b : bytes) {
    token += hex[b >> 4];
    token += hex[b & 15];
  }
  return token;
}

bool RequestGuard::authority_allowed(std::string_view authority) const {
  std::string name;
  std::optional<int> port;
  if (!split_authority(authority, name, port)) return false;
  if (port.value_or(80) != port_) return false;
  if (std::find(names_.begin(), names_.end(), name) != names_.end()) return true;
  return any_ip_literal_ && (is_ipv4_literal(name) || is_bracketed_ipv6_literal(name));
}

bool RequestGuard::origin_allowed(std::string_view origin) const {
  // Only our own scheme: the server speaks plain HTTP. "null" (sandboxed frames, file://) fails.
  constexpr std::string_view scheme = "http://";
  std::string value = lower(trim(origin));
  if (!starts_with(value, scheme)) return false;
  std::string_view authority = std::string_view(value).substr(scheme.size());
  if (authority.empty() || authority.find('/') != std::string_view::npos) return false;
  return authority_allowed(authority);
}

std::string RequestGuard::allowed_list() const {
  std::string out;
  for (const auto& name : names_) out += (out.empty() ? "" : ", ") + name + ":" + std::to_string(port_);
  if (any_ip_literal_) out += ", any IP address:" + std::to_string(port_);
  return out;
}

bool changes_state_or_starts_work(std::string_view method, std::string_view path) {
  if (method != "GET" && method != "HEAD" && method != "OPTIONS") return true;
  if (path == "/api/library/events") return true;
  constexpr std::string_view events = "/events";
  // /api/preview/ID/events runs the engine, /api/eval/ID/events follows an evaluation.
  for (std::string_view prefix : {std::string_view("/api/preview/"), std::string_view("/api/eval/")}) {
    if (starts_with(path, prefix) && path.size() > prefix.size() + events.size() &&
        path.substr(path.size() - events.size()) == events &&
        path.substr(prefix.size(), path.size() - prefix.size() - events.size()).find('/') == std::string_view::npos)
      return true;
  }
  return false;
}

std::optional<Rejection> RequestGuard::check(const RequestFacts& request) const {
  // DNS rebinding: a page on attacker.example that resolves to 127.0.0.1 still says so in Host.
  if (!request.host) return Rejection{400, "the request has no Host header"};
  if (!authority_allowed(trim(*request.host))) {
    return Rejection{421, "this server does not answer to Host \"" + std::string(request.host->substr(0, 100)) +
                              "\" (allowed: " + allowed_list() +
                              "; `setplay serve --host NAME` allows NAME)"};
  }
  // Another process or user of this machine reaches 127.0.0.1 too: the API needs the token.
  if (is_api_path(request.path) && !token_shown(request)) {
    return Rejection{401, "this server needs its token: open the address `setplay serve` printed (it ends in "
                          "?token=...), or send \"Authorization: Bearer TOKEN\""};
  }
  if (changes_state_or_starts_work(request.method, request.path)) {
    // Browsers send Sec-Fetch-Site on every request; only our own pages may write or start work.
    if (request.sec_fetch_site) {
      std::string site = lower(trim(*request.sec_fetch_site));
      if (site != "same-origin" && site != "none") {
        return Rejection{403, "cross-site request refused (Sec-Fetch-Site: " + site.substr(0, 40) + ")"};
      }
    }
    // A missing Origin is a non-browser client (curl, scripts): those are not the threat.
    if (request.origin && !origin_allowed(*request.origin)) {
      return Rejection{403, "cross-origin request refused (Origin: " + std::string(request.origin->substr(0, 100)) +
                                "); only pages of this server may change the library or start work"};
    }
  }
  if (request.content_encoding) {
    std::string coding = lower(trim(*request.content_encoding));
    // A compressed body would be inflated past the size limit before any route could refuse it.
    if (!coding.empty() && coding != "identity") {
      return Rejection{415, "compressed request bodies (Content-Encoding: " + coding.substr(0, 40) +
                                ") are not accepted"};
    }
  }
  if (request.method == "POST") {
    // Every POST body is JSON; text/plain and forms are what a cross-site page can send unasked.
    std::string type = request.content_type ? media_type(*request.content_type) : std::string();
    if (type != "application/json") {
      return Rejection{415, "request bodies must be JSON with Content-Type: application/json (got " +
                                (type.empty() ? std::string("none") : "\"" + type.substr(0, 60) + "\"") + ")"};
    }
  }
  if (request.content_length) {
    std::string_view text = trim(*request.content_length);
    std::uint64_t length = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), length);
    // Up to 4x the limit the body is read and dropped, then 413, which every client sees;
    // beyond that, refuse before reading (a client still sending may see a reset instead).
    if ((error == std::errc::result_out_of_range) ||
        (error == std::errc() && end == text.data() + text.size() && length / 4 > max_body_bytes_)) {
      return Rejection{413, "request body is larger than " + std::to_string(max_body_bytes_) + " bytes"};
    }
  }
  return std::nullopt;
}

bool json_nesting_exceeds(std::string_view json, std::size_t limit) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (char c : json) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return false;
}

std::optional<ByteRange> single_byte_range(std::string_view header, std::size_t size) {
  header = trim(header);
  constexpr std::string_view unit = "bytes=";
  if (!starts_with(lower(header.substr(0, unit.size())), unit)) return std::nullopt;
  std::string_view spec = trim(header.substr(unit.size()));
  if (spec.find(',') != std::string_view::npos) return std::nullopt;  // several: the whole file
  auto dash = spec.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  auto number = [](std::string_view text, std::uint64_t& value) {
    text = trim(text);
    if (text.empty()) return false;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size();
  };
  std::uint64_t first = 0, last = 0;
  const bool has_first = number(spec.substr(0, dash), first);
  const bool has_last = number(spec.substr(dash + 1), last);
  if (!trim(spec.substr(0, dash)).empty() && !has_first) return std::nullopt;
  if (!trim(spec.substr(dash + 1)).empty() && !has_last) return std::nullopt;
  ByteRange range;
  if (!has_first) {  // "-N": the last N bytes
    if (!has_last) return std::nullopt;
    if (last == 0) return ByteRange{0, 0, true};
    range.length = static_cast<std::size_t>(std::min<std::uint64_t>(last, size));
    range.offset = size - range.length;
    if (size == 0) range.unsatisfiable = true;
    return range;
  }
  if (has_last && last < first) return std::nullopt;
  if (first >= size) return ByteRange{0, 0, true};
  range.offset = static_cast<std::size_t>(first);
  const std::uint64_t end = has_last ? std::min<std::uint64_t>(last, size - 1) : size - 1;
  range.length = static_cast<std::size_t>(end - first + 1);
  return range;
}

}  // namespace setplay::server
