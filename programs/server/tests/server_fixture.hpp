// A real EditorServer on an ephemeral loopback port, with a fresh library and web folder
// per test; always stopped and joined in TearDown.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "setplay/server/server.hpp"

namespace setplay::server::testing {

using nlohmann::json;

// The token every test server is started with (ServerOptions::token), and what a client
// adds to show it.
inline constexpr const char* test_token = "test-token-5b1f0c9e";
inline std::string bearer() { return std::string("Bearer ") + test_token; }
// The header line for requests written on a raw socket.
inline std::string auth_line() { return "Authorization: " + bearer() + "\r\n"; }

inline std::filesystem::path make_temp_dir(const char* prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (std::string(prefix) + "XXXXXX")).string();
  char* made = ::mkdtemp(pattern.data());
  if (!made) throw std::runtime_error("mkdtemp failed");
  return made;
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

inline std::string thesis_corner() { return read_file(SETPLAY_SOURCE_DIR "/tests/fixtures/thesis_corner.setplay"); }

inline json body_json(const httplib::Result& result) {
  if (!result) return json();
  return json::parse(result->body, nullptr, false);
}

class ServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    library_ = make_temp_dir("setplay-library-");
    web_ = make_temp_dir("setplay-web-");
    write_file(web_ / "index.html", "<!doctype html><title>Setplay</title>");
    std::filesystem::create_directory(web_ / "src");
    write_file(web_ / "src" / "app.js", "export const answer = 42;\n");
    ServerOptions options;
    options.port = 0;
    options.library_dir = library_;
    options.web_dir = web_;
    options.token = test_token;
    options.library_poll_interval = std::chrono::milliseconds(50);
    options.keep_alive_interval = std::chrono::milliseconds(300);
    customize(options);
    server_ = std::make_unique<EditorServer>(options);
    const Result<void> bound = server_->bind();
    ASSERT_TRUE(bound) << bound.error().message;
    server_->start();
  }

  void TearDown() override {
    if (server_) server_->stop();
    server_.reset();
    std::error_code ignored;
    std::filesystem::remove_all(library_, ignored);
    std::filesystem::remove_all(web_, ignored);
  }

  virtual void customize(ServerOptions&) {}

  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    c->set_read_timeout(20, 0);
    c->set_connection_timeout(5, 0);
    c->set_default_headers({{"Authorization", bearer()}});
    return c;
  }

  httplib::Result post_json(const std::string& path, const json& body) const {
    return client()->Post(path.c_str(), body.dump(), "application/json");
  }

  std::filesystem::path library_, web_;
  std::unique_ptr<EditorServer> server_;
};

}  // namespace setplay::server::testing
