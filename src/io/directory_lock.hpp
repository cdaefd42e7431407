#pragma once
// One writer per directory: a training run, a study. The lock is a file in the directory (kLockFile) holding the
// owner's PID, host, start time and command, locked with flock(2) while the owner lives. The kernel (and an NFS
// server, whose clients map flock to POSIX locks) releases the lock when the owner dies, however it dies, so a
// lock file whose lock is free was left by a process that is gone: it is taken over, and the caller is told
// whose it was. A clean release removes the file.
#include <filesystem>
#include <optional>
#include <string>

namespace etank::io {

inline constexpr const char* kLockFile = ".etank.lock";

struct LockOwner {
  long pid = 0;
  std::string host, started_utc, command;
  std::string describe() const;  // "PID 1234 on node-3 (etank train --resume runs/x, since 2026-12-18T10:00:00Z)"
};

class DirectoryLock {
 public:
  // Takes the lock of `directory` (which must exist) for `command`. Throws UserError naming the owner when
  // another live process holds it. When the file was left by a process that died, stale_owner() names it.
  DirectoryLock(const std::filesystem::path& directory, const std::string& command);
  ~DirectoryLock();  // removes the lock file and releases the lock
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  const std::optional<LockOwner>& stale_owner() const { return stale_owner_; }
  // "taking over the lock of RUN left by PID 1234 on node-3 (...), which is no longer running" or empty.
  std::string takeover_note() const;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::optional<LockOwner> stale_owner_;
};

// The owner recorded in directory's lock file, if one is there (held or stale).
std::optional<LockOwner> read_lock_owner(const std::filesystem::path& directory);

}  // namespace etank::io
