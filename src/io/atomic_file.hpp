#pragma once
// Files appear whole or not at all: content goes to a sibling temporary file that is renamed over the
// destination on commit (rename is atomic on POSIX file systems), so a crash or kill leaves either the old
// file or the new one, never half of one.
#include <filesystem>
#include <fstream>
#include <string_view>

namespace etank::io {

// Writes content to path atomically; throws UserError naming the path on any I/O failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path path);  // throws UserError if the temp file can't open
  ~AtomicOutputFile();                                    // discards the temp file unless committed
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, fsync-free close and rename; throws UserError on failure

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace etank::io
