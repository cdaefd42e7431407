#pragma once
// Files appear whole or not at all: content goes to a sibling temporary file that is renamed over the
// destination on commit (rename is atomic on POSIX file systems), so a crash or kill leaves either the old
// file or the new one, never half of one. The temporary file is fsync'ed before the rename and the
// directory after it, so that a power loss does not leave a renamed but empty file either.
#include <filesystem>
#include <fstream>
#include <string_view>

namespace etank::io {

// Writes content to path atomically; throws UserError naming the path on any I/O failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// fsync of a written file (throws UserError naming it on failure) and of a directory whose entries changed
// (file systems that cannot sync directories are tolerated).
void sync_file(const std::filesystem::path& path);
void sync_directory(const std::filesystem::path& directory);

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path path);  // throws UserError if the temp file can't open
  ~AtomicOutputFile();                                    // discards the temp file unless committed
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, close, fsync, rename, fsync the directory; throws UserError on failure

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace etank::io
