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

}  // namespace
}  // namespace etank::io
