#include "io/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "io/error.hpp"

namespace etank::io {
namespace fs = std::filesystem;
namespace {

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// The file's four lines: pid, host, start time, command.
std::optional<LockOwner> parse_owner(const std::string& text) {
  std::istringstream lines(text);
  LockOwner owner;
  std::string pid;
  if (!std::getline(lines, pid) || !std::getline(lines, owner.host) || !std::getline(lines, owner.started_utc))
    return std::nullopt;
  std::getline(lines, owner.command);
  try {
    owner.pid = std::stol(pid);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return owner;
}

std::string read_descriptor(int fd) {
  std::string text;
  char chunk[512];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, chunk, sizeof chunk, at);
    if (n <= 0) break;
    text.append(chunk, static_cast<std::size_t>(n));
    at += n;
  }
  return text;
}

bool same_file(int fd, const fs::path& path) {
  struct stat opened {}, named {};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
         opened.st_ino == named.st_ino;
}

}  // namespace

std::string LockOwner::describe() const {
  return fmt::format("PID {} on {} ({}since {})", pid, host, command.empty() ? "" : command + ", ", started_utc);
}

std::optional<LockOwner> read_lock_owner(const fs::path& directory) {
  std::ifstream in(directory / kLockFile);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return parse_owner(text.str());
}

DirectoryLock::DirectoryLock(const fs::path& directory, const std::string& command) : path_(directory / kLockFile) {
  // A lock file removed by its owner between our open and our flock is not the lock any more: try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw UserError(fmt::format("cannot lock {}: {}", directory.string(), std::strerror(errno)));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const auto owner = parse_owner(read_descriptor(fd));
      ::close(fd);
      if (error != EWOULDBLOCK)
        throw UserError(fmt::format("cannot lock {}: {}", directory.string(), std::strerror(error)));
      throw UserError(fmt::format("{} is in use by {}: one writer at a time; wait for it to finish or stop it",
                                  directory.string(),
                                  owner ? owner->describe() : std::string("another etank process")));
    }
    if (!same_file(fd, path_)) {
      ::close(fd);
      continue;
    }
    fd_ = fd;
    break;
  }
  if (fd_ < 0) throw UserError(fmt::format("cannot lock {}: its lock file keeps changing", directory.string()));
  stale_owner_ = parse_owner(read_descriptor(fd_));
  const std::string record =
      fmt::format("{}\n{}\n{}\n{}\n", static_cast<long>(::getpid()), host_name(), utc_now(), command);
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, record.data(), record.size(), 0) != static_cast<ssize_t>(record.size())) {
    const int error = errno;
    ::unlink(path_.c_str());
    ::close(fd_);
    throw UserError(fmt::format("cannot write {}: {}", path_.string(), std::strerror(error)));
  }
}

DirectoryLock::~DirectoryLock() {
  ::unlink(path_.c_str());  // while still holding it: a waiting process then retries on a fresh file
  ::close(fd_);
}

std::string DirectoryLock::takeover_note() const {
  if (!stale_owner_) return "";
  return fmt::format("taking over the lock of {} left by {}, which is no longer running",
                     path_.parent_path().string(), stale_owner_->describe());
}

}  // namespace etank::io
