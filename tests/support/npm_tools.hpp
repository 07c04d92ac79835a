#pragma once
// The npm packages that tests run with node as outside readers and checkers (MCAP, Foxglove,
// the Kubernetes schemas), installed into cache/npm by `scripts/setup npm`.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "find_program.hpp"
#include "fsnav/common/process.hpp"
#include "shipped_config.hpp"
#include "temp_dir.hpp"

namespace fsnav::testing {

inline std::filesystem::path npm_prefix() { return std::filesystem::path(FSNAV_SOURCE_DIR) / "cache" / "npm"; }

inline bool npm_packages_present(const std::vector<std::string>& packages) {
  for (const auto& package : packages)
    if (!std::filesystem::exists(npm_prefix() / "node_modules" / package / "package.json")) return false;
  return true;
}

// Empty when node and `packages` are there (running `scripts/setup npm` first when they are
// not); otherwise why not, for the test's skip message.
inline std::string npm_tools_problem(const std::vector<std::string>& packages) {
  if (find_program("node").empty()) return "node is not on PATH";
  if (npm_packages_present(packages)) return "";
  const TempDir tmp("npm-tools");
  fsnav::ProcessSpec spec;
  spec.program = find_program("bash");
  spec.args = {(std::filesystem::path(FSNAV_SOURCE_DIR) / "scripts" / "setup").string(), "npm"};
  spec.stdout_file = spec.stderr_file = tmp.file("npm.log");
  fsnav::Process install(spec);
  const auto status = install.wait(std::chrono::minutes(10));
  if (status == 0 && npm_packages_present(packages)) return "";
  return "scripts/setup npm failed (status " + std::to_string(status.value_or(-1)) + "):\n" + read_text(tmp.file("npm.log"));
}

}  // namespace fsnav::testing
