// A hostile text (issue 23): 40,000 steps that each go to a missing step, checked by
// /api/validate and by the library listing, in bounded memory; the memory bound itself.
#include <sys/resource.h>

#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "hostile_text.hpp"
#include "language_api.hpp"
#include "server_fixture.hpp"
#include "setplay/support/memory_budget.hpp"

namespace setplay::server::testing {
namespace {

using setplay::hostile::missing_next_steps;

// The bound the tests state: what one check of the 40,000 steps (5.7 MB of text) may
// allocate. The default bound (kCheckMemoryBytes) is larger; each test sets its own.
constexpr std::size_t kHostileBound = std::size_t{96} << 20;
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kSanitizerQuarantine = std::size_t{256} << 20;  // ASan's default quarantine_size_mb
#else
constexpr std::size_t kSanitizerQuarantine = 0;
#endif

// The process's peak resident memory (the server runs in this process), in bytes.
std::size_t peak_rss() {
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

class HostileInput : public ServerTest {
 protected:
  void TearDown() override {
    set_check_memory_limit(kCheckMemoryBytes);
    ServerTest::TearDown();
  }
};

TEST_F(HostileInput, ValidateOf40000MissingStepsAnswersTheFirst10000WithinItsBound) {
  set_check_memory_limit(kHostileBound);
  std::size_t previous_size = 0;
  for (const std::size_t steps : {20000u, 40000u}) {
    const std::string text = missing_next_steps(steps);
    ASSERT_LT(text.size(), std::size_t{8} << 20);  // under the body limit
    const std::size_t peak_before = peak_rss();
    auto res = post_json("/api/validate", {{"text", text}});
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body.substr(0, 400);
    const json body = json::parse(res->body);
    ASSERT_EQ(body["diagnostics"].size(), kMaxFindingsShown + 1);
    EXPECT_EQ(body["diagnostics"].back()["code"], "E198");
    EXPECT_GE(body["errors"].get<std::size_t>(), steps) << "every E214 is counted, shown or not";
    // The same answer's size at both sizes (the numbers have as many digits).
    if (previous_size != 0) {
      EXPECT_EQ(res->body.size(), previous_size);
    }
    previous_size = res->body.size();
    EXPECT_LT(res->body.size(), std::size_t{8} << 20);
    // The request's text, its JSON, the answer and the check within the bound (under
    // AddressSanitizer, plus the freed memory its quarantine holds back: 256 MiB).
    EXPECT_LT(peak_rss() - peak_before, kHostileBound + (std::size_t{64} << 20) + kSanitizerQuarantine);
  }
}

TEST_F(HostileInput, ValidateOverTheMemoryBoundIs413AndTheServerGoesOn) {
  set_check_memory_limit(std::size_t{1} << 20);
  auto res = post_json("/api/validate", {{"text", missing_next_steps(40000)}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
  EXPECT_EQ(body_json(res)["error"], "the text needs more than 1 MiB of memory to check; split it into smaller files");
  set_check_memory_limit(kCheckMemoryBytes);
  auto after = post_json("/api/validate", {{"text", thesis_corner()}});
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
  EXPECT_EQ(body_json(after)["errors"], 0);
}

TEST_F(HostileInput, TheListingChecksA40000StepFileWithinTheBound) {
  set_check_memory_limit(kHostileBound);
  write_file(library_ / "hostile.setplay", missing_next_steps(40000));
  write_file(library_ / "corner.setplay", thesis_corner());
  auto res = client()->Get("/api/library");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body.substr(0, 400);
  const json files = body_json(res)["files"];
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1]["name"], "hostile");
  EXPECT_EQ(files[1]["exports"]["fcportugal"], false);
  EXPECT_FALSE(files[1].contains("error")) << files[1].dump();
  EXPECT_EQ(files[0]["exports"]["fcportugal"], true);
}

TEST_F(HostileInput, AFileOverTheBoundIsAnEntryWithAnErrorNotAFailedListing) {
  set_check_memory_limit(std::size_t{1} << 20);
  write_file(library_ / "hostile.setplay", missing_next_steps(40001));  // its own ETag
  write_file(library_ / "small.setplay", "(setplay :name s :steps (seq))");
  auto res = client()->Get("/api/library");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body.substr(0, 400);
  const json files = body_json(res)["files"];
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0]["name"], "hostile");
  EXPECT_EQ(files[0]["error"], "checking the file needs more than 1 MiB of memory; it was not checked");
  EXPECT_EQ(files[0]["exports"]["fcportugal"], false);
  EXPECT_FALSE(files[1].contains("error")) << files[1].dump();
}

// A block the compiler may not leave out (a new and delete pair it sees whole it may drop).
std::size_t allocate(std::size_t bytes) {
  std::vector<char> block(bytes);
  asm volatile("" : : "g"(block.data()) : "memory");
  return block.size();
}

TEST(MemoryBudget, AnAllocationPastTheBoundThrowsAndFreedBlocksComeBack) {
  const support::MemoryBudget budget(std::size_t{4} << 20);
  auto three = std::make_unique<std::vector<char>>(std::size_t{3} << 20);
  asm volatile("" : : "g"(three->data()) : "memory");
  EXPECT_THROW(allocate(std::size_t{2} << 20), std::bad_alloc);
  three.reset();
  EXPECT_NO_THROW(allocate(std::size_t{3} << 20));
  EXPECT_GE(budget.peak(), std::int64_t{3} << 20);
}

TEST(MemoryBudget, CountsOnlyItsOwnThreadAndRestoresTheOuterOne) {
  const support::MemoryBudget outer(std::size_t{64} << 20);
  {
    const support::MemoryBudget inner(std::size_t{1} << 20);
    EXPECT_THROW(allocate(std::size_t{2} << 20), std::bad_alloc);
    std::size_t other_thread_allocated = 0;
    std::thread([&] { other_thread_allocated = allocate(std::size_t{8} << 20); }).join();
    EXPECT_EQ(other_thread_allocated, std::size_t{8} << 20);
  }
  EXPECT_NO_THROW(allocate(std::size_t{8} << 20));
}

}  // namespace
}  // namespace setplay::server::testing
