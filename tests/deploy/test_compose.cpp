// deploy/docker-compose.yml is valid (docker-compose config, no engine needed) and runs
// every fsnav process with a restart policy, a healthcheck and the DDS config mounted.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "fsnav/common/process.hpp"
#include "fsnav/common/service.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace std::chrono_literals;

YAML::Node resolved_compose() {
  const fsnav::testing::TempDir tmp("compose");
  const std::string out = tmp.file("resolved.yml");
  fsnav::ProcessSpec spec;
  spec.program = "/usr/bin/docker-compose";
  spec.args = {"-f", std::string(FSNAV_SOURCE_DIR) + "/deploy/docker-compose.yml", "config"};
  spec.env = {{"FSNAV_DOMAIN", "7"}, {"FSNAV_VLM_BACKEND", "openai"}};
  spec.stdout_file = out;
  fsnav::Process compose(spec);
  const auto status = compose.wait(60000ms);
  EXPECT_EQ(status.value_or(-1), 0) << "docker-compose config rejected the file";
  return YAML::LoadFile(out);
}

// The argument that follows `flag` in a service's command list, or "" when absent.
std::string argument_after(const YAML::Node& command, const std::string& flag) {
  for (size_t i = 0; i + 1 < command.size(); ++i) {
    if (command[i].as<std::string>() == flag) return command[i + 1].as<std::string>();
  }
  return "";
}

TEST(Compose, EveryServiceHasRestartHealthcheckAndDdsConfig) {
  const YAML::Node compose = resolved_compose();
  ASSERT_TRUE(compose["services"]);
  for (const auto& name : fsnav::kServiceNames) {
    const YAML::Node service = compose["services"][name];
    ASSERT_TRUE(service) << name;
    EXPECT_EQ(service["restart"].as<std::string>(), "unless-stopped") << name;
    ASSERT_TRUE(service["healthcheck"]) << name;
    EXPECT_NE(YAML::Dump(service["healthcheck"]["test"]).find(name), std::string::npos) << name;
    EXPECT_NE(YAML::Dump(service["volumes"]).find("cyclonedds.xml"), std::string::npos) << name;
    EXPECT_EQ(argument_after(service["command"], "--domain"), "7") << name << ": domain not substituted";
  }
  EXPECT_EQ(argument_after(compose["services"]["vlm_proxy"]["command"], "--backend"), "openai")
      << "the backend is chosen by FSNAV_VLM_BACKEND";
}

}  // namespace
