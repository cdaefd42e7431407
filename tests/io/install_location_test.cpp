// io/install_location: the data directory of an installed etank is found from the binary that asks, so it
// must name the directory beside that binary, and nothing when it is not there (a build tree).
#include "io/install_location.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace etank::io {
namespace {

TEST(InstallLocation, FindsADirectoryRelativeToTheSharedLibraryThatHoldsTheAddress) {
  // The address of a function of libetank_io: the directory found is the library's own (relative ".").
  const auto found = data_directory_near_module(reinterpret_cast<const void*>(&data_directory_near_program), ".");
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(std::filesystem::exists(*found / "libetank_io.so")) << found->string();
  const auto parent = data_directory_near_module(reinterpret_cast<const void*>(&data_directory_near_program), "..");
  ASSERT_TRUE(parent.has_value());
  EXPECT_EQ(*parent, found->parent_path());
}

TEST(InstallLocation, FindsADirectoryRelativeToTheRunningProgram) {
  const auto found = data_directory_near_program(".");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, std::filesystem::canonical("/proc/self/exe").parent_path());
}

TEST(InstallLocation, NothingWhenTheDirectoryDoesNotExist) {
  EXPECT_FALSE(data_directory_near_program("../share/etank-no-such-directory").has_value());
  EXPECT_FALSE(data_directory_near_module(reinterpret_cast<const void*>(&data_directory_near_program),
                                          "no-such-directory")
                   .has_value());
  // A regular file is not a data directory.
  EXPECT_FALSE(data_directory_near_module(reinterpret_cast<const void*>(&data_directory_near_program),
                                          "libetank_io.so")
                   .has_value());
}

}  // namespace
}  // namespace etank::io
