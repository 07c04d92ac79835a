// deploy/docker-compose.yml run for real (issue 22): the six services in containers under
// rootful podman, driven by docker-compose through podman's API socket, the fsnav image built
// from the binaries this suite has just built. `fsnav-eval run --attach` runs 3 episodes
// against the containers, one run per episode so that each check lands in its own episode:
//   1. the deliberator crashes mid-deliberation (SIGKILL of its process): the episode completes
//      fail-open and the restart policy brings the container back;
//   2. the restarted deliberator serves the next episode, during which `fsnav-ctl set-backend`
//      swaps the containerised proxy onto another backend (an OpenAI-compatible stub);
//   3. `docker-compose kill deliberator` mid-deliberation: the episode completes fail-open. A
//      kill is an operator's stop, which Docker's and podman's restart policies leave stopped,
//      so the operator's `docker-compose up -d deliberator` brings it back.
// Every service's healthcheck reports healthy, later calls reach the new backend, and
// `docker-compose down` leaves no container, pod, network, volume or podman process.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <cstdlib>
#include <map>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/eval/results_file.hpp"
#include "podman_host.hpp"
#include "support/openai_task_stub.hpp"
#include "support/shipped_config.hpp"
#include "support/small_building.hpp"

namespace fsnav_deploy {
namespace {

using fsnav::testing::edit_config;
using fsnav::testing::read_text;

constexpr int kDomain = 169;
// The episodes run `full` without the memory's occlusion check (issue 18): with the check, a
// recall in this small building often comes back empty and ends the deliberation before its
// model call, so a crash or kill "mid-deliberation" would land between deliberations and the
// record would show it only if a later trigger came. The arm keeps every model call this
// test kills or swaps under; what the test checks is the containers' life, not recall.
constexpr const char* kArm = "no_occlusion_check";
const std::string kImageTag = "ctest";

long cause_count(const fsnav::eval::EpisodeRecord& record, const std::string& cause) {
  const auto it = record.counters.fallback_causes.find(cause);
  return it == record.counters.fallback_causes.end() ? 0 : it->second;
}

class ComposeUp : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fsnav_deploy_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    project_ = "fsnavtest" + std::to_string(::getpid());
    host_ = std::make_unique<PodmanHost>(fs::path(FSNAV_SOURCE_DIR) / "cache" / "deploy", dir_ / "podman");
  }

  void TearDown() override {
    if (up_) compose({"down", "-v", "-t", "1"});
    if (host_) host_->stop_service();
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // The config the containers read (mounted over the image's), tuned like every test stack,
  // with deliberations that take their modelled time (so one can be interrupted) and the
  // `openai` backend pointed at the test's stub.
  void write_config() {
    const fs::path config = dir_ / "config";
    ASSERT_NO_FATAL_FAILURE(fsnav::testing::copy_shipped_config(config));
    ASSERT_NO_FATAL_FAILURE(fsnav::testing::tune_for_a_test_stack(config, dir_));
    edit_config(config / "deliberator.yaml", "skills_dir: *[^ #\n]+", "skills_dir: /opt/fsnav/skills");
    // 6 s a call: long enough for a docker-compose command (about a second) to land inside one.
    fsnav::testing::model_calls_take_their_time(config, "6.0");
    edit_config(config / "vlm_proxy.yaml", "base_url: *[^ #\n]+", "base_url: " + stub_.base_url());
    edit_config(config / "eval.yaml", "max_steps: *[0-9]+", "max_steps: 200");
    edit_config(config / "eval.yaml", "gnuplot: *[^ #\n]+", "gnuplot: \"\"");
    edit_config(config / "eval.yaml", "map_command: *\\[[^\n]*\\]", "map_command: []");
    edit_config(config / "eval.yaml", "map3d_command: *\\[[^\n]*\\]", "map3d_command: []");
  }

  // A compose file over the shipped one: this run's config and work folder in every
  // container (the building files, the sim's cache), at the same paths as on the host.
  void write_override() {
    std::string volumes = "      - " + (dir_ / "config").string() + ":/opt/fsnav/config\n" + "      - " +
                          dir_.string() + ":" + dir_.string() + "\n";
    std::ofstream out(dir_ / "override.yml");
    out << "version: \"3.8\"\nservices:\n";
    for (const auto& name : fsnav::kServiceNames) {
      out << "  " << name << ":\n    volumes:\n" << volumes;
      if (std::string(name) == "deliberator")
        out << "      - " << (fs::path(FSNAV_SOURCE_DIR) / "skills").string() << ":/opt/fsnav/skills:ro\n";
    }
  }

  // The containers run as uid 1000 and write into the mounted folders (logs, the proxy's token).
  void hand_work_folder_to_the_containers() {
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) ::lchown(entry.path().c_str(), 1000, 1000);
    ::lchown(dir_.c_str(), 1000, 1000);
  }

  CommandResult compose(std::vector<std::string> args, std::chrono::milliseconds timeout = 120s) {
    std::vector<std::string> full{"-f",
                                  (fs::path(FSNAV_SOURCE_DIR) / "deploy/docker-compose.yml").string(),
                                  "-f",
                                  (dir_ / "override.yml").string(),
                                  "-p",
                                  project_};
    full.insert(full.end(), args.begin(), args.end());
    // docker-compose substitutes the domain and the image tag from its environment.
    return host_->run(find_program("docker-compose"), full, timeout,
                      {{"FSNAV_DOMAIN", std::to_string(kDomain)}, {"FSNAV_TAG", kImageTag}});
  }

  std::string container(const std::string& service) const { return project_ + "_" + service + "_1"; }

  std::string inspect(const std::string& service, const std::string& format) {
    const CommandResult r = host_->podman({"inspect", "--format", format, container(service)});
    std::string text = r.output;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
  }

  // Runs the service's own healthcheck (podman schedules healthchecks with systemd timers,
  // which this sandbox lacks) until it passes; then its status must read healthy.
  bool healthy(const std::string& service, std::chrono::milliseconds timeout = 60s) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (host_->podman({"healthcheck", "run", container(service)}).ok())
        return inspect(service, "{{.State.Health.Status}}") == "healthy";
      std::this_thread::sleep_for(200ms);
    }
    return false;
  }

  bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (condition()) return true;
      std::this_thread::sleep_for(100ms);
    }
    return condition();
  }

  // Blocks until the base publishes a deliberation trigger in the episode run as
  // full/<episode_id>[/...] (earlier episodes' triggers are passed over).
  bool wait_for_trigger(const std::string& episode_id, std::chrono::milliseconds timeout) {
    const std::string id = std::string(kArm) + "/" + episode_id;
    return wait_until(
        [&] {
          if (!triggers_->wait(50ms)) return false;
          for (const auto& trigger : triggers_->take_all()) {
            const std::string of(trigger.data->episode_id);
            if (of == id || of.rfind(id + "/", 0) == 0) return true;
          }
          return false;
        },
        timeout);
  }

  // A crash, as the kernel's OOM killer would do it: SIGKILL of the service's process (the
  // child of the container's init), from the host.
  bool crash(const std::string& service) {
    const std::string init_pid = inspect(service, "{{.State.Pid}}");
    const std::string children = read_text("/proc/" + init_pid + "/task/" + init_pid + "/children");
    const pid_t pid = static_cast<pid_t>(std::atol(children.c_str()));
    return pid > 0 && ::kill(pid, SIGKILL) == 0;
  }

  // `fsnav-eval run --attach` of episode `index` alone, into eval-<index>/.
  fsnav::Process start_eval(size_t index) {
    const std::string name = "eval-" + std::to_string(index);
    fsnav::testing::write_episodes_file(dir_ / (name + ".jsonl"), {episodes_.at(index)});
    return fsnav::Process({fsnav::sibling_executable("fsnav-eval"),
                           {"run", "--attach", std::to_string(kDomain), "--buildings", (dir_ / "buildings").string(),
                            "--episodes", (dir_ / (name + ".jsonl")).string(), "--arms", kArm, "--out",
                            (dir_ / name).string(), "--config-dir", (dir_ / "config").string(), "--timeout-s", "240"},
                           {},
                           (dir_ / (name + ".log")).string(),
                           (dir_ / (name + ".log")).string()});
  }

  // Waits for the run of episode `index` to end; its one record (a failure when absent).
  void finish_eval(size_t index, fsnav::Process& eval, fsnav::eval::EpisodeRecord& record) {
    const std::string name = "eval-" + std::to_string(index);
    const auto status = eval.wait(300000ms);
    ASSERT_TRUE(status.has_value()) << name << " did not finish";
    ASSERT_EQ(*status, 0) << read_text(dir_ / (name + ".log"));
    const auto records = fsnav::eval::load_results((dir_ / name / "episodes.jsonl").string()).records;
    ASSERT_EQ(records.size(), 1u) << name;
    record = records.front();
    EXPECT_TRUE(record.ok()) << record.key() << ": " << record.error;
  }

  // The host's fsnav-ctl on the containerised proxy: the mounted config names its address and
  // holds the token the proxy wrote.
  CommandResult ctl(const std::vector<std::string>& words) {
    std::vector<std::string> args{"--config-dir", (dir_ / "config").string()};
    args.insert(args.end(), words.begin(), words.end());
    return host_->run(fsnav::sibling_executable("fsnav-ctl"), args, 20s);
  }

  nlohmann::json stats() {
    const CommandResult r = ctl({"stats"});
    EXPECT_TRUE(r.ok()) << r.output;
    return nlohmann::json::parse(r.output, nullptr, false);
  }

  // What is left of the project once it is down, one line per kind that is not empty.
  std::string leftovers() {
    std::string found;
    const std::string label = "label=com.docker.compose.project=" + project_;
    const auto list = [&](const std::string& kind, std::vector<std::string> args) {
      const CommandResult r = host_->podman(args);
      if (!r.ok() || !r.output.empty()) found += kind + ": " + r.output + "\n";
    };
    list("containers", {"ps", "-a", "-q", "--filter", label});
    list("pods", {"pod", "ps", "-q", "--filter", label});
    list("networks", {"network", "ls", "-q", "--filter", label});
    list("volumes", {"volume", "ls", "-q", "--filter", label});
    return found;
  }

  fs::path dir_;
  std::string project_;
  std::unique_ptr<PodmanHost> host_;
  bool up_ = false;
  std::vector<fsnav::eval::EpisodeEntry> episodes_;
  fsnav::test::OpenAiTaskStub stub_{std::chrono::milliseconds(6000)};
  std::unique_ptr<fsnav::dds::Participant> participant_;
  std::unique_ptr<fsnav::dds::Reader<fsnav_msg_Trigger>> triggers_;
};

TEST_F(ComposeUp, ThreeEpisodesAgainstTheContainersSurviveACrashAKillAndABackendSwap) {
  const std::string unavailable = host_->unavailable_reason();
  if (!unavailable.empty()) GTEST_SKIP() << unavailable;

  const CommandResult image = host_->build_runtime_image(kImageTag);
  ASSERT_TRUE(image.ok()) << "the fsnav image was not built: " << image.output;
  ASSERT_NO_FATAL_FAILURE(write_config());
  episodes_ = fsnav::testing::make_small_building(dir_ / "buildings").episodes;
  ASSERT_GE(episodes_.size(), 3u);
  write_override();
  hand_work_folder_to_the_containers();

  ASSERT_TRUE(host_->start_service()) << read_text(dir_ / "podman" / "podman-service.log");
  participant_ = std::make_unique<fsnav::dds::Participant>(kDomain, "deploy_test");
  triggers_ = std::make_unique<fsnav::dds::Reader<fsnav_msg_Trigger>>(*participant_, fsnav::topics::kTrigger);
  const CommandResult up = compose({"up", "-d", "--no-build"});
  up_ = true;
  ASSERT_TRUE(up.ok()) << up.output;
  for (const auto& name : fsnav::kServiceNames) ASSERT_TRUE(healthy(name)) << name << " is not healthy";
  const nlohmann::json before = stats();
  ASSERT_EQ(before.value("backend", ""), "sim");

  // 1. A crash mid-deliberation; the restart policy brings the container back.
  fsnav::eval::EpisodeRecord crashed, served, killed;
  fsnav::Process first = start_eval(0);
  ASSERT_TRUE(wait_for_trigger(episodes_[0].episode_id, 120s)) << "no deliberation in the first episode";
  ASSERT_TRUE(crash("deliberator"));
  ASSERT_NO_FATAL_FAILURE(finish_eval(0, first, crashed));
  EXPECT_GE(cause_count(crashed, "deliberator_lost"), 1) << "the crash is not in the record";
  ASSERT_TRUE(wait_until([&] { return inspect("deliberator", "{{.RestartCount}}") == "1"; }, 60s))
      << "the restart policy did not restart the crashed deliberator";
  ASSERT_TRUE(healthy("deliberator")) << "the restarted deliberator is not healthy";

  // 2. The restarted deliberator serves; the backend is swapped during its deliberation.
  fsnav::Process second = start_eval(1);
  ASSERT_TRUE(wait_for_trigger(episodes_[1].episode_id, 120s)) << "no deliberation in the second episode";
  const CommandResult swap = ctl({"set-backend", "openai"});
  ASSERT_TRUE(swap.ok()) << swap.output;
  const int stub_requests_at_swap = stub_.requests();
  ASSERT_NO_FATAL_FAILURE(finish_eval(1, second, served));
  EXPECT_GT(served.counters.calls, 0) << "the restarted deliberator served no call";
  EXPECT_EQ(cause_count(served, "deliberator_lost") + cause_count(served, "no_deliberator"), 0);

  // 3. `docker-compose kill` mid-deliberation (the stub takes its time over it).
  fsnav::Process third = start_eval(2);
  ASSERT_TRUE(wait_for_trigger(episodes_[2].episode_id, 120s)) << "no deliberation in the third episode";
  const CommandResult kill = compose({"kill", "deliberator"});
  ASSERT_TRUE(kill.ok()) << kill.output;
  ASSERT_NO_FATAL_FAILURE(finish_eval(2, third, killed));
  EXPECT_GE(cause_count(killed, "deliberator_lost") + cause_count(killed, "no_deliberator"), 1)
      << "the kill is not in the record";
  EXPECT_EQ(inspect("deliberator", "{{.State.Status}}"), "exited");
  const CommandResult back = compose({"up", "-d", "--no-build", "deliberator"});
  ASSERT_TRUE(back.ok()) << back.output;
  EXPECT_TRUE(healthy("deliberator")) << "the deliberator brought back by the operator is not healthy";

  const nlohmann::json after = stats();
  EXPECT_GT(fsnav::test::calls_on(before, "sim") + fsnav::test::calls_on(after, "sim"), 0u);
  EXPECT_EQ(after.value("backend", ""), "openai");
  EXPECT_GT(fsnav::test::calls_on(after, "openai"), 0u) << "no call reached the new backend";
  EXPECT_GT(stub_.requests(), stub_requests_at_swap);
  EXPECT_EQ(stub_.unanswerable(), 0);

  triggers_.reset();
  participant_.reset();
  const CommandResult down = compose({"down", "-v", "-t", "1"});
  up_ = false;
  EXPECT_TRUE(down.ok()) << down.output;
  EXPECT_EQ(leftovers(), "");
  host_->stop_service();
  EXPECT_TRUE(host_->leftover_processes().empty()) << ::testing::PrintToString(host_->leftover_processes());
}

}  // namespace
}  // namespace fsnav_deploy
