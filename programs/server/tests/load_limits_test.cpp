// Slow readers and greedy stream holders (issue 23, items 4 and 5): memory stays bounded
// whatever the number of readers of a file, and streams never take the workers that
// ordinary requests need.
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "raw_socket.hpp"
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

using Clock = std::chrono::steady_clock;

// This process's resident set (the server runs in it), in bytes.
std::size_t resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

void allow_many_files() {
  rlimit limit{};
  ::getrlimit(RLIMIT_NOFILE, &limit);
  limit.rlim_cur = limit.rlim_max;
  ::setrlimit(RLIMIT_NOFILE, &limit);
}

// A connection with a small receive buffer that sends `request` and reads only the head.
int open_slow_reader(int port, const std::string& request) {
  const int fd = connect_raw(port, 4096);
  if (fd >= 0 && !send_all(fd, request)) {
    ::close(fd);
    return -1;
  }
  return fd;
}

class SlowReaders : public ServerTest {};

// 100 slow readers of an 8 MiB file (the largest a save may write) took the server from
// 58 MB to 1.36 GB: each reply was a copy of the whole file.
TEST_F(SlowReaders, AHundredSlowReadersOfTheLargestFileKeepTheServersMemoryBounded) {
  allow_many_files();
  constexpr std::size_t file_size = 8u << 20;
  std::string text(file_size, ' ');
  for (std::size_t i = 0; i + 1 < text.size(); i += 64) text[i] = ';';
  write_file(library_ / "large.setplay", text);
  text.clear();
  text.shrink_to_fit();
  // One whole read first: what the first request costs (the ETag, the workers) is not growth.
  auto whole = client()->Get("/api/library/large");
  ASSERT_TRUE(whole);
  ASSERT_EQ(whole->status, 200);
  ASSERT_EQ(whole->body.size(), file_size);
  whole->body.clear();
  whole->body.shrink_to_fit();
  const std::size_t before = resident_bytes();

  const std::string request = "GET /api/library/large HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(server_->port()) +
                              "\r\n" + auth_line() + "\r\n";
  std::vector<int> readers;
  for (int i = 0; i < 100; ++i) {
    const int fd = open_slow_reader(server_->port(), request);
    ASSERT_GE(fd, 0) << "reader " << i;
    readers.push_back(fd);
  }
  for (int fd : readers) {
    const std::string head = read_response_head(fd, std::chrono::seconds(10));
    EXPECT_EQ(head.rfind("HTTP/1.1 200", 0), 0u) << head.substr(0, 100);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // every reply as far as the socket takes it
  const std::size_t during = resident_bytes();
  const double growth_mb = (static_cast<double>(during) - static_cast<double>(before)) / 1e6;
  std::printf("slow readers: RSS %.1f MB before, %.1f MB with 100 readers of 8 MiB (growth %.1f MB)\n",
              static_cast<double>(before) / 1e6, static_cast<double>(during) / 1e6, growth_mb);
  // A chunk (64 KiB) and a worker's stack per reader; one copy of the file each is 839 MB.
  EXPECT_LT(growth_mb, 64.0);
  for (int fd : readers) ::close(fd);
  auto after = client()->Get("/api/profiles");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

TEST_F(SlowReaders, AFileWrittenInPlaceDuringAReplyCutsTheReplyRatherThanMixVersions) {
  // Larger than what the kernel buffers on the way (a few MiB), so most is still unsent.
  constexpr std::size_t file_size = 24u << 20;
  write_file(library_ / "large.setplay", std::string(file_size, 'a'));
  const std::string request = "GET /api/library/large HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(server_->port()) +
                              "\r\n" + auth_line() + "\r\n";
  const int fd = open_slow_reader(server_->port(), request);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(read_response_head(fd, std::chrono::seconds(10)).rfind("HTTP/1.1 200", 0), 0u);
  {
    std::fstream in_place(library_ / "large.setplay", std::ios::in | std::ios::out | std::ios::binary);
    in_place.seekp(static_cast<std::streamoff>(file_size - 10));
    in_place << "bbbbbbbbbb";
  }
  std::string body;
  char buffer[65536];
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) body.append(buffer, static_cast<std::size_t>(n));
  ::close(fd);
  EXPECT_LT(body.size(), file_size) << "the whole reply was sent under the old ETag";
  EXPECT_EQ(body.find('b'), std::string::npos);
}

class ManyStreams : public ServerTest {};

// One client holding 600 library streams, more than the 512 workers, made 20 of 20
// ordinary requests fail, and 12 more after it stopped.
TEST_F(ManyStreams, SixHundredStreamsHeldAndOrdinaryRequestsAreStillAnsweredWithinASecond) {
  allow_many_files();
  const std::string request = "GET /api/library/events HTTP/1.1\r\nHost: 127.0.0.1:" +
                              std::to_string(server_->port()) + "\r\n" + auth_line() + "\r\n";
  std::vector<int> streams;
  for (int i = 0; i < 600; ++i) {
    const int fd = open_slow_reader(server_->port(), request);
    ASSERT_GE(fd, 0) << "stream " << i;
    streams.push_back(fd);
  }
  int opened = 0, refused = 0;
  for (int fd : streams) {
    const std::string head = read_response_head(fd, std::chrono::seconds(5));
    if (head.rfind("HTTP/1.1 200", 0) == 0) ++opened;
    else if (head.rfind("HTTP/1.1 429", 0) == 0) ++refused;
  }
  EXPECT_EQ(opened, 64) << "the cap per client";
  // The rest are refused with 429, or, when they come faster than the server classifies
  // them (a loaded machine), closed unanswered by its connection cap: none is a stream.
  EXPECT_GT(refused, 0);
  EXPECT_LE(opened + refused, 600);
  auto answered_within_a_second = [&](const char* when) {
    for (int i = 0; i < 20; ++i) {
      auto c = client();
      c->set_connection_timeout(1, 0);
      c->set_read_timeout(1, 0);
      const auto begin = Clock::now();
      auto res = i % 2 ? c->Get("/api/profiles") : c->Post("/api/parse", R"j({"text":"(setplay :name a)"})j", "application/json");
      const auto took = Clock::now() - begin;
      ASSERT_TRUE(res) << when << ": request " << i << " got no answer within 1 s";
      EXPECT_EQ(res->status, 200) << when << ": " << res->body;
      EXPECT_LT(took, std::chrono::seconds(1)) << when;
    }
  };
  answered_within_a_second("with 600 streams held");
  for (int fd : streams) ::close(fd);
  answered_within_a_second("after they were closed");
}

class FewStreams : public ServerTest {
  void customize(ServerOptions& options) override {
    options.max_streams = 6;
    options.max_streams_per_client = 4;
  }
};

TEST_F(FewStreams, AStreamBeyondTheCapIs429AndAClosedStreamFreesItsPlace) {
  const std::string request = "GET /api/library/events HTTP/1.1\r\nHost: 127.0.0.1:" +
                              std::to_string(server_->port()) + "\r\n" + auth_line() + "\r\n";
  std::vector<int> streams;
  for (int i = 0; i < 4; ++i) {
    streams.push_back(open_slow_reader(server_->port(), request));
    EXPECT_EQ(read_response_head(streams.back(), std::chrono::seconds(5)).rfind("HTTP/1.1 200", 0), 0u);
  }
  auto refused = client()->Get("/api/library/events");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 429);
  EXPECT_NE(body_json(refused)["error"].get<std::string>().find("too many open event streams"), std::string::npos);
  ::close(streams.back());
  streams.pop_back();
  // The server sees the close at its next write (a keep-alive, 300 ms here).
  bool reopened = false;
  for (int i = 0; i < 40 && !reopened; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const int fd = open_slow_reader(server_->port(), request);
    const std::string head = read_response_head(fd, std::chrono::seconds(5));
    reopened = head.rfind("HTTP/1.1 200", 0) == 0;
    if (reopened) streams.push_back(fd);
    else ::close(fd);
  }
  EXPECT_TRUE(reopened);
  for (int fd : streams) ::close(fd);
}

}  // namespace
}  // namespace setplay::server::testing
