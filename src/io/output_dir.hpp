#pragma once
// A results directory that appears complete or not at all. Everything is written into a hidden staging
// directory beside the destination; commit() renames it into place. An existing non-empty destination is
// refused unless overwrite is set (then it is replaced only at commit, so a failed run loses nothing).
#include <filesystem>
#include <string_view>

namespace etank::io {

class StagedOutputDir {
 public:
  // Throws UserError if the destination already holds files (and !overwrite) or the parent is not writable.
  StagedOutputDir(std::filesystem::path destination, bool overwrite);
  ~StagedOutputDir();  // removes the staging directory unless committed
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  const std::filesystem::path& staging() const { return staging_; }  // write files here
  const std::filesystem::path& destination() const { return destination_; }
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  bool overwrite_;
  bool committed_ = false;
};

// Puts the directory `staging` (already synced) at `destination` so that, at every instant, `destination` holds
// either its old contents or the new ones — never nothing: an existing destination is exchanged with staging in one
// rename (renameat2 RENAME_EXCHANGE) and the old contents, now at staging, removed afterwards; a missing one is
// renamed into. Syncs the parent directory. Throws UserError naming `what` and the destination on failure (then
// the destination is as it was).
void swap_directory_into_place(const std::filesystem::path& staging, const std::filesystem::path& destination,
                               std::string_view what);

// As swap_directory_into_place, and the old destination becomes `previous` (the older `previous` is removed):
// one generation is kept beside the new one, with the same guarantee at every instant (destination holds the
// old or the new contents, previous the older or the old ones). Without an old destination, previous is left
// as it is.
void rotate_directory_into_place(const std::filesystem::path& staging, const std::filesystem::path& destination,
                                 const std::filesystem::path& previous, std::string_view what);

// True when path exists, is a directory and holds at least one entry.
bool directory_has_entries(const std::filesystem::path& path);

}  // namespace etank::io
