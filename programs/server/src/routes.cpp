#include "routes.hpp"

#include <httplib.h>

#include <array>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "api_error.hpp"
#include "figure_api.hpp"
#include "setplay/preview/preview.hpp"
#include "edit_api.hpp"
#include "scenario_api.hpp"
#include "strategy_api.hpp"
#include "language_api.hpp"
#include "request_guard.hpp"
#include "setplay/core/diagnostic_codes.hpp"
#include "setplay/core/diagnostics.hpp"
#include "setplay/core/text_bytes.hpp"

namespace setplay::server {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// ---------------------------------------------------------------------------- helpers

std::string dump(const json& body) {
  // Replace, not throw, on invalid UTF-8 that a text may carry into a message.
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

void send_json(httplib::Response& res, const json& body, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(dump(body), "application/json");
}

json request_json(const httplib::Request& req) {
  // Checked before the DOM is built: what consumes it (dump(), core's decoders) recurses.
  if (json_nesting_exceeds(req.body, max_json_depth)) {
    throw ApiError(400, "request body nests arrays/objects deeper than " + std::to_string(max_json_depth) +
                            " levels (the limit)");
  }
  json body;
  try {
    body = json::parse(req.body);
  } catch (const json::parse_error& error) {
    throw ApiError(400, std::string("request body is not JSON: ") + error.what());
  } catch (const json::exception& error) {  // e.g. out_of_range.406 for 1e999
    throw ApiError(400, std::string("request body is not usable JSON: ") + error.what());
  }
  if (!body.is_object()) throw ApiError(400, "request body must be a JSON object");
  return body;
}

// Shows a rejected name safely: printable ASCII as is, other bytes as \xNN.
std::string printable(std::string_view text) {
  std::string out;
  for (unsigned char c : text.substr(0, 120)) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    }
  }
  return out;
}

std::string checked_name(std::string_view requested) {
  auto name = library_name(requested);
  if (!name) {
    throw ApiError(400, "invalid library name \"" + printable(requested) +
                            "\": use 1-100 of A-Z a-z 0-9 _ -, optionally followed by .setplay");
  }
  return *name;
}

// One rule for what a save may write, whichever form it came in: UTF-8 text without NUL
// bytes, as the parser reads it (E102, E103). A text that breaks it is 422, with where.
std::string_view checked_text(std::string_view text) {
  const auto bad = first_bad_text_byte(text);
  if (!bad) return text;
  const SourceMap source(text);
  const LineColumn at = source.locate(static_cast<std::uint32_t>(bad->offset));
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[bad->offset]));
  throw ApiError(422,
                 "text:" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " +
                     (bad->nul ? std::string("a NUL byte") : std::string("byte ") + byte + " is not UTF-8") +
                     "; a library file is UTF-8 text without NUL bytes, nothing was written [" +
                     (bad->nul ? diagnostic_code("E102") : diagnostic_code("E103")) + "]",
                 {{"line", at.line}, {"column", at.column}, {"offset", bad->offset}});
}

json info_json(const LibraryFileInfo& info) {
  return {{"name", info.name}, {"size", info.size}, {"mtime", info.mtime_ms}, {"etag", info.etag}};
}

json listing_json(const LibraryFileInfo& info) {
  json entry = info_json(info);
  entry["kind"] = info.kind;
  if (info.kind == "setplay") entry["scenarios"] = info.scenarios;
  return entry;
}

// "libraryScenario": NAME[.VARIANT] becomes the request's scenario, read from the library.
void resolve_library_scenario(json& request, const LibraryStore& library) {
  auto it = request.find("libraryScenario");
  if (it == request.end() || it->is_null()) return;
  if (request.contains("scenario")) throw ApiError(400, "give \"scenario\" or \"libraryScenario\", not both");
  if (!it->is_string()) throw ApiError(400, "field \"libraryScenario\" must be a string");
  const std::string requested = it->get<std::string>();
  auto name = scenario_name(requested);
  if (!name) throw ApiError(400, "invalid library scenario name \"" + printable(requested) + "\"");
  auto text = library.read_scenario(*name);
  if (!text) throw ApiError(404, "no library scenario " + *name + ".scenario.json");
  if (json_nesting_exceeds(*text, max_json_depth)) {
    throw ApiError(422, "library scenario " + *name + ".scenario.json nests deeper than " +
                            std::to_string(max_json_depth) + " levels");
  }
  json scenario = json::parse(*text, nullptr, false);
  if (scenario.is_discarded()) throw ApiError(422, "library scenario " + *name + ".scenario.json is not JSON");
  request["scenario"] = std::move(scenario);
}

// A failed write is a 500 with the Failure's message; the outcomes map to their statuses.
void send_write_result(httplib::Response& res, const WriteResult& written, int success_status) {
  if (!written) throw ApiError(500, written.error().message);
  const WriteOutcome& result = *written;
  switch (result.status) {
    case WriteStatus::written:
      res.set_header("ETag", result.info.etag);
      send_json(res, info_json(result.info), success_status);
      return;
    case WriteStatus::missing:
      throw ApiError(404, "no library file named \"" + result.info.name + "\"");
    case WriteStatus::exists:
      throw ApiError(409, "a library file named \"" + result.info.name + "\" already exists",
                     {{"etag", result.info.etag}});
    case WriteStatus::stale:
      throw ApiError(409, "library file changed since it was read", {{"etag", result.info.etag}});
  }
}

std::string sse_event(std::string_view kind, std::uint64_t id, std::string_view data) {
  std::string out;
  out.reserve(data.size() + kind.size() + 32);
  out += "event: ";
  out += kind;
  out += "\nid: ";
  out += std::to_string(id);
  out += '\n';
  // A data field ends at a line break: split a (never expected) multi-line payload.
  std::size_t start = 0;
  while (true) {
    std::size_t end = data.find('\n', start);
    out += "data: ";
    out += data.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    out += '\n';
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  out += '\n';
  return out;
}

bool write(httplib::DataSink& sink, const std::string& text) {
  return sink.write(text.data(), text.size());
}

// A ticket for one more event stream of this client (429 past the caps, the connection
// closed so that its worker is free at once); hold_stream() keeps it with the response.
StreamLimiter::Ticket stream_ticket(const httplib::Request& req, httplib::Response& res, ServerContext& context) {
  StreamLimiter::Ticket ticket = context.streams.try_open(req.remote_addr);
  if (!ticket) {
    res.set_header("Connection", "close");
    res.set_header("Retry-After", "5");
    throw ApiError(429, "too many open event streams (at most " + std::to_string(context.streams.max_per_client()) +
                            " per client and " + std::to_string(context.streams.max_total()) +
                            " in all); close some (other tabs or scripts)");
  }
  return ticket;
}

// After the stream's provider is set: its releaser lives as long as the stream.
void hold_stream(httplib::Response& res, StreamLimiter::Ticket ticket) {
  res.content_provider_resource_releaser_ = [ticket = std::move(ticket)](bool) {};
}

void prepare_stream(httplib::Response& res) {
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Accel-Buffering", "no");
}

std::string_view mime_type(const std::filesystem::path& path) {
  static const std::map<std::string, std::string_view> types = {
      {".html", "text/html; charset=utf-8"},       {".htm", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},   {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},         {".json", "application/json"},
      {".map", "application/json"},                {".svg", "image/svg+xml"},
      {".png", "image/png"},                       {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},       {".md", "text/markdown; charset=utf-8"},
      {".setplay", "text/plain; charset=utf-8"},   {".woff2", "font/woff2"},
      {".wasm", "application/wasm"},               {".webmanifest", "application/manifest+json"}};
  auto it = types.find(path.extension().string());
  return it == types.end() ? std::string_view("application/octet-stream") : it->second;
}

// Whether an Accept-Encoding value takes `wanted`: listed, or `*`, without `;q=0`
// (RFC 9110 12.5.3).
bool accepts_coding(const std::string& accept_encoding, std::string_view wanted) {
  std::stringstream items(accept_encoding);
  for (std::string item; std::getline(items, item, ',');) {
    std::string coding = item.substr(0, item.find(';'));
    coding.erase(0, coding.find_first_not_of(" \t"));
    coding.erase(coding.find_last_not_of(" \t") + 1);
    for (char& c : coding) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (coding != wanted && coding != "*" && !(wanted == "gzip" && coding == "x-gzip")) continue;
    const auto q = item.find(";q=");
    if (q != std::string::npos && std::strtod(item.c_str() + q + 3, nullptr) <= 0.0) return false;
    return true;
  }
  return false;
}

// ------------------------------------------------------------------------ route table

// Keeps every (method, pattern) so that a known path with the wrong method gets 405.
class RouteTable {
 public:
  RouteTable(httplib::Server& server, const ServerOptions& options) : server_(server), options_(options) {}

  void add(const std::string& method, const std::string& pattern, httplib::Server::Handler handler) {
    routes_.push_back({method, std::regex(pattern), pattern.rfind("/api", 0) == 0});
    if (method == "GET") server_.Get(pattern, std::move(handler));
    else if (method == "POST") server_.Post(pattern, with_capped_body(std::move(handler)));
    else if (method == "PUT") server_.Put(pattern, with_capped_body(std::move(handler)));
    else if (method == "DELETE") server_.Delete(pattern, std::move(handler));
  }

  // "GET, HEAD" style list of the methods that would serve `path`; empty if none.
  std::string allowed_methods(const std::string& path) const {
    std::string allowed;
    for (const auto& route : routes_) {
      if (!route.api && is_api_path(path)) continue;  // the static fallback does not own /api
      if (!std::regex_match(path, route.pattern)) continue;
      if (allowed.find(route.method) != std::string::npos) continue;
      allowed += (allowed.empty() ? "" : ", ") + route.method;
      if (route.method == "GET") allowed += ", HEAD";
    }
    return allowed;
  }

 private:
  struct Route {
    std::string method;
    std::regex pattern;
    bool api;
  };
  // httplib's own limit covers Content-Length bodies only: a chunked one was read whole
  // (64 MiB and more). Every body is read here: nothing is kept past the limit, and a
  // body that takes longer than the body timeout is cut off.
  httplib::Server::HandlerWithContentReader with_capped_body(httplib::Server::Handler handler) const {
    const std::size_t limit = options_.max_body_bytes;
    const auto timeout = options_.body_timeout;
    return [handler = std::move(handler), limit, timeout](const httplib::Request& req, httplib::Response& res,
                                                         const httplib::ContentReader& reader) {
      std::string body;
      std::size_t received = 0;
      bool too_large = false, too_slow = false;
      const auto deadline = Clock::now() + timeout;
      const bool complete = reader([&](const char* data, std::size_t size) {
        if (Clock::now() > deadline) return !(too_slow = true);  // a slow sender holds a worker
        received += size;
        if (received > limit) {
          // Read on and drop, up to 4x the limit, so that a client still sending sees the
          // 413 instead of a reset connection; past that, stop reading.
          too_large = true;
          std::string().swap(body);
          return received <= 4 * limit;
        }
        body.append(data, size);
        return true;
      });
      if (too_large || too_slow || !complete) {
        res.set_header("Connection", "close");  // the rest of the body may still be on the wire
        if (too_slow) throw ApiError(408, "request body took longer than " + std::to_string(timeout.count()) + " ms");
        if (too_large) throw ApiError(413, "request body is larger than " + std::to_string(limit) + " bytes");
        throw ApiError(400, "request body is incomplete or malformed");
      }
      // The handlers read req.body, as they would without a content reader.
      const_cast<httplib::Request&>(req).body = std::move(body);
      handler(req, res);
    };
  }

  httplib::Server& server_;
  const ServerOptions& options_;
  std::vector<Route> routes_;
};

// --------------------------------------------------------------------- SSE: previews

void stream_preview(httplib::Response& res, ServerContext& context, std::string id,
                    std::shared_ptr<const PreparedPreview> preview, int rate, std::int64_t resume_after) {
  prepare_stream(res);
  res.set_chunked_content_provider(
      "text/event-stream", [&context, id, preview, rate, resume_after](std::size_t, httplib::DataSink& sink) {
        if (!write(sink, "retry: 2000\n\n")) return false;
        std::int64_t sequence = -1;
        const auto period = rate > 0 ? std::chrono::microseconds(1'000'000 / rate) : std::chrono::microseconds(0);
        auto next_frame = Clock::now();
        auto emit = [&](std::string_view kind, const std::string& line) {
          if (context.stopping) return false;
          if (++sequence <= resume_after) return true;  // the client has these already
          if (kind == "frame" && rate > 0) {
            // Pace frames to the display rate; wake often enough to notice a shutdown.
            while (Clock::now() < next_frame) {
              if (context.stopping) return false;
              std::this_thread::sleep_for(
                  std::min<Clock::duration>(next_frame - Clock::now(), std::chrono::milliseconds(50)));
            }
            next_frame = std::max(next_frame, Clock::now() - period) + period;
          }
          return write(sink, sse_event(kind, static_cast<std::uint64_t>(sequence), line));
        };
        PreviewRunResult result;
        if (preview->real) {
          // A trial run for real: its trace once it has run (seconds), then as a preview's.
          if (!write(sink, ": running the trial in rcssserver\n\n")) return false;
          auto trace = context.real_trials.trace(id, *preview, context.stopping);
          if (!trace) result.error = trace.error().message;
          else
            for (const preview::TraceRecord& record : **trace) {
              const std::string_view kind = preview::trace_record_type(record);
              if (kind == "summary") result.summary_sent = true;
              if (!emit(kind, preview::encode_trace_record(record))) {
                result.stopped = true;
                break;
              }
            }
        } else {
          result = PreviewRegistry::run(*preview, emit);
        }
        if (result.stopped) return false;  // the client went away or the server stops
        if (!result.error.empty()) {
          write(sink, sse_event("error", static_cast<std::uint64_t>(sequence + 1),
                                dump(json{{"error", result.error}})));
        }
        sink.done();
        return true;
      });
}

// --------------------------------------------------------------- SSE: evaluations

json eval_progress_json(const EvalSnapshot& s) {
  const double rate = s.seconds > 0 ? static_cast<double>(s.done) / s.seconds : 0;
  json out = {{"done", s.done}, {"total", s.total}, {"seconds", s.seconds}, {"trialsPerSecond", rate}};
  out["secondsLeft"] = rate > 0 ? json(static_cast<double>(s.total - std::min(s.done, s.total)) / rate) : json(nullptr);
  return out;
}

json eval_status_json(const std::string& id, const EvalSnapshot& s) {
  json out = eval_progress_json(s);
  out["id"] = id;
  out["state"] = eval_state_name(s.state);
  if (s.state == EvalState::queued) out["queuePosition"] = s.queue_position;
  if (s.state == EvalState::done) out["result"] = json::parse(s.result);
  if (s.state == EvalState::failed) out["error"] = s.error;
  return out;
}

// queued {position} while it waits, progress {done, total, ...} while it runs, then
// result (the eval JSON form), cancelled or error, and the stream ends. The stream's
// end before the evaluation's (a closed tab) cancels it.
void stream_eval(httplib::Response& res, ServerContext& context, std::string id) {
  prepare_stream(res);
  res.set_chunked_content_provider("text/event-stream", [&context, id](std::size_t, httplib::DataSink& sink) {
    context.evals.watch(id);
    struct Unwatch {
      ServerContext& context;
      const std::string& id;
      ~Unwatch() { context.evals.unwatch(id); }
    } unwatch{context, id};
    if (!write(sink, "retry: 2000\n\n")) return false;
    std::uint64_t seen = ~std::uint64_t{0}, sequence = 0;  // no version yet: the first wait returns at once
    std::optional<std::size_t> position;
    while (!context.stopping) {
      auto s = context.evals.wait(id, seen, std::chrono::milliseconds(1000));
      if (!s) {
        write(sink, sse_event("error", sequence, dump(json{{"error", "the evaluation expired"}})));
        break;
      }
      if (s->version == seen) {  // nothing new: a closed client shows only when written to
        if (!write(sink, ": keep-alive\n\n")) return false;
        continue;
      }
      seen = s->version;
      bool ok = true, over = true;
      switch (s->state) {
        case EvalState::queued:
          over = false;
          if (position != s->queue_position) {
            position = s->queue_position;
            ok = write(sink, sse_event("queued", sequence++, dump(json{{"position", *position}})));
          }
          break;
        case EvalState::running:
          over = false;
          ok = write(sink, sse_event("progress", sequence++, dump(eval_progress_json(*s))));
          break;
        case EvalState::done:
          ok = write(sink, sse_event("progress", sequence++, dump(eval_progress_json(*s)))) &&
               write(sink, sse_event("result", sequence++, s->result));
          break;
        case EvalState::cancelled:
          ok = write(sink, sse_event("cancelled", sequence++, dump(json{{"done", s->done}, {"total", s->total}})));
          break;
        case EvalState::failed:
          ok = write(sink, sse_event("error", sequence++, dump(json{{"error", s->error}})));
          break;
      }
      if (!ok) return false;
      if (over) break;
    }
    if (context.stopping) return false;
    sink.done();
    return true;
  });
}

// ---------------------------------------------------------------- SSE: library events

void stream_library_events(httplib::Response& res, ServerContext& context) {
  prepare_stream(res);
  const std::uint64_t start = context.watcher.latest_sequence();
  res.set_chunked_content_provider("text/event-stream", [&context, start](std::size_t, httplib::DataSink& sink) {
    if (!write(sink, "retry: 1000\n\n: connected\n\n")) return false;
    std::uint64_t seen = start;
    auto last_write = Clock::now();
    const auto keep_alive = context.options.keep_alive_interval;
    while (!context.stopping) {
      auto wait = std::min<std::chrono::milliseconds>(
          std::chrono::milliseconds(500),
          std::max<std::chrono::milliseconds>(std::chrono::milliseconds(1),
              std::chrono::duration_cast<std::chrono::milliseconds>(keep_alive - (Clock::now() - last_write))));
      for (const auto& event : context.watcher.wait_for_events(seen, wait)) {
        json data = event.kind == "deleted" ? json{{"name", event.info.name}} : info_json(event.info);
        if (!write(sink, sse_event(event.kind, event.sequence, dump(data)))) return false;
        seen = event.sequence;
        last_write = Clock::now();
      }
      if (Clock::now() - last_write >= keep_alive) {
        if (!write(sink, ": keep-alive\n\n")) return false;
        last_write = Clock::now();
      }
    }
    sink.done();
    return true;
  });
}

// ------------------------------------------------------------------------ static files

// A body of known length from a content provider: httplib neither copies it nor
// compresses it again on every request (it does both to a set_content() body).
// `bytes` lies in `file`, which the provider keeps alive until the response is sent.
void send_cached(httplib::Response& res, std::shared_ptr<const StaticFile> file, std::string_view bytes,
                 const std::string& type) {
  res.set_content_provider(bytes.size(), type, [file = std::move(file), bytes](std::size_t offset, std::size_t length,
                                                                               httplib::DataSink& sink) {
    return sink.write(bytes.data() + offset, std::min(length, bytes.size() - offset));
  });
}

void serve_static(const httplib::Request& req, httplib::Response& res, const ServerContext& context) {
  if (is_api_path(req.path)) {
    res.status = 404;  // empty: the error handler tells 404 from 405
    return;
  }
  const auto& root = context.options.web_dir;
  if (root.empty()) throw ApiError(404, "no web folder is served");
  std::filesystem::path relative;
  std::stringstream segments(req.path);
  for (std::string segment; std::getline(segments, segment, '/');) {
    if (segment.empty() || segment == ".") continue;
    if (segment == ".." || segment.find('\0') != std::string::npos || segment.find('\\') != std::string::npos) {
      throw ApiError(404, "not found: " + printable(req.path));
    }
    relative /= segment;
  }
  auto file = context.web_files.get(relative);
  if (!file) throw ApiError(404, "not found: " + printable(req.path));
  const std::string type(mime_type(file->path));
  res.set_header("Cache-Control", "no-cache");
  res.set_header("Accept-Ranges", "bytes");
  res.set_header("Vary", "Accept-Encoding");
  // A compressed copy for a whole-file GET from a browser that takes its coding; a range
  // counts bytes of the plain file, so it gets that.
  const std::string accept_encoding = req.get_header_value("Accept-Encoding");
  for (const auto& copy : file->encoded) {
    if (req.has_header("Range") || !accepts_coding(accept_encoding, copy.coding)) continue;
    res.set_header("ETag", copy.etag);
    if (req.get_header_value("If-None-Match") == copy.etag) {
      res.status = 304;
      return;
    }
    res.set_header("Content-Encoding", std::string(copy.coding));
    send_cached(res, file, copy.body, type);
    return;
  }
  const std::string& etag = file->etag;
  res.set_header("ETag", etag);
  if (req.get_header_value("If-None-Match") == etag) {
    res.status = 304;
    return;
  }
  const std::string& body = file->body;
  // One range at most; several, or an If-Range for another version, get the whole file.
  const bool range_applies = req.has_header("Range") &&
                             (!req.has_header("If-Range") || req.get_header_value("If-Range") == etag);
  if (auto range = range_applies ? single_byte_range(req.get_header_value("Range"), body.size()) : std::nullopt) {
    if (range->unsatisfiable) {
      res.set_header("Content-Range", "bytes */" + std::to_string(body.size()));
      throw ApiError(416, "range not satisfiable: the file has " + std::to_string(body.size()) + " bytes");
    }
    res.status = 206;
    res.set_header("Content-Range", "bytes " + std::to_string(range->offset) + "-" +
                                        std::to_string(range->offset + range->length - 1) + "/" +
                                        std::to_string(body.size()));
    send_cached(res, file, std::string_view(body).substr(range->offset, range->length), type);
    return;
  }
  send_cached(res, file, body, type);
}

}  // namespace

// ---------------------------------------------------------------------------- routes

void register_routes(httplib::Server& server, ServerContext& context) {
  auto table = std::make_shared<RouteTable>(server, context.options);

  table->add("POST", "/api/parse", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, parse_route(request_json(req)));
  });
  table->add("POST", "/api/validate", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, validate_route(request_json(req)));
  });
  table->add("POST", "/api/format", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, format_route(request_json(req)));
  });
  table->add("POST", "/api/edit", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, edit_route(request_json(req)));
  });
  table->add("POST", "/api/scenario/edit", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, scenario_edit_route(request_json(req)));
  });
  table->add("POST", "/api/strategy/edit", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, strategy_edit_route(request_json(req)));
  });
  table->add("POST", "/api/strategy/targets", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, strategy_targets_route(request_json(req)));
  });
  table->add("POST", "/api/template", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, template_route(request_json(req)));
  });
  table->add("POST", "/api/export", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, export_route(request_json(req)));
  });
  table->add("POST", "/api/render", [](const httplib::Request& req, httplib::Response& res) {
    send_json(res, render_route(request_json(req)));
  });
  table->add("GET", "/api/profiles", [&context](const httplib::Request&, httplib::Response& res) {
    json profiles = profiles_json();
    profiles["engines"] = context.real_trials.engines_json();
    send_json(res, profiles);
  });

  // Library. The events route comes before the {name} routes that would match it.
  table->add("GET", "/api/library/events", [&context](const httplib::Request& req, httplib::Response& res) {
    auto ticket = stream_ticket(req, res, context);
    stream_library_events(res, context);
    hold_stream(res, std::move(ticket));
  });
  table->add("GET", "/api/library", [&context](const httplib::Request&, httplib::Response& res) {
    json files = json::array();
    for (const auto& info : context.library.list()) {
      json entry = listing_json(info);
      if (info.kind == "strategy") {
        // A strategy file names its field; one that does not decode names none.
        if (auto file = context.library.read(info.name)) entry.update(strategy_listing_facts(file->text));
      } else if (auto file = context.library.read(info.name)) {
        const LibraryFileFacts facts = library_file_facts(file->info.etag, file->text);
        entry["exports"] = {{"fcportugal", facts.exports_fcportugal}};
        entry["profile"] = {{"name", facts.inferred_profile}, {"source", "coordinates"}};
        if (!facts.problem.empty()) entry["error"] = facts.problem;
        // The scenario beside the file names its field; that wins (docs/profiles.md).
        // Read as the preview reads it: a scenario that does not decode names no field.
        if (auto scenario = context.library.read_scenario(info.name)) {
          const Result<preview::Scenario> decoded = preview::parse_scenario(*scenario);
          if (decoded && find_profile(decoded->profile))
            entry["profile"] = {{"name", decoded->profile}, {"source", "scenario"}};
        }
      }
      files.push_back(std::move(entry));
    }
    send_json(res, {{"files", files}});
  });
  table->add("POST", "/api/library", [&context](const httplib::Request& req, httplib::Response& res) {
    json body = request_json(req);
    std::string name = checked_name(required_string(body, "name"));
    WriteResult result = context.library.create(name, checked_text(required_string(body, "text")));
    if (result) result->info.name = name;
    if (result && result->status == WriteStatus::written) res.set_header("Location", "/api/library/" + name);
    send_write_result(res, result, 201);
  });
  // [\s\S]+ rather than [^/]+: a name with a slash is refused with 400, not routed away.
  const std::string file_route = R"(/api/library/([\s\S]+))";
  table->add("GET", file_route, [&context](const httplib::Request& req, httplib::Response& res) {
    std::string name = checked_name(req.matches[1].str());
    std::shared_ptr<const LibraryFileReader> file = context.library.open(name);
    if (!file) throw ApiError(404, "no library file named \"" + name + "\"");
    const LibraryFileInfo& info = file->info();
    res.set_header("ETag", info.etag);
    res.set_header("Cache-Control", "no-cache");
    // A file can be opened that cannot be saved back through the API: say so now.
    if (info.size > context.options.max_body_bytes) {
      res.set_header("X-Save-Refused", "the file has " + std::to_string(info.size) +
                                           " bytes, more than the " + std::to_string(context.options.max_body_bytes) +
                                           " a save may send: it can be read here but not saved");
    }
    if (req.get_header_value("If-None-Match") == info.etag) {
      res.status = 304;
      return;
    }
    if (info.size == 0) {
      res.set_content("", "text/plain; charset=utf-8");
      return;
    }
    // Sent a chunk at a time from the open file: a slow reader holds 64 KiB, not a copy.
    res.set_content_provider(static_cast<std::size_t>(info.size), "text/plain; charset=utf-8",
                             [file](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                               std::array<char, 64 * 1024> chunk;
                               const auto got = file->read_at(offset, chunk.data(), std::min(length, chunk.size()));
                               if (!got || *got == 0) return false;  // written in place meanwhile: cut
                               return sink.write(chunk.data(), *got);
                             });
  });
  table->add("PUT", file_route, [&context](const httplib::Request& req, httplib::Response& res) {
    std::string name = checked_name(req.matches[1].str());
    if (!req.has_header("If-Match")) {
      throw ApiError(428, "PUT needs an If-Match header with the ETag the text was read with");
    }
    const bool as_json = req.get_header_value("Content-Type").rfind("application/json", 0) == 0;
    json body;
    if (as_json) body = request_json(req);
    std::string_view text = as_json ? std::string_view(required_string(body, "text")) : std::string_view(req.body);
    WriteResult result = context.library.replace(name, checked_text(text), req.get_header_value("If-Match"));
    if (result) result->info.name = name;
    send_write_result(res, result, 200);
  });
  table->add("DELETE", file_route, [&context](const httplib::Request& req, httplib::Response& res) {
    std::string name = checked_name(req.matches[1].str());
    WriteResult result = context.library.remove(name, req.get_header_value("If-Match"));
    if (result) result->info.name = name;
    if (result && result->status == WriteStatus::stale) {
      throw ApiError(412, "library file changed since it was read", {{"etag", result->info.etag}});
    }
    if (!result || result->status != WriteStatus::written) send_write_result(res, result, 200);
    else send_json(res, {{"name", name}, {"deleted", true}});
  });

  // Previews.
  table->add("POST", "/api/preview", [&context](const httplib::Request& req, httplib::Response& res) {
    json request = request_json(req);
    resolve_library_scenario(request, context.library);
    std::string id = context.previews.create(request);
    send_json(res, {{"id", id}, {"events", "/api/preview/" + id + "/events"}});
  });
  // The live preview: a run and a quick estimate per edit, the older run of a page stopped.
  table->add("POST", "/api/live", [&context](const httplib::Request& req, httplib::Response& res) {
    json request = request_json(req);
    resolve_library_scenario(request, context.library);
    send_json(res, live_route(request, context.library, context.live));
  });
  table->add("GET", R"(/api/preview/([^/]+)/events)", [&context](const httplib::Request& req, httplib::Response& res) {
    auto preview = context.previews.find(req.matches[1].str());
    if (!preview) throw ApiError(404, "no preview \"" + printable(req.matches[1].str()) + "\" (unknown or expired)");
    int rate = 25;
    if (req.has_param("rate")) {
      const std::string text = req.get_param_value("rate");
      char* end = nullptr;
      long value = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || value < 0) throw ApiError(400, "rate must be an integer >= 0");
      rate = static_cast<int>(std::min<long>(value, 1000));
    }
    std::int64_t resume_after = -1;
    if (req.has_header("Last-Event-ID")) {
      const std::string text = req.get_header_value("Last-Event-ID");
      char* end = nullptr;
      long long value = std::strtoll(text.c_str(), &end, 10);
      if (!text.empty() && *end == '\0' && value >= 0) resume_after = value;
    }
    auto ticket = stream_ticket(req, res, context);
    stream_preview(res, context, req.matches[1].str(), std::move(preview), rate, resume_after);
    hold_stream(res, std::move(ticket));
  });

  // Evaluations (docs/api.md, "Evaluation").
  table->add("POST", "/api/eval", [&context](const httplib::Request& req, httplib::Response& res) {
    std::string id = context.evals.submit(request_json(req), context.library);
    send_json(res, {{"id", id}, {"events", "/api/eval/" + id + "/events"}}, 202);
  });
  const auto known_eval = [&context](const httplib::Request& req) {
    std::string id = req.matches[1].str();
    if (!context.evals.exists(id)) throw ApiError(404, "no evaluation \"" + printable(id) + "\" (unknown or expired)");
    return id;
  };
  table->add("GET", R"(/api/eval/([^/]+)/events)", [&context, known_eval](const httplib::Request& req, httplib::Response& res) {
    std::string id = known_eval(req);
    auto ticket = stream_ticket(req, res, context);
    stream_eval(res, context, std::move(id));
    hold_stream(res, std::move(ticket));
  });
  table->add("GET", R"(/api/eval/([^/]+))", [&context, known_eval](const httplib::Request& req, httplib::Response& res) {
    std::string id = known_eval(req);
    auto s = context.evals.wait(id, ~std::uint64_t{0}, std::chrono::milliseconds(0));
    if (!s) throw ApiError(404, "no evaluation \"" + printable(id) + "\" (unknown or expired)");
    send_json(res, eval_status_json(id, *s));
  });
  table->add("DELETE", R"(/api/eval/([^/]+))", [&context, known_eval](const httplib::Request& req, httplib::Response& res) {
    std::string id = known_eval(req);
    auto state = context.evals.cancel(id);
    if (!state) throw ApiError(404, "no evaluation \"" + printable(id) + "\" (unknown or expired)");
    send_json(res, {{"id", id}, {"state", eval_state_name(*state)}});
  });

  // Everything else that is a GET is a static file.
  table->add("GET", R"(/([\s\S]*))", [&context](const httplib::Request& req, httplib::Response& res) {
    serve_static(req, res, context);
  });

  // One envelope for every failure.
  server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr failure) {
    json body;
    int status = 500;
    try {
      std::rethrow_exception(failure);
    } catch (const ApiError& error) {
      status = error.status;
      body = error.extra;
      body["error"] = error.what();
    } catch (const std::exception& error) {
      body = {{"error", std::string("internal error: ") + error.what()}};
    } catch (...) {
      body = {{"error", "internal error"}};
    }
    res.headers.erase("ETag");
    send_json(res, body, status);
  });
  server.set_error_handler(httplib::Server::HandlerWithResponse(
      [table, &context](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty() || res.content_provider_) return httplib::Server::HandlerResponse::Unhandled;
    std::string message;
    if (res.status == 404) {
      if (std::string allowed = table->allowed_methods(req.path); !allowed.empty()) {
        res.status = 405;
        res.set_header("Allow", allowed);
        message = "method " + req.method + " is not allowed on " + printable(req.path) + " (allowed: " + allowed + ")";
      } else {
        message = "no route for " + req.method + " " + printable(req.path);
      }
    } else if (res.status == 413) {
      message = "request body is larger than " + std::to_string(context.options.max_body_bytes) + " bytes";
    } else {
      message = "HTTP error " + std::to_string(res.status);
    }
    send_json(res, {{"error", message}}, res.status);
    return httplib::Server::HandlerResponse::Handled;
  }));
}

}  // namespace setplay::server
