#pragma once
// A fresh folder under the system temp dir for one test (configs, logs, outputs),
// removed with the object. The pid in its name keeps parallel test processes apart.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fsnav::testing {

class TempDir {
 public:
  // Named after the running test.
  TempDir() : TempDir(current_test_name()) {}
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() / ("fsnav-" + tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  static std::string current_test_name() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "_" + info->name() : "test";
  }
  std::filesystem::path path_;
};

// Writes `text` to `path`, creating its folder.
inline void write_text(const std::string& path, const std::string& text) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace fsnav::testing
