#include "io/atomic_file.hpp"

#include <unistd.h>

#include <fmt/format.h>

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
  if (written) std::filesystem::rename(temp_path_, path_, error);
  if (!written || error) {
    std::filesystem::remove(temp_path_, error);
    throw UserError("cannot write " + path_.string() + (written ? ": rename failed" : ": write failed"));
  }
  committed_ = true;
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicOutputFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

}  // namespace etank::io
