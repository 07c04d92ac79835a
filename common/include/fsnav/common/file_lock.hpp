#pragma once
// An exclusive lock on a file, held for the object's life: processes that would write the same
// files (two shards making one cached set) take it in turn. The kernel drops the lock when the
// process dies, so a crash never leaves it taken.
#include <filesystem>
#include <string>

#include "fsnav/common/expected.hpp"

namespace fsnav {

class FileLock {
 public:
  // Waits until `path` (created, with its folder, when missing) is locked by this process; fails,
  // naming the file, only when it cannot be opened or locked at all.
  static Expected<FileLock, std::string> acquire(const std::filesystem::path& path);

  // Locks `path` (created as above) only if no other process holds it, without waiting.
  struct TryFailure {
    bool held;            // another process holds the lock (false: the file could not be opened)
    std::string message;  // names the file
  };
  static Expected<FileLock, TryFailure> try_acquire(const std::filesystem::path& path);

  // Replaces the locked file's contents (a holder's pid, for whoever finds the lock taken);
  // false when it could not be written.
  bool write_contents(const std::string& text) const;

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace fsnav
