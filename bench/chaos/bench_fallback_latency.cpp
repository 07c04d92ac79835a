// bench_fallback_latency: how long the reactive base waits for a deliberator that is
// SIGKILLed in the middle of a deliberation before it falls back (issue 9's figure).
//
// Starts the whole stack under the launcher (restart on) on its own domain with a copy of
// config/ in which model calls really take their modelled time, runs `always_deliberate`
// episodes through fsnav-eval's StackClient, and each time the base has published a
// trigger that neither a command nor an action has followed for `--settle-ms` (the base
// is blocked on a deliberation in progress), SIGKILLs the deliberator and times the kill
// to the base's next action of that episode. The launcher restarts the deliberator; once
// the base waits on it again, the next kill follows.
//
//   bench_fallback_latency [--domain 30] [--kills 20] [--config-dir config] [--settle-ms 300]
//                          [--work-dir DIR (kept)] [--bin-dir DIR]
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/qos.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/log.hpp"
#include "fsnav/common/loopback_port.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/eval/arms.hpp"
#include "fsnav/eval/stack_client.hpp"
#include "support/config_copy.hpp"
#include "support/small_building.hpp"
#include "fsnav/launch/launcher.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

struct Options {
  int domain = 30;  // one of ops's own (240+ are past Cyclone's default port mapping, 232 at most)
  int kills = 20;
  std::string config_dir = "config";
  std::chrono::milliseconds settle{300};
  fs::path work_dir;
  bool keep_work_dir = false;  // a --work-dir given is kept (logs to read); the default one goes
  std::string bin_dir;
  int max_steps = 150;
};

Options parse(int argc, char** argv) {
  Options o;
  o.work_dir = fs::temp_directory_path() / ("fsnav_bench_fallback_" + std::to_string(::getpid()));
  o.bin_dir = fs::path(fsnav::sibling_executable("x")).parent_path().string();
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--domain") o.domain = std::stoi(value);
    else if (flag == "--kills") o.kills = std::max(1, std::stoi(value));
    else if (flag == "--config-dir") o.config_dir = value;
    else if (flag == "--settle-ms") o.settle = std::chrono::milliseconds(std::stoi(value));
    else if (flag == "--work-dir") o.work_dir = value, o.keep_work_dir = true;
    else if (flag == "--bin-dir") o.bin_dir = value;
    else throw std::invalid_argument("unknown argument " + flag);
  }
  return o;
}

// A pattern that no longer matches stops the bench (the figure would be measured on the wrong
// settings).
void edit_config(const fs::path& file, const std::string& pattern, const std::string& replacement) {
  if (!fsnav::testing::replace_first(file, pattern, replacement))
    throw std::runtime_error(file.string() + ": pattern not found: " + pattern);
}

// The config copy: the chaos tests' settings (320x240 frames, model calls that sleep their
// modelled 1 s, no injected faults) on a port of our own.
fs::path prepare_config(const Options& o) {
  const fs::path config = o.work_dir / "config";
  fs::copy(o.config_dir, config, fs::copy_options::recursive);
  const std::string address = "127.0.0.1:" + std::to_string(fsnav::free_loopback_port());
  edit_config(config / "vlm_proxy.yaml", "listen: *[^ #\n]+", "listen: " + address);
  edit_config(config / "verification_gate.yaml", "proxy_address: *[^ #\n]+", "proxy_address: " + address);
  edit_config(config / "deliberator.yaml", "proxy_address: *[^ #\n]+", "proxy_address: " + address);
  edit_config(config / "sim_bridge.yaml", "width: *640", "width: 320");
  edit_config(config / "sim_bridge.yaml", "height: *480", "height: 240");
  edit_config(config / "sim_bridge.yaml", "cache_dir: *[^ #\n]+", "cache_dir: " + (o.work_dir / "cache").string());
  edit_config(config / "vlm_sim.yaml", "sleep: *false", "sleep: true");
  edit_config(config / "vlm_sim.yaml", "text_call_s: *[0-9.]+", "text_call_s: 1.0");
  for (const char* rate : {"error_rate", "timeout_rate", "malformed_rate"})
    edit_config(config / "vlm_sim.yaml", std::string(rate) + ": *[0-9.]+", std::string(rate) + ": 0.0");
  return config;
}

struct Fallback {
  double ms = 0;
  bool by_timeout = false;  // the base gave up at its command timeout, not at the lost replier
};

// Watches one episode's triggers, commands and actions; kills the deliberator when the
// base is blocked on a deliberation, and times the kill to the base's next action.
class FallbackTimer {
 public:
  FallbackTimer(const fsnav::dds::Participant& participant, fsnav::launch::Launcher& launcher, std::mutex& launcher_mutex,
                std::chrono::milliseconds settle, std::chrono::milliseconds command_timeout)
      : triggers_(participant, fsnav::topics::kTrigger),
        commands_(participant, fsnav::topics::kCommand),
        actions_(participant, fsnav::topics::kAction),
        launcher_(launcher),
        launcher_mutex_(launcher_mutex),
        settle_(settle),
        // The base's wait started `settle` before the kill; allow it 50 ms of slack.
        timeout_after_kill_ms_(static_cast<double>((command_timeout - settle).count()) - 50.0) {}

  // Kills up to `wanted` times during the episode `episode_id`, until `done`; the latencies.
  std::vector<Fallback> watch(const std::string& episode_id, int wanted, const std::atomic<bool>& done) {
    std::vector<Fallback> latencies;
    std::optional<Pending> pending;
    while (!done && static_cast<int>(latencies.size()) < wanted) {
      poll(episode_id, pending);
      if (!pending || SteadyClock::now() - pending->seen < settle_) {
        std::this_thread::sleep_for(1ms);
        continue;
      }
      const auto killed_at = kill_deliberator();
      const auto fallback_at = next_action(episode_id, done);
      if (!fallback_at) break;  // the episode ended without another action
      const double ms = std::chrono::duration<double, std::milli>(*fallback_at - killed_at).count();
      latencies.push_back({ms, ms >= timeout_after_kill_ms_});
      std::printf("kill %2d: episode %s step %ld: fallback after %.1f ms (%s)\n", ++kills_, episode_id.c_str(),
                  pending->step, ms, latencies.back().by_timeout ? "command timeout" : "replier lost");
      std::fflush(stdout);
      pending.reset();
    }
    return latencies;
  }

 private:
  struct Pending {
    std::string request_id;
    long step = 0;
    SteadyClock::time_point seen;
  };

  // A trigger of ours opens a pending deliberation; its command, or any action at or past
  // its step (the base did not wait), closes it.
  void poll(const std::string& episode_id, std::optional<Pending>& pending) {
    for (const auto& t : triggers_.take_all()) {
      if (episode_id == t.data->episode_id) pending = Pending{t.data->request_id, t.data->step, SteadyClock::now()};
    }
    for (const auto& c : commands_.take_all()) {
      if (pending && pending->request_id == c.data->request_id) pending.reset();
    }
    for (const auto& a : actions_.take_all()) {
      if (pending && episode_id == a.data->episode_id && a.data->step >= pending->step) pending.reset();
    }
  }

  SteadyClock::time_point kill_deliberator() {
    std::lock_guard lock(launcher_mutex_);
    const pid_t pid = launcher_.pid_of("deliberator");
    const auto at = SteadyClock::now();
    if (pid <= 0 || ::kill(pid, SIGKILL) != 0) throw std::runtime_error("no deliberator process to kill");
    return at;
  }

  std::optional<SteadyClock::time_point> next_action(const std::string& episode_id, const std::atomic<bool>& done) {
    while (!done) {
      if (actions_.wait(5ms)) {
        for (const auto& a : actions_.take_all())
          if (episode_id == a.data->episode_id) return SteadyClock::now();
      }
    }
    return std::nullopt;
  }

  fsnav::dds::Reader<fsnav_msg_Trigger> triggers_;
  fsnav::dds::Reader<fsnav_msg_Command> commands_;
  fsnav::dds::Reader<fsnav_msg_Action> actions_;
  fsnav::launch::Launcher& launcher_;
  std::mutex& launcher_mutex_;
  std::chrono::milliseconds settle_;
  double timeout_after_kill_ms_;
  int kills_ = 0;
};

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const size_t low = static_cast<size_t>(at);
  const size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (values[high] - values[low]) * (at - static_cast<double>(low));
}

int run(const Options& o) {
  fs::remove_all(o.work_dir);
  fs::create_directories(o.work_dir);
  const fs::path config = prepare_config(o);
  const auto episodes = fsnav::testing::make_small_building(o.work_dir / "buildings", "fallback", 8).episodes;
  const auto arms = fsnav::eval::load_arms(fsnav::Config::load((config / "arms.yaml").string()));
  const fsnav::eval::Arm* arm = fsnav::eval::find_arm(arms, "always_deliberate");
  if (!arm) throw std::runtime_error("config has no arm always_deliberate");

  // Our participant exists before the services start (as fsnav-eval's does).
  ::setenv("CYCLONEDDS_URI", ("file://" + fs::absolute(config / "cyclonedds.xml").string()).c_str(), 1);
  fsnav::dds::Participant participant(o.domain, "bench_fallback_latency");
  fsnav::launch::LaunchOptions launch;
  launch.domain = o.domain;
  launch.config_dir = config.string();
  launch.log_dir = (o.work_dir / "logs").string();
  launch.bin_dir = o.bin_dir;
  launch.max_backoff = 1000ms;
  fsnav::launch::Launcher launcher(launch);
  std::mutex launcher_mutex;
  launcher.start_all();
  std::printf("stack on domain %d; logs in %s\n", o.domain, launch.log_dir.c_str());

  fsnav::eval::StackClientOptions client_options;
  client_options.episode_timeout = 300000ms;
  client_options.idle = [&] {
    std::lock_guard lock(launcher_mutex);
    launcher.supervise();
  };
  fsnav::eval::StackClient client(participant, client_options);
  if (!client.wait_for_stack(60000ms)) throw std::runtime_error("the stack did not come up; logs in " + launch.log_dir);
  // The sim runs in fast mode, so the base waits for a command up to command_timeout_fast_ms.
  const auto command_timeout = std::chrono::milliseconds(fsnav::Config::load((config / "reactive_base.yaml").string())
                                                            .section("service")
                                                            .get_int("command_timeout_fast_ms", 1, 3600000));
  FallbackTimer timer(participant, launcher, launcher_mutex, o.settle, command_timeout);

  std::vector<Fallback> fallbacks;
  int episodes_run = 0, episodes_with_result = 0;
  for (size_t i = 0; static_cast<int>(fallbacks.size()) < o.kills && i < 4 * episodes.size(); ++i) {
    fsnav::eval::EpisodeRequest request;
    request.arm = arm;
    request.episode = &episodes[i % episodes.size()];
    request.run_id = "bench-fallback";
    request.stack_episode_id = arm->name + "/" + request.episode->episode_id + "/" + std::to_string(i);
    request.max_steps = o.max_steps;
    request.seed = 5 + i;
    std::atomic<bool> done{false};
    std::vector<Fallback> found;
    std::thread killer(
        [&] { found = timer.watch(request.stack_episode_id, o.kills - static_cast<int>(fallbacks.size()), done); });
    const auto outcome = client.execute(request);
    done = true;
    killer.join();
    fallbacks.insert(fallbacks.end(), found.begin(), found.end());
    ++episodes_run;
    if (outcome.error.empty() && outcome.steps > 0) ++episodes_with_result;
    std::printf("episode %s: %s, %ld steps, %ld triggers, %ld fallbacks, %zu kills\n", request.stack_episode_id.c_str(),
                outcome.error.empty() ? (outcome.success ? "success" : "failure") : outcome.error.c_str(),
                outcome.steps, outcome.counters.triggers, outcome.counters.fallbacks, found.size());
    std::fflush(stdout);
  }
  {
    std::lock_guard lock(launcher_mutex);
    launcher.stop_all();
  }
  if (fallbacks.empty()) throw std::runtime_error("no deliberation was interrupted; logs in " + launch.log_dir);
  std::vector<double> ms;
  long by_timeout = 0;
  for (const Fallback& f : fallbacks) {
    ms.push_back(f.ms);
    by_timeout += f.by_timeout ? 1 : 0;
  }
  const double lease_ms = static_cast<double>(fsnav::dds::kLivelinessLease) / 1e6;
  std::printf("kills=%zu median_ms=%.1f max_ms=%.1f lease_ms=%.0f\n", ms.size(), percentile(ms, 0.5),
              *std::max_element(ms.begin(), ms.end()), lease_ms);
  std::printf("by_replier_lost=%ld by_command_timeout=%ld command_timeout_ms=%lld episodes=%d with_result=%d\n",
              static_cast<long>(ms.size()) - by_timeout, by_timeout, static_cast<long long>(command_timeout.count()),
              episodes_run, episodes_with_result);
  const bool complete = static_cast<int>(ms.size()) == o.kills && episodes_with_result == episodes_run;
  if (complete && !o.keep_work_dir) fs::remove_all(o.work_dir);
  return complete ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    fsnav::log::init("bench_fallback_latency", "warn");
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "bench_fallback_latency: " << e.what() << "\n";
    return 1;
  }
}
