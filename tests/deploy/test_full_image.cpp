// deploy/Dockerfile built from source (label deploy-full, not in scripts/test's default run:
// about 20 minutes of compiling on 2 cores, more with a cold cache). The image must hold the
// six services and the tools, each able to start: every binary prints its usage from inside
// the runtime stage, so no shared library the runtime tree needs was left out.
#include <gtest/gtest.h>

#include "fsnav/common/service.hpp"
#include "podman_host.hpp"

namespace fsnav_deploy {
namespace {

const std::string kImage = "fsnav:full-ctest";

TEST(FullImage, TheDockerfileBuildsFromSourceAndEveryBinaryStartsInIt) {
  const fs::path work = fs::temp_directory_path() / ("fsnav_deploy_full_" + std::to_string(::getpid()));
  PodmanHost host(fs::path(FSNAV_SOURCE_DIR) / "cache" / "deploy", work);
  const std::string unavailable = host.unavailable_reason();
  if (!unavailable.empty()) GTEST_SKIP() << unavailable;

  const CommandResult build = host.build_image_from_source("full-ctest");
  ASSERT_TRUE(build.ok()) << "deploy/Dockerfile did not build:\n" << build.output;

  std::vector<std::string> binaries = fsnav::kServiceNames;
  for (const char* tool : {"fsnav-eval", "fsnav-ctl", "fsnav-spy", "fsnav-launch", "fsnav-map"}) binaries.push_back(tool);
  for (const auto& binary : binaries) {
    const CommandResult help = host.podman({"run", "--rm", "--network", "host", kImage, binary, "--help"});
    // A missing library would stop the loader first (exit 127, no usage).
    EXPECT_TRUE(help.ok()) << binary << " does not start in the image:\n" << help.output;
    EXPECT_NE(help.output.find("usage"), std::string::npos) << binary << ":\n" << help.output;
  }
  const CommandResult spy = host.podman({"run", "--rm", "--network", "host", kImage, "fsnav-spy", "--domain", "168",
                                         "list", "--json", "--wait", "1"});
  EXPECT_TRUE(spy.ok()) << spy.output;
  host.podman({"rmi", kImage});
  if (!HasFailure()) fs::remove_all(work);
}

}  // namespace
}  // namespace fsnav_deploy
