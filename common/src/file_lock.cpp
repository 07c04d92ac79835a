#include "fsnav/common/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace fsnav {

namespace {
// The lock file opened (created with its folder when missing): its descriptor, or -1 and why.
int open_lock_file(const std::filesystem::path& path, std::string& problem) {
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) problem = "cannot open the lock file " + path.string() + ": " + std::strerror(errno);
  return fd;
}

// flock(fd, operation), retried when a signal interrupts it.
int lock(int fd, int operation) {
  int status;
  do {
    status = ::flock(fd, operation);
  } while (status != 0 && errno == EINTR);
  return status;
}
}  // namespace

Expected<FileLock, std::string> FileLock::acquire(const std::filesystem::path& path) {
  std::string problem;
  const int fd = open_lock_file(path, problem);
  if (fd < 0) return unexpected(problem);
  if (lock(fd, LOCK_EX) != 0) {
    problem = "cannot lock " + path.string() + ": " + std::strerror(errno);
    ::close(fd);
    return unexpected(problem);
  }
  return FileLock(fd);
}

Expected<FileLock, FileLock::TryFailure> FileLock::try_acquire(const std::filesystem::path& path) {
  std::string problem;
  const int fd = open_lock_file(path, problem);
  if (fd < 0) return unexpected(TryFailure{false, problem});
  if (lock(fd, LOCK_EX | LOCK_NB) != 0) {
    const bool held = errno == EWOULDBLOCK;
    problem = (held ? "another process holds " : "cannot lock ") + path.string() + (held ? "" : std::string(": ") + std::strerror(errno));
    ::close(fd);
    return unexpected(TryFailure{held, problem});
  }
  return FileLock(fd);
}

bool FileLock::write_contents(const std::string& text) const {
  return ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
}

FileLock::FileLock(FileLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor drops the flock
}

}  // namespace fsnav
