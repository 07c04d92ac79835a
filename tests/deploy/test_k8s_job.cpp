// deploy/k8s/eval-job.yaml, the Kubernetes Indexed Job of a sharded evaluation (label deploy).
// Offline, no cluster: the Kubernetes API's own schema (npm kubernetes-models' validate(),
// installed into cache/npm by scripts/setup npm, run by tests/deploy/k8s/check_job.mjs) accepts
// the file, and refuses copies with a schema error, naming the field; skipped, saying why, only
// when npm cannot install the checker.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "fsnav/common/process.hpp"
#include "../support/config_copy.hpp"
#include "../support/temp_dir.hpp"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using fsnav::testing::read_text;
using fsnav::testing::TempDir;

const fs::path kSource = FSNAV_SOURCE_DIR;
const fs::path kManifest = kSource / "deploy" / "k8s" / "eval-job.yaml";
const fs::path kNpmPrefix = kSource / "cache" / "npm";
const fs::path kChecker = kSource / "tests" / "deploy" / "k8s" / "check_job.mjs";

// `name` on PATH (node, bash), or "" when it is not there.
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

bool checker_packages_present() {
  for (const char* package : {"kubernetes-models", "yaml"})
    if (!fs::exists(kNpmPrefix / "node_modules" / package / "package.json")) return false;
  return true;
}

// Empty when the npm packages are there (installing them first if needed); otherwise why not.
std::string checker_problem() {
  if (on_path("node").empty()) return "node is not on PATH";
  if (checker_packages_present()) return "";
  const TempDir tmp("k8s-npm");
  fsnav::ProcessSpec spec;
  spec.program = on_path("bash");
  spec.args = {(kSource / "scripts" / "setup").string(), "npm"};
  spec.stdout_file = spec.stderr_file = tmp.file("npm.log");
  fsnav::Process install(spec);
  const auto status = install.wait(600000ms);
  if (status == 0 && checker_packages_present()) return "";
  return "scripts/setup npm failed (status " + std::to_string(status.value_or(-1)) + "):\n" + read_text(tmp.file("npm.log"));
}

struct Checked {
  int status = -1;
  std::string out;  // stdout and stderr
};

Checked check_manifest(const fs::path& manifest, const TempDir& tmp) {
  fsnav::ProcessSpec spec;
  spec.program = on_path("node");
  spec.args = {kChecker.string(), kNpmPrefix.string(), manifest.string()};
  spec.stdout_file = spec.stderr_file = tmp.file("check.log");
  fsnav::Process check(spec);
  Checked result;
  result.status = check.wait(60000ms).value_or(-1);
  result.out = read_text(tmp.file("check.log"));
  return result;
}

class K8sSchema : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { problem_ = new std::string(checker_problem()); }
  static void TearDownTestSuite() { delete problem_; }
  void SetUp() override {
    if (!problem_->empty()) GTEST_SKIP() << "npm could not install the Kubernetes schema checker: " << *problem_;
  }
  static std::string* problem_;
};
std::string* K8sSchema::problem_ = nullptr;

TEST_F(K8sSchema, TheJobValidatesAgainstTheKubernetesApiSchema) {
  const TempDir tmp;
  const Checked checked = check_manifest(kManifest, tmp);
  EXPECT_EQ(checked.status, 0) << checked.out;
  EXPECT_NE(checked.out.find("valid: Job fsnav-eval"), std::string::npos) << checked.out;
}

// The checker can fail: a copy with one schema error is refused, the message naming the field.
TEST_F(K8sSchema, ACopyWithASchemaErrorIsRefusedNamingTheField) {
  struct Broken {
    std::string pattern, replacement, expected;
  };
  const std::vector<Broken> cases{
      {R"(completions: \d+)", R"(completions: "eight")", "spec.completions: must be integer"},
      {R"(memory: 8Gi)", R"(memory: "8 GB")", "spec.template.spec.containers[0].resources.limits.memory"},
      {R"(restartPolicy: \w+)", R"(restartPolicy: Sometimes)",
       "spec.template.spec.restartPolicy: must be equal to one of the allowed values"},
  };
  for (const auto& broken : cases) {
    SCOPED_TRACE(broken.replacement);
    const TempDir tmp("k8s-broken");
    const fs::path copy = tmp.file("eval-job.yaml");
    fs::copy_file(kManifest, copy);
    ASSERT_TRUE(fsnav::testing::replace_first(copy, broken.pattern, broken.replacement))
        << "the manifest no longer has " << broken.pattern;
    const Checked checked = check_manifest(copy, tmp);
    EXPECT_EQ(checked.status, 1) << checked.out;
    EXPECT_NE(checked.out.find(broken.expected), std::string::npos) << checked.out;
  }
}

}  // namespace
