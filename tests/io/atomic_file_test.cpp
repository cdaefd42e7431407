// Files and result directories appear whole or not at all, and failures name the path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"

namespace etank::io {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

int entries(const fs::path& directory) {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory)) ++count;
  return count;
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("etank_io_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(AtomicFileTest, WritesAndReplacesLeavingNoTemporary) {
  write_file_atomic(root_ / "a.txt", "first");
  write_file_atomic(root_ / "a.txt", "second, longer");
  EXPECT_EQ(read(root_ / "a.txt"), "second, longer");
  EXPECT_EQ(entries(root_), 1);
}

TEST_F(AtomicFileTest, AnUncommittedFileLeavesTheOldOneAsItWas) {
  write_file_atomic(root_ / "a.txt", "kept");
  {
    AtomicOutputFile file(root_ / "a.txt");
    file.stream() << "half a new file";
  }  // destroyed without commit, as when a write throws half-way
  EXPECT_EQ(read(root_ / "a.txt"), "kept");
  EXPECT_EQ(entries(root_), 1);
}

TEST_F(AtomicFileTest, AMissingDirectoryIsAUserErrorNamingThePath) {
  try {
    write_file_atomic(root_ / "missing" / "a.txt", "x");
    ADD_FAILURE() << "no error";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find((root_ / "missing" / "a.txt").string()), std::string::npos);
  }
}

TEST_F(AtomicFileTest, SyncingAMissingFileNamesIt) {
  EXPECT_THROW(sync_file(root_ / "none"), UserError);
  write_file_atomic(root_ / "a.txt", "x");
  EXPECT_NO_THROW(sync_file(root_ / "a.txt"));
  EXPECT_NO_THROW(sync_directory(root_ / "none"));  // durability unconfirmed is not an error
}

TEST_F(AtomicFileTest, StagedDirectoryAppearsOnlyAtCommit) {
  const fs::path destination = root_ / "results";
  {
    StagedOutputDir staged(destination, /*overwrite=*/false);
    write_file_atomic(staged.staging() / "summary.json", "{}");
    EXPECT_FALSE(fs::exists(destination));
  }  // not committed: nothing appears, nothing is left behind
  EXPECT_FALSE(fs::exists(destination));
  EXPECT_EQ(entries(root_), 0);
  StagedOutputDir staged(destination, /*overwrite=*/false);
  write_file_atomic(staged.staging() / "summary.json", "{}");
  staged.commit();
  EXPECT_EQ(read(destination / "summary.json"), "{}");
  EXPECT_EQ(entries(root_), 1);
  EXPECT_THROW(StagedOutputDir(destination, /*overwrite=*/false), UserError);  // full destination refused
}

TEST_F(AtomicFileTest, OverwritingReplacesTheOldResultsLeavingNothingElse) {
  const fs::path destination = root_ / "results";
  fs::create_directories(destination);
  write_file_atomic(destination / "old.txt", "old");
  StagedOutputDir staged(destination, /*overwrite=*/true);
  write_file_atomic(staged.staging() / "new.txt", "new");
  EXPECT_EQ(read(destination / "old.txt"), "old");  // until commit, the old results are there
  staged.commit();
  EXPECT_EQ(read(destination / "new.txt"), "new");
  EXPECT_FALSE(fs::exists(destination / "old.txt"));
  EXPECT_EQ(entries(root_), 1);
}

// A swap that cannot be made leaves the old directory whole: removing it first and then renaming (the
// window the exchange closes) would lose it. Staging on another file system makes the rename fail (EXDEV).
TEST_F(AtomicFileTest, AFailedSwapLeavesTheOldDirectoryWhole) {
  const fs::path other_file_system = "/dev/shm";
  if (!fs::is_directory(other_file_system)) GTEST_SKIP() << "no /dev/shm to stage on another file system";
  const fs::path destination = root_ / "results";
  fs::create_directories(destination);
  write_file_atomic(destination / "kept.txt", "kept");
  const fs::path staging = other_file_system / ("etank_io_swap_" + std::to_string(::getpid()));
  fs::create_directories(staging);
  write_file_atomic(staging / "new.txt", "new");
  EXPECT_THROW(swap_directory_into_place(staging, destination, "results"), UserError);
  EXPECT_EQ(read(destination / "kept.txt"), "kept");
  fs::remove_all(staging);
}

}  // namespace
}  // namespace etank::io
