// A test's client of one Server-Sent Events stream (library changes, previews,
// evaluations): reads on its own thread and keeps everything received.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include <httplib.h>

#include "server_fixture.hpp"

namespace setplay::server::testing {

class SseReader {
 public:
  // Shows the test servers' token (server_fixture.hpp) unless `headers` say otherwise.
  SseReader(int port, std::string path, httplib::Headers headers = {}) {
    if (headers.find("Authorization") == headers.end()) headers.emplace("Authorization", bearer());
    thread_ = std::thread([this, port, path = std::move(path), headers = std::move(headers)] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(60, 0);
      auto result = client.Get(path, headers, [this](const char* data, std::size_t size) {
        std::lock_guard lock(mutex_);
        text_.append(data, size);
        changed_.notify_all();
        return !closing_;
      });
      std::lock_guard lock(mutex_);
      status_ = result ? result->status : -1;
      finished_ = true;
      changed_.notify_all();
    });
  }
  ~SseReader() { close(); }

  // Waits until the received text contains `needle` (or the stream ended).
  bool wait_for(const std::string& needle, std::chrono::seconds timeout = std::chrono::seconds(20)) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return text_.find(needle) != std::string::npos; });
  }
  bool wait_finished(std::chrono::seconds timeout = std::chrono::seconds(60)) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return finished_; });
  }
  // The reader leaves at the next bytes it receives (a keep-alive at the latest).
  void request_close() {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  void close() {
    request_close();
    if (thread_.joinable()) thread_.join();
  }
  std::string text() {
    std::lock_guard lock(mutex_);
    return text_;
  }
  int status() {  // the stream's HTTP status once it ended (-1: no answer)
    std::lock_guard lock(mutex_);
    return status_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::string text_;
  bool closing_ = false, finished_ = false;
  int status_ = 0;
  std::thread thread_;
};

}  // namespace setplay::server::testing
