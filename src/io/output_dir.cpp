#include "io/output_dir.hpp"

#include <unistd.h>

#include <fmt/format.h>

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

void StagedOutputDir::commit() {
  std::error_code error;
  if (fs::exists(destination_, error)) {
    if (directory_has_entries(destination_) && !overwrite_) {
      throw UserError("output directory " + destination_.string() + " was filled by someone else meanwhile");
    }
    fs::remove_all(destination_, error);
    if (error) throw UserError("cannot replace " + destination_.string() + ": " + error.message());
  }
  sync_directory(staging_);
  fs::rename(staging_, destination_, error);
  if (error) throw UserError("cannot move results into " + destination_.string() + ": " + error.message());
  committed_ = true;
  sync_directory(destination_.parent_path());
}

}  // namespace etank::io
