#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "io/error.hpp"

namespace etank::io {
namespace {

std::filesystem::path temp_sibling(const std::filesystem::path& path) {
  // fmt instead of string concatenation: GCC 12 emits a false -Wrestrict on `"." + std::string`.
  return path.parent_path() / fmt::format(".{}.tmp-{}", path.filename().string(), ::getpid());
}

}  // namespace

void sync_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!synced) throw UserError(fmt::format("cannot write {}: fsync failed: {}", path.string(), std::strerror(error)));
}

void sync_directory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the entries are written; only their durability is not confirmed
  ::fsync(fd);         // EINVAL on file systems without directory sync: nothing more can be done
  ::close(fd);
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path path)
    : path_(std::move(path)), temp_path_(temp_sibling(path_)) {
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw UserError("cannot write " + path_.string() + ": the directory is missing or not writable");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
}

void AtomicOutputFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  std::error_code error;
  if (written) {
    try {
      sync_file(temp_path_);
    } catch (const UserError&) {
      std::filesystem::remove(temp_path_, error);
      throw;
    }
    std::filesystem::rename(temp_path_, path_, error);
  }
  if (!written || error) {
    std::filesystem::remove(temp_path_, error);
    throw UserError("cannot write " + path_.string() + (written ? ": rename failed" : ": write failed"));
  }
  committed_ = true;
  sync_directory(path_.parent_path());
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicOutputFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

}  // namespace etank::io
