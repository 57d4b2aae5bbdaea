// The checks every request passes before a route sees it (docs/api.md, "Security"):
// Host against the names this server answers to (DNS rebinding), Origin and
// Sec-Fetch-Site on requests that change state or start work (cross-site writes), the
// content type of JSON bodies, and the declared body size. No HTTP library here: the
// caller hands in the few header values, so the rules are testable on their own.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/core/json.hpp"

namespace setplay::server {

struct RequestFacts {
  std::string_view method, path;
  std::optional<std::string_view> host, origin, sec_fetch_site, content_type, content_encoding,
      content_length;
  // The three places a client may show the token (docs/api.md, "The token").
  std::optional<std::string_view> authorization, cookie, query_token;
};

struct Rejection {
  int status = 400;
  std::string message;
};

class RequestGuard {
 public:
  // `bound_host` is what the server listens on (ServerOptions::host): loopback addresses
  // allow the loopback names, a wildcard address also any IP literal, and any other name
  // or address is allowed as itself (plus the loopback names).
  RequestGuard(std::string_view bound_host, int port, std::size_t max_body_bytes);
  // Every /api request must then show `token` (empty: no check, `--no-token`).
  RequestGuard(std::string_view bound_host, int port, std::size_t max_body_bytes, std::string token);

  std::optional<Rejection> check(const RequestFacts& request) const;

  // "host[:port]" accepted as the Host of a request (or the authority of an Origin).
  bool authority_allowed(std::string_view authority) const;
  bool origin_allowed(std::string_view origin) const;
  // The Host values accepted, for messages: "127.0.0.1:8080, localhost:8080, ...".
  std::string allowed_list() const;
  // Whether the request shows the token: "Authorization: Bearer T", ?token=T, or the cookie.
  bool token_shown(const RequestFacts& request) const;
  bool token_matches(std::string_view candidate) const;
  // The cookie that stands for the token: "setplay-token-PORT" (cookies ignore ports, so
  // two servers on one host must not share a name), HttpOnly and SameSite=Strict.
  std::string cookie_name() const;
  std::string set_cookie_value() const;

 private:
  std::vector<std::string> names_;  // lower case; IPv6 with brackets
  bool any_ip_literal_ = false;
  int port_;
  std::size_t max_body_bytes_;
  std::string token_;
};

// Whether `host` (ServerOptions::host) is a loopback address or name: 127.0.0.0/8, ::1,
// localhost. Anything else needs a token (EditorServer::bind refuses otherwise).
bool is_loopback_host(std::string_view host);

bool is_api_path(std::string_view path);

// True for the requests that change state or start work: every method other than GET,
// HEAD and OPTIONS, and the GETs that open an event stream (a preview run, library events).
bool changes_state_or_starts_work(std::string_view method, std::string_view path);

// True when `json` nests arrays/objects deeper than `limit`; a linear scan with no
// recursion and no allocation, meant to run before a DOM is built. Malformed input is
// left to the real parser (this only counts brackets outside strings).
bool json_nesting_exceeds(std::string_view json, std::size_t limit);

// The largest nesting of a JSON request body (docs/api.md): core's bound on JSON text
// (kMaxJsonTextDepth, two brackets per nested node) plus the request's own object, so
// the server refuses nothing core's decoder accepts; far below what recursive code can take.
constexpr std::size_t max_json_depth = setplay::kMaxJsonTextDepth + 1;

// One byte range of a static file, from a Range header. nullopt: serve the whole file
// (no header, not "bytes=", several ranges, or a malformed one: RFC 9110 lets a server
// ignore Range). `unsatisfiable` when the one range lies beyond the end.
struct ByteRange {
  std::size_t offset = 0, length = 0;
  bool unsatisfiable = false;
};
std::optional<ByteRange> single_byte_range(std::string_view header, std::size_t size);

}  // namespace setplay::server
