// deploy/k8s/eval-job.yaml, the Kubernetes Indexed Job of a sharded evaluation (label deploy;
// DDS domains 160-168). Offline, no cluster:
// - the Kubernetes API's own schema (npm kubernetes-models' validate(), installed into
//   cache/npm by scripts/setup npm, run by tests/deploy/k8s/check_job.mjs) accepts the file,
//   and refuses copies with a schema error, naming the field; skipped, saying why, only when
//   npm cannot install the checker;
// - the pod's command, expanded by /bin/sh for each JOB_COMPLETION_INDEX 0..completions-1 as
//   the pod's shell would (fsnav-eval on PATH is a stub that records its arguments), gives
//   `--shard i/N` with N == completions and an output folder of its own on the results volume;
// - those commands, run by the real fsnav-eval against the eval tests' fake stack (one stack
//   and domain per shard, as in a pod) on a small episode set, cover every episode exactly
//   once, and `fsnav-eval merge` of their results gives the unsharded run record for record
//   (wall_s aside).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include "fsnav/common/process.hpp"
#include "fsnav/eval/results_file.hpp"
#include "support/config_copy.hpp"
#include "support/npm_tools.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using fsnav::testing::read_text;
using fsnav::testing::TempDir;
using fsnav::testing::write_text;

const fs::path kSource = FSNAV_SOURCE_DIR;
const fs::path kManifest = kSource / "deploy" / "k8s" / "eval-job.yaml";
const fs::path kNpmPrefix = fsnav::testing::npm_prefix();
const fs::path kChecker = kSource / "tests" / "deploy" / "k8s" / "check_job.mjs";
const std::string kBin = FSNAV_BIN_DIR;
const std::string kConfig = (kSource / "config").string();
const std::string kDdsUri = "file://" + kConfig + "/cyclonedds.xml";
constexpr int kWholeDomain = 160;   // the unsharded run
constexpr int kFirstShardDomain = 161;  // shard i on 161 + i
constexpr int kLastDomain = 168;

// ---- the Kubernetes schema, through node -------------------------------------------------

struct Checked {
  int status = -1;
  std::string out;  // stdout and stderr
};

Checked check_manifest(const fs::path& manifest, const TempDir& tmp) {
  fsnav::ProcessSpec spec;
  spec.program = fsnav::testing::find_program("node");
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
  static void SetUpTestSuite() { problem_ = new std::string(fsnav::testing::npm_tools_problem({"kubernetes-models", "yaml"})); }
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

// ---- the shards, from the manifest ---------------------------------------------------------

struct JobShape {
  int completions = 0;
  int parallelism = 0;
  std::string completion_mode;
  std::string restart_policy;
  std::vector<std::string> command;  // container command + args, as the pod execs it
  std::string results_mount;         // mountPath of the volume the results go to
};

JobShape read_job() {
  const YAML::Node job = YAML::LoadFile(kManifest.string());
  const YAML::Node spec = job["spec"];
  JobShape shape;
  shape.completions = spec["completions"].as<int>();
  shape.parallelism = spec["parallelism"].as<int>();
  shape.completion_mode = spec["completionMode"].as<std::string>("NonIndexed");
  const YAML::Node pod = spec["template"]["spec"];
  shape.restart_policy = pod["restartPolicy"].as<std::string>("Always");
  EXPECT_EQ(pod["containers"].size(), 1u) << "one container per pod";
  const YAML::Node container = pod["containers"][0];
  for (const auto& part : container["command"]) shape.command.push_back(part.as<std::string>());
  for (const auto& part : container["args"]) shape.command.push_back(part.as<std::string>());
  const std::string claim = pod["volumes"][0]["name"].as<std::string>();
  for (const auto& mount : container["volumeMounts"])
    if (mount["name"].as<std::string>() == claim) shape.results_mount = mount["mountPath"].as<std::string>();
  return shape;
}

// The arguments fsnav-eval gets in pod `index`: the container's command run by the shell with
// JOB_COMPLETION_INDEX set, as Kubernetes sets it in an Indexed Job's pods, and a stub
// fsnav-eval first on PATH that writes its arguments, NUL-separated, to stdout.
std::vector<std::string> pod_arguments(const JobShape& job, int index, const TempDir& tmp) {
  const fs::path stub_dir = tmp.path() / "stub-bin";
  if (!fs::exists(stub_dir / "fsnav-eval")) {
    write_text((stub_dir / "fsnav-eval").string(), "#!/bin/sh\nprintf '%s\\0' \"$@\"\n");
    ::chmod((stub_dir / "fsnav-eval").c_str(), 0755);
  }
  EXPECT_FALSE(job.command.empty());
  if (job.command.empty()) return {};
  fsnav::ProcessSpec spec;
  spec.program = job.command[0].find('/') == std::string::npos ? fsnav::testing::find_program(job.command[0]) : job.command[0];
  spec.args.assign(job.command.begin() + 1, job.command.end());
  const char* path = std::getenv("PATH");
  spec.env = {{"JOB_COMPLETION_INDEX", std::to_string(index)}, {"PATH", stub_dir.string() + ":" + (path ? path : "")}};
  const std::string out = tmp.file("pod-" + std::to_string(index) + ".args");
  spec.stdout_file = out;
  spec.stderr_file = out + ".err";
  fsnav::Process pod(spec);
  const int status = pod.wait(10000ms).value_or(-1);
  EXPECT_EQ(status, 0) << "pod " << index << ": " << read_text(out + ".err");
  std::vector<std::string> args;
  std::istringstream text(read_text(out));
  for (std::string arg; std::getline(text, arg, '\0');) args.push_back(arg);
  return args;
}

// The value after `flag` in `args`, or "" when absent.
std::string value_of(const std::vector<std::string>& args, const std::string& flag) {
  const auto it = std::find(args.begin(), args.end(), flag);
  return it != args.end() && it + 1 != args.end() ? *(it + 1) : "";
}

TEST(K8sJob, EachIndexRunsItsOwnShardOfCompletions) {
  const JobShape job = read_job();
  EXPECT_EQ(job.completion_mode, "Indexed") << "JOB_COMPLETION_INDEX is set only in an Indexed Job";
  EXPECT_TRUE(job.restart_policy == "OnFailure" || job.restart_policy == "Never")
      << "a Job's pods may not restart Always: " << job.restart_policy;
  ASSERT_GE(job.completions, 1);
  EXPECT_GE(job.parallelism, 1);
  EXPECT_LE(job.parallelism, job.completions) << "pods beyond completions would never get an index";
  ASSERT_FALSE(job.results_mount.empty()) << "no mount of the results volume";

  const TempDir tmp;
  std::set<std::string> outs;
  for (int i = 0; i < job.completions; ++i) {
    SCOPED_TRACE("JOB_COMPLETION_INDEX=" + std::to_string(i));
    const std::vector<std::string> args = pod_arguments(job, i, tmp);
    ASSERT_FALSE(args.empty());
    EXPECT_EQ(args[0], "run");
    EXPECT_EQ(std::count(args.begin(), args.end(), "--shard"), 1);
    EXPECT_EQ(value_of(args, "--shard"), std::to_string(i) + "/" + std::to_string(job.completions));
    const std::string out = value_of(args, "--out");
    EXPECT_EQ(out, job.results_mount + "/shard-" + std::to_string(i)) << "the merge in deploy/README.md reads "
                                                                      << job.results_mount << "/shard-*/";
    outs.insert(out);
  }
  EXPECT_EQ(outs.size(), static_cast<size_t>(job.completions)) << "two pods share an output folder";
}

std::unique_ptr<fsnav::Process> fake_stack(int domain, const std::string& log) {
  fsnav::ProcessSpec spec;
  spec.program = kBin + "/fsnav_test_eval_fake_stack";
  spec.args = {"--domain", std::to_string(domain)};
  spec.env["CYCLONEDDS_URI"] = kDdsUri;
  spec.stdout_file = spec.stderr_file = log;
  return std::make_unique<fsnav::Process>(spec);
}

// A pod's fsnav-eval arguments made to run here: the built-in set swapped for a small episode
// file, the results volume for a folder of the test, attached to the fake stack on `domain`.
std::vector<std::string> local_arguments(std::vector<std::string> args, const std::string& mount,
                                         const std::string& results, const std::string& episodes,
                                         const std::string& buildings, int domain) {
  std::vector<std::string> local;
  for (size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--set" && k + 1 < args.size()) {
      local.insert(local.end(), {"--buildings", buildings, "--episodes", episodes});
      ++k;
    } else if (args[k].rfind(mount + "/", 0) == 0) {
      local.push_back(results + args[k].substr(mount.size()));
    } else {
      local.push_back(args[k]);
    }
  }
  local.insert(local.end(), {"--attach", std::to_string(domain), "--config-dir", kConfig});
  return local;
}

fsnav::ProcessSpec eval_spec(const std::vector<std::string>& args, const std::string& log) {
  fsnav::ProcessSpec spec;
  spec.program = kBin + "/fsnav-eval";
  spec.args = args;
  spec.env["CYCLONEDDS_URI"] = kDdsUri;
  spec.stdout_file = log;
  spec.stderr_file = log + ".err";
  return spec;
}

std::vector<std::string> canonical(const std::vector<fsnav::eval::EpisodeRecord>& records) {
  std::vector<std::string> lines;
  for (auto r : records) {
    r.wall_s = 0;
    lines.push_back(fsnav::eval::to_json_line(r));
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(K8sJob, ShardsCoverEveryEpisodeOnceAndMergeToTheUnshardedRun) {
  const JobShape job = read_job();
  ASSERT_LE(kFirstShardDomain + job.completions - 1, kLastDomain) << "more shards than this test's domains";
  const TempDir tmp;
  // More episodes than shards, not a multiple of them: every shard gets some, unevenly.
  const int episode_count = 2 * job.completions + 3;
  const std::string episodes = tmp.file("episodes.jsonl");
  const std::string buildings = tmp.file("buildings");
  std::set<std::string> ids;
  std::string text;
  for (int i = 0; i < episode_count; ++i) {
    const std::string building = i % 2 ? "Beta" : "Alpha";
    const std::string id = building + ":" + std::to_string(i);
    ids.insert(id);
    text += R"({"episode_id":")" + id + R"(","building":")" + building +
            R"(","goal_category":"tv_monitor","floor":0,"start_m":[0.5,1.5],"start_yaw_rad":1.0})" + "\n";
  }
  write_text(episodes, text);
  write_text(buildings + "/Alpha.json", "{}");
  write_text(buildings + "/Beta.json", "{}");
  const std::string results = tmp.file("results");

  // Every pod at once (parallelism), each with its own stack and domain, and the unsharded run
  // beside them: the pod-0 command without --shard, into a folder of its own.
  std::vector<std::unique_ptr<fsnav::Process>> stacks;
  std::vector<std::unique_ptr<fsnav::Process>> runs;
  std::vector<std::string> logs;
  std::vector<std::string> arms;
  for (int i = 0; i < job.completions; ++i) {
    const std::vector<std::string> pod = pod_arguments(job, i, tmp);
    ASSERT_FALSE(pod.empty());
    if (i == 0) {
      std::vector<std::string> whole = pod;
      const auto shard = std::find(whole.begin(), whole.end(), "--shard");
      ASSERT_NE(shard, whole.end());
      whole.erase(shard, shard + 2);
      const auto out = std::find(whole.begin(), whole.end(), "--out");
      ASSERT_TRUE(out != whole.end() && out + 1 != whole.end());
      *(out + 1) = tmp.file("whole");
      stacks.push_back(fake_stack(kWholeDomain, tmp.file("stack-whole.log")));
      logs.push_back(tmp.file("whole.log"));
      runs.push_back(std::make_unique<fsnav::Process>(eval_spec(
          local_arguments(whole, job.results_mount, results, episodes, buildings, kWholeDomain), logs.back())));
      std::istringstream list(value_of(pod, "--arms"));
      for (std::string arm; std::getline(list, arm, ',');) arms.push_back(arm);
    }
    const int domain = kFirstShardDomain + i;
    stacks.push_back(fake_stack(domain, tmp.file("stack-" + std::to_string(i) + ".log")));
    logs.push_back(tmp.file("shard-" + std::to_string(i) + ".log"));
    runs.push_back(std::make_unique<fsnav::Process>(
        eval_spec(local_arguments(pod, job.results_mount, results, episodes, buildings, domain), logs.back())));
  }
  for (size_t k = 0; k < runs.size(); ++k)
    ASSERT_EQ(runs[k]->wait(120000ms).value_or(-1), 0) << logs[k] << ":\n" << read_text(logs[k] + ".err");
  ASSERT_FALSE(arms.empty());

  // Each episode in exactly one shard, under every arm; every shard has some.
  std::map<std::string, int> seen;  // arm/episode -> records
  std::map<std::string, int> shard_of;  // episode -> shard
  std::vector<std::string> shard_files;
  for (int i = 0; i < job.completions; ++i) {
    const std::string file = results + "/shard-" + std::to_string(i) + "/episodes.jsonl";
    shard_files.push_back(file);
    const auto records = fsnav::eval::load_results(file).records;
    EXPECT_FALSE(records.empty()) << "shard " << i << " ran nothing";
    for (const auto& r : records) {
      EXPECT_TRUE(r.ok()) << r.key() << ": " << r.error;
      ++seen[r.key()];
      const int first = shard_of.emplace(r.episode_id, i).first->second;
      EXPECT_EQ(first, i) << r.episode_id << " is in shards " << first << " and " << i;
    }
  }
  for (const auto& id : ids)
    for (const auto& arm : arms) EXPECT_EQ(seen[arm + "/" + id], 1) << arm << "/" << id;
  EXPECT_EQ(seen.size(), ids.size() * arms.size()) << "records of episodes or arms the run did not ask for";

  // The merge of deploy/README.md (its glob: every shard folder's file, in order).
  std::vector<std::string> merge{"merge", "--out", results + "/episodes.jsonl"};
  std::vector<std::string> globbed;
  for (const auto& entry : fs::directory_iterator(results))
    if (entry.path().filename().string().rfind("shard-", 0) == 0 && fs::exists(entry.path() / "episodes.jsonl"))
      globbed.push_back((entry.path() / "episodes.jsonl").string());
  std::sort(globbed.begin(), globbed.end());
  EXPECT_EQ(globbed.size(), static_cast<size_t>(job.completions));
  merge.insert(merge.end(), globbed.begin(), globbed.end());
  fsnav::Process merging(eval_spec(merge, tmp.file("merge.log")));
  ASSERT_EQ(merging.wait(60000ms).value_or(-1), 0) << read_text(tmp.file("merge.log.err"));

  const auto whole = fsnav::eval::load_results(tmp.file("whole/episodes.jsonl")).records;
  EXPECT_EQ(whole.size(), ids.size() * arms.size());
  EXPECT_EQ(canonical(fsnav::eval::load_results(results + "/episodes.jsonl").records), canonical(whole));

  for (auto& stack : stacks) EXPECT_EQ(stack->stop(), 0);
}

}  // namespace
