#include "io/output_dir.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace etank::io {

namespace fs = std::filesystem;

bool directory_has_entries(const fs::path& path) {
  std::error_code error;
  if (!fs::is_directory(path, error)) return false;
  return fs::directory_iterator(path, error) != fs::directory_iterator();
}

StagedOutputDir::StagedOutputDir(fs::path destination, bool overwrite)
    : destination_(std::move(destination)), overwrite_(overwrite) {
  if (destination_.empty()) throw UserError("output directory: empty path");
  std::error_code error;
  if (fs::exists(destination_, error) && !fs::is_directory(destination_, error)) {
    throw UserError("output path " + destination_.string() + " exists and is not a directory");
  }
  if (directory_has_entries(destination_) && !overwrite_) {
    throw UserError("output directory " + destination_.string() +
                    " already holds results; choose another --out or pass --overwrite");
  }
  fs::path absolute = fs::absolute(destination_, error);
  if (error) absolute = destination_;
  const fs::path parent = absolute.lexically_normal().parent_path();
  fs::create_directories(parent, error);
  if (error) throw UserError("cannot create " + parent.string() + ": " + error.message());
  staging_ = parent / fmt::format(".{}.partial-{}", absolute.filename().string(), ::getpid());
  fs::remove_all(staging_, error);
  if (!fs::create_directory(staging_, error) || error) {
    throw UserError("cannot write into " + parent.string() + ": " +
                    (error ? error.message() : std::string("directory not created")));
  }
}

StagedOutputDir::~StagedOutputDir() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void swap_directory_into_place(const fs::path& staging, const fs::path& destination, std::string_view what) {
  std::error_code error;
  if (fs::exists(destination, error)) {
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, destination.c_str(), RENAME_EXCHANGE) != 0)
      throw UserError(fmt::format("{} {}: cannot swap the new one in: {}", what, destination.string(),
                                  std::strerror(errno)));
    sync_directory(destination.parent_path());
    fs::remove_all(staging, error);  // the old contents; a failure here leaves only a stale hidden directory
    return;
  }
  fs::rename(staging, destination, error);
  if (error) throw UserError(fmt::format("{} {}: cannot move the new one in: {}", what, destination.string(), error.message()));
  sync_directory(destination.parent_path());
}

void rotate_directory_into_place(const fs::path& staging, const fs::path& destination, const fs::path& previous,
                                 std::string_view what) {
  std::error_code error;
  if (!fs::exists(destination, error)) {
    swap_directory_into_place(staging, destination, what);
    return;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, destination.c_str(), RENAME_EXCHANGE) != 0)
    throw UserError(fmt::format("{} {}: cannot swap the new one in: {}", what, destination.string(),
                                std::strerror(errno)));
  sync_directory(destination.parent_path());
  // staging now holds the old contents: they become previous. A failure from here on keeps the new
  // destination; only the generation before it may be the older one.
  swap_directory_into_place(staging, previous, what);
}

void StagedOutputDir::commit() {
  if (directory_has_entries(destination_) && !overwrite_) {
    throw UserError("output directory " + destination_.string() + " was filled by someone else meanwhile");
  }
  sync_directory(staging_);
  swap_directory_into_place(staging_, destination_, "output directory");
  committed_ = true;
}

}  // namespace etank::io
