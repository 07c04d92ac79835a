// deploy/docker-compose.yml is valid (docker-compose config, no engine needed) and runs
// every fsnav process with a restart policy, a healthcheck and the DDS config mounted.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <filesystem>

#include "fsnav/common/process.hpp"
#include "fsnav/common/service.hpp"

namespace {

using namespace std::chrono_literals;

YAML::Node resolved_compose() {
  const std::string out = std::filesystem::temp_directory_path() / ("compose_" + std::to_string(::getpid()) + ".yml");
  fsnav::ProcessSpec spec;
  spec.program = "/usr/bin/docker-compose";
  spec.args = {"-f", std::string(FSNAV_SOURCE_DIR) + "/deploy/docker-compose.yml", "config"};
  spec.env = {{"FSNAV_DOMAIN", "7"}, {"FSNAV_VLM_BACKEND", "openai"}};
  spec.stdout_file = out;
  fsnav::Process compose(spec);
  const auto status = compose.wait(60000ms);
  EXPECT_EQ(status.value_or(-1), 0) << "docker-compose config rejected the file";
  YAML::Node node = YAML::LoadFile(out);
  std::filesystem::remove(out);
  return node;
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
    EXPECT_NE(YAML::Dump(service["command"]).find("'7'"), std::string::npos) << name << ": domain not substituted";
  }
  EXPECT_NE(YAML::Dump(compose["services"]["vlm_proxy"]["command"]).find("openai"), std::string::npos)
      << "the backend is chosen by FSNAV_VLM_BACKEND";
}

}  // namespace
