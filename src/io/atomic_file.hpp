#pragma once
// Files appear whole or not at all: content goes to a sibling temporary file that is renamed over the
// destination on commit (rename is atomic on POSIX file systems), so a crash or kill leaves either the old
// file or the new one, never half of one. The temporary file is fsync'ed before the rename and the
// directory after it, so that a power loss does not leave a renamed but empty file either.
//
// A failure keeps its cause: the file is written through its descriptor, so the errno of the write, fsync,
// close or rename that failed ("No space left on device", "Disk quota exceeded", "Input/output error") is in
// the error, which std::ofstream would lose.
#include <filesystem>
#include <memory>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "io/error.hpp"

namespace etank::io {

// A file that could not be written: what() is "cannot write PATH: CAUSE"; path() and cause() for callers that
// name the file their own way (a checkpoint names its directory).
class WriteError : public UserError {
 public:
  WriteError(std::filesystem::path path, std::string cause);
  WriteError(std::filesystem::path path, std::string cause, const std::string& message);  // what() = message
  const std::filesystem::path& path() const { return path_; }
  const std::string& cause() const { return cause_; }

 private:
  std::filesystem::path path_;
  std::string cause_;
};

// Writes content to path atomically; throws WriteError naming the path and the cause on any I/O failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// fsync of a written file (throws WriteError naming it on failure) and of a directory whose entries changed
// (file systems that cannot sync directories are tolerated).
void sync_file(const std::filesystem::path& path);
void sync_directory(const std::filesystem::path& directory);

// An output stream buffer over a file descriptor that remembers the errno of its first failed write. Once a
// write failed it accepts nothing more (the stream goes bad), so per-step writers never throw: their owner
// asks failed() at a point where stopping is safe.
class DescriptorBuffer final : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd);
  int error() const { return error_; }  // errno of the first failure, 0 while none
  bool flush_pending();                 // false once a write failed

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* data, std::streamsize size) override;
  int sync() override { return flush_pending() ? 0 : -1; }

 private:
  bool write_all(const char* data, std::size_t size);
  int fd_;
  int error_ = 0;
  std::vector<char> pending_;  // the put area
};

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path path);  // throws WriteError if the temp file can't open
  ~AtomicOutputFile();                                    // discards the temp file unless committed
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::filesystem::path& path() const { return path_; }
  // True once a write failed (e.g. the disk is full): what commit() would throw, without committing.
  bool failed() { return !buffer_->flush_pending(); }
  // Throws the WriteError commit() would throw if a write has failed; a safe point's check.
  void throw_if_failed();
  void commit();  // flush, fsync, close, rename, fsync the directory; throws WriteError on failure

 private:
  void discard();
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  int fd_ = -1;
  std::unique_ptr<DescriptorBuffer> buffer_;
  std::ostream out_;
  bool committed_ = false;
};

}  // namespace etank::io
