#pragma once
// A test's own copy of the shipped config/, for tests that start services with it. The
// services write into their config folder (the proxy creates its admin token there), so a
// test must never hand them the source tree's config/ itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "config_copy.hpp"

namespace fsnav::testing {

// Replaces the first match of `pattern` in a file of the copy; a pattern that no longer
// matches fails the test (it would otherwise run with other settings than it says).
inline void edit_config(const std::filesystem::path& file, const std::string& pattern,
                        const std::string& replacement) {
  ASSERT_TRUE(replace_first(file, pattern, replacement)) << file << ": pattern not found: " << pattern;
}

// Copies the shipped YAML files and cyclonedds.xml into `to` (not the proxy's admin token:
// the proxy makes a fresh one there), with the deliberator pointed at the shipped skills, which
// its relative skills_dir would not find from the copy.
inline void copy_shipped_config(const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  fs::create_directories(to);
  const fs::path source = fs::path(FSNAV_SOURCE_DIR) / "config";
  for (const auto& entry : fs::directory_iterator(source)) {
    const fs::path name = entry.path().filename();
    if (name.extension() == ".yaml" || name == "cyclonedds.xml") {
      fs::copy_file(entry.path(), to / name, fs::copy_options::overwrite_existing);
    }
  }
  edit_config(to / "deliberator.yaml", "skills_dir: *[^ #\n]+",
              "skills_dir: " + (fs::path(FSNAV_SOURCE_DIR) / "skills").string());
}

}  // namespace fsnav::testing
