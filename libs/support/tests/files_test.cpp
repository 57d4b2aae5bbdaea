// The bounded whole-file read and the folder sync (files.hpp).
#include "setplay/support/files.hpp"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

namespace setplay::support {
namespace {
namespace fs = std::filesystem;

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("setplay-support-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Files, AFileIsReadWholeWithinItsBound) {
  std::ofstream(dir_ / "a.txt") << "twelve bytes";
  auto text = read_file(dir_ / "a.txt", 12);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_EQ(*text, "twelve bytes");
  auto over = read_file(dir_ / "a.txt", 11);
  ASSERT_FALSE(over);
  EXPECT_EQ(over.error().message, (dir_ / "a.txt").string() + ": 12 bytes, more than the 11 read");
  EXPECT_EQ(over.error().where, (dir_ / "a.txt").string());
  std::ofstream(dir_ / "empty.txt") << "";
  EXPECT_EQ(*read_file(dir_ / "empty.txt", 0), "");
}

TEST_F(Files, WhatIsNoReadableFileIsSaid) {
  auto missing = read_file(dir_ / "none.txt", 100);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, (dir_ / "none.txt").string() + ": cannot read: No such file or directory");
  auto folder = read_file(dir_, 100);
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().message, dir_.string() + ": not a file");
  EXPECT_TRUE(sync_folder(dir_));
  EXPECT_FALSE(sync_folder(dir_ / "none"));
}

}  // namespace
}  // namespace setplay::support
