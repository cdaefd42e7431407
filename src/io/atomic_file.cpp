#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace etank::io {
namespace {

constexpr std::size_t kPendingBytes = 64 * 1024;

std::filesystem::path temp_sibling(const std::filesystem::path& path) {
  // fmt instead of string concatenation: GCC 12 emits a false -Wrestrict on `"." + std::string`.
  return path.parent_path() / fmt::format(".{}.tmp-{}", path.filename().string(), ::getpid());
}

}  // namespace

WriteError::WriteError(std::filesystem::path path, std::string cause)
    : WriteError(path, cause, fmt::format("cannot write {}: {}", path.string(), cause)) {}

WriteError::WriteError(std::filesystem::path path, std::string cause, const std::string& message)
    : UserError(message), path_(std::move(path)), cause_(std::move(cause)) {}

void sync_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!synced) throw WriteError(path, fmt::format("fsync failed: {}", std::strerror(error)));
}

void sync_directory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the entries are written; only their durability is not confirmed
  ::fsync(fd);         // EINVAL on file systems without directory sync: nothing more can be done
  ::close(fd);
}

DescriptorBuffer::DescriptorBuffer(int fd) : fd_(fd), pending_(kPendingBytes) {
  setp(pending_.data(), pending_.data() + pending_.size());
}

bool DescriptorBuffer::write_all(const char* data, std::size_t size) {
  while (size > 0 && error_ == 0) {
    const ssize_t written = ::write(fd_, data, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      error_ = written < 0 ? errno : EIO;
      break;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return error_ == 0;
}

bool DescriptorBuffer::flush_pending() {
  if (error_ == 0) write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(pending_.data(), pending_.data() + pending_.size());  // after a failure the bytes are dropped
  return error_ == 0;
}

DescriptorBuffer::int_type DescriptorBuffer::overflow(int_type c) {
  if (!flush_pending()) return traits_type::eof();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  *pptr() = traits_type::to_char_type(c);
  pbump(1);
  return c;
}

std::streamsize DescriptorBuffer::xsputn(const char* data, std::streamsize size) {
  if (error_ != 0) return 0;
  if (static_cast<std::size_t>(size) < pending_.size()) return std::streambuf::xsputn(data, size);
  // A large block (a checkpoint's tensors) goes straight out instead of through the buffer.
  if (!flush_pending() || !write_all(data, static_cast<std::size_t>(size))) return 0;
  return size;
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path path)
    : path_(std::move(path)), temp_path_(temp_sibling(path_)), out_(nullptr) {
  fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int error = errno;
    throw WriteError(path_, error == ENOENT ? std::string("the directory is missing") : std::strerror(error));
  }
  buffer_ = std::make_unique<DescriptorBuffer>(fd_);
  out_.rdbuf(buffer_.get());
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) discard();
}

void AtomicOutputFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);  // a failed write's partial file frees its space at once
}

void AtomicOutputFile::throw_if_failed() {
  if (failed()) {
    const int error = buffer_->error();
    discard();
    throw WriteError(path_, std::strerror(error));
  }
}

void AtomicOutputFile::commit() {
  throw_if_failed();
  // fsync and close report what the write could not (delayed allocation, quotas, NFS).
  const auto fail = [this](const char* step) {
    const int error = errno;
    discard();
    throw WriteError(path_, fmt::format("{}{}", step, std::strerror(error)));
  };
  if (::fsync(fd_) != 0) fail("fsync failed: ");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("");
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0) fail("rename failed: ");
  committed_ = true;
  sync_directory(path_.parent_path());
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicOutputFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

}  // namespace etank::io
