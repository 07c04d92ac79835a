// FileLock: an exclusive lock held for the object's life, what two shards making one cached
// set take in turn (tools/eval, ensure_set).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fsnav/common/file_lock.hpp"

namespace fsnav {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fsnav-file-lock-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  return dir;
}

// Whether another open of `path` could take the lock now, without waiting.
bool free_to_take(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return true;
  const bool taken = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return taken;
}

TEST(FileLock, IsHeldForTheObjectsLifeAndMovesWithIt) {
  const fs::path path = fresh_dir("life") / "nested" / "set.lock";
  {
    auto lock = FileLock::acquire(path);
    ASSERT_TRUE(lock) << lock.error();
    EXPECT_TRUE(fs::exists(path)) << "the file and its folders are made";
    EXPECT_FALSE(free_to_take(path)) << "held";
    FileLock moved = std::move(*lock);
    EXPECT_FALSE(free_to_take(path)) << "still held by the object it moved to";
  }
  EXPECT_TRUE(free_to_take(path)) << "dropped with the object";
  fs::remove_all(path.parent_path().parent_path());
}

TEST(FileLock, AFileThatCannotBeOpenedIsNamed) {
  const fs::path blocker = fresh_dir("named");
  fs::create_directories(blocker.parent_path());
  { std::ofstream(blocker.string()) << "a file, not a folder"; }
  auto lock = FileLock::acquire(blocker / "set.lock");
  ASSERT_FALSE(lock);
  EXPECT_NE(lock.error().find((blocker / "set.lock").string()), std::string::npos) << lock.error();
  fs::remove(blocker);
}

TEST(FileLock, TryingALockAnotherHoldsFailsAtOnceSayingSo) {
  const fs::path path = fresh_dir("try") / "domain.lock";
  {
    auto first = FileLock::try_acquire(path);
    ASSERT_TRUE(first) << first.error().message;
    EXPECT_FALSE(free_to_take(path));
    auto second = FileLock::try_acquire(path);  // another open file description: refused as another process would be
    ASSERT_FALSE(second);
    EXPECT_TRUE(second.error().held);
    EXPECT_NE(second.error().message.find(path.string()), std::string::npos) << second.error().message;
  }
  auto again = FileLock::try_acquire(path);
  EXPECT_TRUE(again) << "free once the holder is gone";
  fs::remove_all(path.parent_path());
}

TEST(FileLock, TryingAFileThatCannotBeOpenedIsNotHeld) {
  const fs::path blocker = fresh_dir("try-named");
  fs::create_directories(blocker.parent_path());
  { std::ofstream(blocker.string()) << "a file, not a folder"; }
  auto lock = FileLock::try_acquire(blocker / "domain.lock");
  ASSERT_FALSE(lock);
  EXPECT_FALSE(lock.error().held);
  EXPECT_NE(lock.error().message.find((blocker / "domain.lock").string()), std::string::npos) << lock.error().message;
  fs::remove(blocker);
}

TEST(FileLock, ItsContentsAreReplaced) {
  const fs::path path = fresh_dir("contents") / "domain.lock";
  auto lock = FileLock::try_acquire(path);
  ASSERT_TRUE(lock) << lock.error().message;
  ASSERT_TRUE(lock->write_contents("123456\n"));
  ASSERT_TRUE(lock->write_contents("42\n"));
  std::ifstream in(path);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "42\n");
  fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace fsnav
