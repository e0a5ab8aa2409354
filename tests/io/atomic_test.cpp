// Atomic writes (docs/io.md, "Files"): the new contents or the old, never a part, and nothing left behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"

namespace metree::io {
namespace {

namespace fs = std::filesystem;

class Atomic : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("metree-atomic-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directory(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(Atomic, FileIsWrittenAndReplaced) {
  write_file_atomically(dir_ / "a.txt", "one");
  write_file_atomically(dir_ / "a.txt", "two");
  EXPECT_EQ(read_file(dir_ / "a.txt"), "two");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.txt"});
}

TEST_F(Atomic, FailedFileWriteLeavesNothing) {
  EXPECT_THROW(write_file_atomically(dir_ / "missing" / "a.txt", "x"), Io_error);
  fs::create_directory(dir_ / "a.txt");  // renaming a file onto a directory fails after the temporary is written
  EXPECT_THROW(write_file_atomically(dir_ / "a.txt", "x"), Io_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"a.txt"});
  EXPECT_TRUE(fs::is_empty(dir_ / "a.txt"));
}

TEST_F(Atomic, DirectoryIsWrittenAndReplaced) {
  write_directory_atomically(dir_ / "out", {{"a", "1"}, {"b", "2"}});
  write_directory_atomically(dir_ / "out", {{"c", "3"}});
  EXPECT_EQ(entries(), std::vector<std::string>{"out"});
  EXPECT_FALSE(fs::exists(dir_ / "out" / "a"));
  EXPECT_EQ(read_file(dir_ / "out" / "c"), "3");
}

TEST_F(Atomic, FailedDirectoryWriteLeavesTheOldOneUntouched) {
  write_directory_atomically(dir_ / "out", {{"a", "1"}});
  // A name too long for the file system fails in the middle, after "b" was written.
  EXPECT_THROW(write_directory_atomically(dir_ / "out", {{"b", "2"}, {std::string(300, 'x'), "3"}}), Io_error);
  EXPECT_THROW(write_directory_atomically(dir_ / "out", {{"../escape", "2"}}), Internal_error);
  write_file_atomically(dir_ / "plain", "p");
  EXPECT_THROW(write_directory_atomically(dir_ / "plain", {{"a", "1"}}), Io_error);
  EXPECT_EQ(entries(), (std::vector<std::string>{"out", "plain"}));
  EXPECT_EQ(read_file(dir_ / "out" / "a"), "1");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "b"));
  EXPECT_THROW(read_file(dir_ / "nothing"), Io_error);
}

}  // namespace
}  // namespace metree::io
