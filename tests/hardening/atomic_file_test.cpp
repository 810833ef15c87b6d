// Whole results or none at the level of one file (master/io/atomic_file.cpp).
#include "master/io/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "master/import/temp_dir.hpp"
#include "tests/hardening/zip_writer.hpp"

namespace mowersim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<fs::path> listing(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  import::TempDir dir("hardening-atomic");
  const fs::path f = dir.path() / "sub" / "result.csv";
  io::write_file_atomically(f, "old\n");
  const std::string content(300'000, 'z');
  io::write_file_atomically(f, content);
  EXPECT_EQ(test::read_bytes(f), content);
  EXPECT_EQ(listing(f.parent_path()), std::vector<fs::path>{"result.csv"});
}

TEST(AtomicFile, FailedRenameKeepsThePreviousResultAndRemovesTheTemporary) {
  import::TempDir dir("hardening-atomic");
  // A folder where the result should go: rename(2) of a file over it fails (EISDIR).
  const fs::path f = dir.path() / "result.csv";
  fs::create_directory(f);
  test::write_bytes(f / "inside", "previous");
  try {
    io::write_file_atomically(f, "new");
    FAIL() << "wrote over a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot rename"));
    EXPECT_THAT(e.what(), HasSubstr(f.string()));
  }
  EXPECT_EQ(test::read_bytes(f / "inside"), "previous");
  EXPECT_EQ(listing(dir.path()), std::vector<fs::path>{"result.csv"});
}

TEST(AtomicFile, UnwritableFolderIsNamed) {
  import::TempDir dir("hardening-atomic");
  test::write_bytes(dir.path() / "file", "x");
  EXPECT_THAT(
      [&] { io::write_file_atomically(dir.path() / "file" / "result.csv", "x"); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr((dir.path() / "file").string())));
}

TEST(AtomicFile, TemporariesAreRecognizedAndResultsAreNot) {
  EXPECT_TRUE(io::is_atomic_temporary("out/.strong.csv.tmp.12345"));
  EXPECT_TRUE(io::is_atomic_temporary(".E.mtx.tmp.1"));
  EXPECT_FALSE(io::is_atomic_temporary("out/strong.csv"));
  EXPECT_FALSE(io::is_atomic_temporary("strong.csv.tmp.12"));  // not hidden: not ours
  EXPECT_FALSE(io::is_atomic_temporary(".strong.csv.tmp."));
  EXPECT_FALSE(io::is_atomic_temporary(".strong.csv.tmp.12a"));
}

}  // namespace
}  // namespace mowersim
