// Symbolic links in the library folder (issue 23, item 2): the store never reads or
// writes outside the folder, whatever links it holds; a link to a file inside it works.
#include <sys/stat.h>
#include <unistd.h>

#include "library_store.hpp"
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

namespace fs = std::filesystem;

class LibraryLinks : public ServerTest {
 protected:
  void SetUp() override {
    ServerTest::SetUp();
    outside_ = make_temp_dir("setplay-outside-");
    secret_ = outside_ / "secret.setplay";
    write_file(secret_, "(setplay :name secret)");
    ::chmod(secret_.c_str(), 0600);
  }
  void TearDown() override {
    ServerTest::TearDown();
    std::error_code ignored;
    fs::remove_all(outside_, ignored);
  }
  fs::path outside_, secret_;
};

TEST_F(LibraryLinks, ALinkToAFileOutsideTheLibraryIsNotServedNorListed) {
  fs::create_symlink(secret_, library_ / "leak.setplay");
  auto res = client()->Get("/api/library/leak");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404) << res->body;
  EXPECT_EQ(res->body.find("secret"), std::string::npos);
  auto listed = client()->Get("/api/library");
  ASSERT_TRUE(listed);
  EXPECT_EQ(listed->body.find("leak"), std::string::npos) << listed->body;
}

TEST_F(LibraryLinks, APutWithTheLinksEtagDoesNotOverwriteTheTargetOutside) {
  fs::create_symlink(secret_, library_ / "leak.setplay");
  const std::string before = read_file(secret_);
  for (const std::string& if_match : {content_etag(before), std::string("*")}) {
    auto put = client()->Put("/api/library/leak", {{"If-Match", if_match}}, "(setplay :name overwritten)", "text/plain");
    ASSERT_TRUE(put);
    EXPECT_NE(put->status, 200) << put->body;
  }
  auto created = post_json("/api/library", {{"name", "leak"}, {"text", "(setplay :name overwritten)"}});
  ASSERT_TRUE(created);
  EXPECT_EQ(created->status, 409) << created->body;
  auto deleted = client()->Delete("/api/library/leak");
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 404);
  EXPECT_EQ(read_file(secret_), before);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(library_ / "leak.setplay")));
}

TEST_F(LibraryLinks, LinksOutThroughAFolderOrToAFolderAreHiddenToo) {
  fs::create_directory_symlink(outside_, library_ / "out");
  fs::create_symlink(fs::path("out") / "secret.setplay", library_ / "relative.setplay");
  fs::create_symlink(outside_, library_ / "folder.setplay");
  fs::create_symlink(library_ / "nowhere.setplay", library_ / "dangling.setplay");
  for (const char* name : {"relative", "folder", "dangling"}) {
    auto res = client()->Get(std::string("/api/library/") + name);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 404) << name;
  }
  auto listed = body_json(client()->Get("/api/library"));
  EXPECT_TRUE(listed["files"].empty()) << listed.dump();
  auto put = client()->Put("/api/library/relative", {{"If-Match", "*"}}, "x", "text/plain");
  ASSERT_TRUE(put);
  EXPECT_NE(put->status, 200);
  EXPECT_EQ(read_file(secret_), "(setplay :name secret)");
}

TEST_F(LibraryLinks, ScenariosAndStrategiesLinkedFromOutsideAreNotRead) {
  write_file(library_ / "corner.setplay", thesis_corner());
  write_file(outside_ / "scenario.json", R"j({"profile":"rcss2d"})j");
  write_file(outside_ / "team.strategy.json", "{}");
  fs::create_symlink(outside_ / "scenario.json", library_ / "corner.scenario.json");
  fs::create_symlink(outside_ / "team.strategy.json", library_ / "team.strategy.json");
  auto listed = body_json(client()->Get("/api/library"));
  ASSERT_EQ(listed["files"].size(), 1u) << listed.dump();
  EXPECT_EQ(listed["files"][0]["name"], "corner");
  EXPECT_TRUE(listed["files"][0]["scenarios"].empty()) << listed.dump();
  auto strategy = client()->Get("/api/library/team.strategy");
  ASSERT_TRUE(strategy);
  EXPECT_EQ(strategy->status, 404);
  auto preview = post_json("/api/preview", {{"text", thesis_corner()}, {"libraryScenario", "corner"}});
  ASSERT_TRUE(preview);
  EXPECT_EQ(preview->status, 404) << preview->body;
  auto put = client()->Put("/api/library/team.strategy", {{"If-Match", "*"}}, "{\"x\":1}", "text/plain");
  ASSERT_TRUE(put);
  EXPECT_NE(put->status, 200);
  EXPECT_EQ(read_file(outside_ / "team.strategy.json"), "{}");
}

TEST_F(LibraryLinks, ALinkToAnotherFileOfTheLibraryIsReadAndWrittenThroughAndStaysALink) {
  write_file(library_ / "corner.setplay", "(setplay :name a)");
  fs::create_symlink("corner.setplay", library_ / "alias.setplay");
  auto res = client()->Get("/api/library/alias");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_EQ(res->body, "(setplay :name a)");
  auto put = client()->Put("/api/library/alias", {{"If-Match", res->get_header_value("ETag")}}, "(setplay :name b)",
                           "text/plain");
  ASSERT_TRUE(put);
  EXPECT_EQ(put->status, 200) << put->body;
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "(setplay :name b)");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(library_ / "alias.setplay")));
}

// The check is made on the opened file, so a link swapped in after a listing changes nothing.
TEST_F(LibraryLinks, AFileReplacedByALinkAfterItWasReadIsNeitherServedNorWrittenThrough) {
  write_file(library_ / "corner.setplay", "(setplay :name a)");
  auto res = client()->Get("/api/library/corner");
  ASSERT_EQ(res->status, 200);
  const std::string etag = res->get_header_value("ETag");
  fs::remove(library_ / "corner.setplay");
  write_file(secret_, "(setplay :name a)");  // the same content: the ETag matches
  fs::create_symlink(secret_, library_ / "corner.setplay");
  auto again = client()->Get("/api/library/corner");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 404);
  auto put = client()->Put("/api/library/corner", {{"If-Match", etag}}, "(setplay :name b)", "text/plain");
  ASSERT_TRUE(put);
  EXPECT_NE(put->status, 200);
  EXPECT_EQ(read_file(secret_), "(setplay :name a)");
}

TEST(LibraryStoreLinks, AWriteNeverGoesThroughALinkSwappedInUnderTheStore) {
  auto library = make_temp_dir("setplay-links-");
  auto outside = make_temp_dir("setplay-links-out-");
  write_file(outside / "target.setplay", "outside");
  fs::create_symlink(outside / "target.setplay", library / "x.setplay");
  LibraryStore store(library);
  // The store's write of an entry that is a link, as a race would leave it.
  const WriteResult result = store.replace("x", "inside", "*");
  EXPECT_TRUE(!result || result->status != WriteStatus::written);
  EXPECT_EQ(read_file(outside / "target.setplay"), "outside");
  fs::remove_all(library);
  fs::remove_all(outside);
}

}  // namespace
}  // namespace setplay::server::testing
