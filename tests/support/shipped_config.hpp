#pragma once
// A test's own copy of the shipped config/, for tests that start services with it. The
// services write into their config folder (the proxy creates its admin token there), so a
// test must never hand them the source tree's config/ itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "config_copy.hpp"
#include "fsnav/common/loopback_port.hpp"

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

// A copy for a whole stack beside other stacks and tests: the camera at 320×240 (quick), the
// sim's cache under `work`, and the VLM proxy on a free loopback port of its own, set where the
// gate, the deliberator and fsnav-ctl --config-dir read it.
inline void tune_for_a_test_stack(const std::filesystem::path& config, const std::filesystem::path& work) {
  edit_config(config / "sim_bridge.yaml", "width: *640", "width: 320");
  edit_config(config / "sim_bridge.yaml", "height: *480", "height: 240");
  edit_config(config / "sim_bridge.yaml", "cache_dir: *[^ #\n]+", "cache_dir: " + (work / "cache").string());
  const std::string vlm_address = "127.0.0.1:" + std::to_string(fsnav::free_loopback_port());
  edit_config(config / "vlm_proxy.yaml", "listen: *[^ #\n]+", "listen: " + vlm_address);
  edit_config(config / "verification_gate.yaml", "proxy_address: *[^ #\n]+", "proxy_address: " + vlm_address);
  edit_config(config / "deliberator.yaml", "proxy_address: *[^ #\n]+", "proxy_address: " + vlm_address);
}

// The sim VLM's calls take their modelled time for real (`text_call_s` each), so a deliberation
// lasts long enough to be interrupted, and never fail, time out or come back malformed.
inline void model_calls_take_their_time(const std::filesystem::path& config, const std::string& text_call_s) {
  edit_config(config / "vlm_sim.yaml", "sleep: *false", "sleep: true");
  edit_config(config / "vlm_sim.yaml", "text_call_s: *[0-9.]+", "text_call_s: " + text_call_s);
  for (const char* rate : {"error_rate", "timeout_rate", "malformed_rate"})
    edit_config(config / "vlm_sim.yaml", std::string(rate) + ": *[0-9.]+", std::string(rate) + ": 0.0");
}

}  // namespace fsnav::testing
