#include "fsnav/eval/commands.hpp"

#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "fsnav/common/domain_claim.hpp"
#include "fsnav/common/file_lock.hpp"
#include "fsnav/common/loopback_port.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/eval/arms.hpp"
#include "fsnav/eval/audit.hpp"
#include "fsnav/eval/eval_config.hpp"
#include "fsnav/eval/report.hpp"
#include "fsnav/eval/results_file.hpp"
#include "fsnav/eval/run_comparison.hpp"
#include "fsnav/eval/runner.hpp"
#include "fsnav/eval/stack_client.hpp"
#include "fsnav/launch/launcher.hpp"

namespace fsnav::eval {

namespace fs = std::filesystem;

namespace {

struct Settings {
  EvalConfig eval;
  ArmCatalog arms;
};

Settings load_settings(const std::string& config_dir) {
  return {load_eval_config(Config::load(config_dir + "/eval.yaml")), load_arms(Config::load(config_dir + "/arms.yaml"))};
}

// The stack's binaries: the command line's --stack-bin-dir, else stack.bin_dir, else beside fsnav-eval.
std::string stack_bin_dir(const std::string& given, const EvalConfig& config) {
  if (!given.empty()) return given;
  return config.stack_bin_dir.empty() ? fs::path(sibling_executable("x")).parent_path().string() : config.stack_bin_dir;
}

std::string stack_bin_dir(const RunArgs& args, const EvalConfig& config) { return stack_bin_dir(args.stack_bin_dir, config); }

// Has the sim generate a built-in set into the cache, or check the cached copy is complete
// and current (the sim decides: it knows its set version). Under the set's lock: shards started
// together each made the set, writing the same files at once, and one could read another's
// half-written episodes.jsonl. The first makes it; the others find it cached.
void ensure_set(const RunArgs& args, const EvalConfig& config, const std::string& episodes) {
  const auto lock = FileLock::acquire(fs::path(config.sets_cache_dir) / (args.set + ".lock"));
  if (!lock) throw std::runtime_error("set " + args.set + ": " + lock.error());
  ProcessSpec spec;
  spec.program = stack_bin_dir(args, config) + "/sim_bridge";
  spec.args = {"--make-set", args.set, "--cache", config.sets_cache_dir};
  // The set's options (cross-floor share); a config folder without sets.yaml (older, frozen
  // ones) gets the sim's documented defaults. A bad value stops the sim with the key named.
  const fs::path sets_config = fs::path(args.config_dir) / "sets.yaml";
  if (fs::exists(sets_config)) spec.args.insert(spec.args.end(), {"--config", sets_config.string()});
  // Its summary goes to a log beside the set, not into our tables on stdout.
  fs::create_directories(config.sets_cache_dir);
  spec.stdout_file = (fs::path(config.sets_cache_dir) / (args.set + ".make-set.log")).string();
  spdlog::info("set {}: {} {}", args.set, spec.program, fmt::join(spec.args, " "));
  Process make(spec);
  const auto status = make.wait(std::chrono::hours(2));
  if (!status || *status != 0 || !fs::exists(episodes))
    throw std::runtime_error("sim_bridge --make-set " + args.set + " did not produce " + episodes);
}

struct Selection {
  std::string benchmark;
  std::string source;
  std::vector<EpisodeEntry> episodes;
  std::string success_rule;  // the set's, whatever the shard holds
};

Selection select_episodes(const RunArgs& args, const EvalConfig& config) {
  Selection selection;
  std::string buildings;
  if (!args.set.empty()) {
    if (!args.episodes_file.empty() || !args.buildings_dir.empty())
      throw std::invalid_argument("--set excludes --episodes and --buildings");
    selection.source = expand_set_path(config.set_episodes, config.sets_cache_dir, args.set);
    buildings = expand_set_path(config.set_buildings, config.sets_cache_dir, args.set);
    ensure_set(args, config, selection.source);
    selection.benchmark = args.set;
  } else {
    if (args.episodes_file.empty() || args.buildings_dir.empty())
      throw std::invalid_argument("give --set NAME, or --buildings DIR with --episodes FILE.jsonl");
    selection.source = args.episodes_file;
    buildings = args.buildings_dir;
    selection.benchmark = fs::path(args.episodes_file).stem().string();
  }
  if (!args.benchmark.empty()) selection.benchmark = args.benchmark;
  const auto all = load_episodes(selection.source, buildings);
  selection.success_rule = all.front().success_rule;  // load_episodes: one rule, at least one episode
  selection.episodes = shard_of(seeded_subset(all, args.limit, args.seed), parse_shard(args.shard));
  spdlog::info("{}: {} episodes in {} (success rule {}), {} selected for shard {}", selection.benchmark, all.size(),
               selection.source, selection.success_rule, selection.episodes.size(), args.shard);
  selection.source = fs::absolute(selection.source).lexically_normal().string();
  return selection;
}

std::chrono::milliseconds presence_window(const EvalConfig& config) {
  return std::chrono::milliseconds(static_cast<long long>(1000 * config.presence_check_s));
}

std::string make_run_id(const Shard& shard) {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  char text[64];
  std::snprintf(text, sizeof text, "eval-%llx-%d-s%d", static_cast<unsigned long long>(
                    std::chrono::duration_cast<std::chrono::milliseconds>(now).count()), static_cast<int>(::getpid()),
                shard.index);
  return text;
}

// The stack (started here or attached to), the DDS client and the loop.
RunTally execute_plan(const RunArgs& args, const Settings& settings, const RunPlan& plan, const Shard& shard,
                      const std::set<std::string>& recorded, ResultsWriter& writer) {
  // Our participant must speak the same Cyclone configuration as the stack: the launcher's
  // (config dir) for a stack we start, the caller's CYCLONEDDS_URI (else the launcher's) to attach.
  const std::string dds_uri =
      "file://" + fs::absolute(fs::path(args.config_dir) / "cyclonedds.xml").lexically_normal().string();
  ::setenv("CYCLONEDDS_URI", dds_uri.c_str(), args.attach ? 0 : 1);
  // A stack of our own gets a domain claimed for the whole run; attaching joins a stack on purpose.
  std::optional<DomainClaim> claim;
  if (!args.attach) {
    auto claimed = claim_free_domain(settings.eval.domain_lock_dir, settings.eval.first_domain,
                                     settings.eval.last_domain, shard.index, presence_window(settings.eval));
    if (!claimed) throw std::runtime_error(claimed.error());
    claim.emplace(std::move(*claimed));
  }
  const int domain = args.attach ? *args.attach : claim->domain();
  dds::Participant participant(domain, "fsnav-eval");
  std::unique_ptr<launch::Launcher> launcher;
  if (!args.attach) {
    launch::LaunchOptions options;
    options.domain = domain;
    options.config_dir = args.config_dir;
    options.log_dir = (fs::path(args.out) / "logs").string();
    options.bin_dir = stack_bin_dir(args, settings.eval);
    // Its own proxy port too: shards running side by side must not reach each other's proxy.
    const std::string vlm_address = "127.0.0.1:" + std::to_string(free_loopback_port());
    options.service_args = {"--vlm-address", vlm_address};
    spdlog::info("stack's vlm_proxy on {} (fsnav-ctl --address {})", vlm_address, vlm_address);
    launcher = std::make_unique<launch::Launcher>(options);
    launcher->start_all();
  }
  StackClientOptions client_options;
  client_options.episode_timeout = std::chrono::milliseconds(
      static_cast<long long>(1000 * args.timeout_s.value_or(settings.eval.episode_timeout_s)));
  client_options.idle = [&] {
    if (launcher) launcher->supervise();
  };
  client_options.stop = [] { return ShutdownSignal::requested(); };
  StackClient client(participant, client_options);
  const auto ready = std::chrono::milliseconds(static_cast<long long>(1000 * settings.eval.stack_ready_timeout_s));
  const bool stack_ready = client.wait_for_stack(ready);
  if (!stack_ready && ShutdownSignal::requested()) return RunTally{0, 0, 0, true};
  if (!stack_ready)
    throw std::runtime_error("no stack answered on DDS domain " + std::to_string(domain) + " within " +
                             std::to_string(ready.count() / 1000) + " s");
  spdlog::info("stack ready on domain {}; run {}", domain, plan.run_id);
  const bool terminal = ::isatty(STDOUT_FILENO);
  const RunTally tally = run_episodes(
      plan, recorded, client, writer,
      [terminal](const Progress& p) {
        if (terminal) std::cout << "\r" << format_progress(p) << std::flush;
      },
      [] { return ShutdownSignal::requested(); });
  if (terminal) std::cout << "\n";
  if (launcher) launcher->stop_all();
  return tally;
}

void print_and_report(const Settings& settings, const std::vector<EpisodeRecord>& records, const std::string& out_dir,
                      const std::string& bin_dir) {
  const auto statistics = statistics_per_benchmark(records, settings.arms, settings.eval.bootstrap);
  std::cout << format_tables(statistics, settings.arms);
  ReportOptions options;
  options.gnuplot = settings.eval.gnuplot;
  options.bootstrap = settings.eval.bootstrap;
  options.maps_per_class = settings.eval.maps_per_class;
  options.map_command = settings.eval.map_command;
  options.map3d_command = settings.eval.map3d_command;
  options.log_dir = (fs::path(out_dir) / "logs").string();
  options.bin_dir = bin_dir;
  const auto files = write_report(records, settings.arms, out_dir, options);
  spdlog::info("report: {} and {} ({} figures)", files.markdown, files.html, files.figures.size());
}

}  // namespace

int command_run(const RunArgs& args) {
  const Settings settings = load_settings(args.config_dir);
  if (!args.attach) {
    if (const auto problem = skills_problem(args.config_dir)) spdlog::warn("{}", *problem);
  }
  const Shard shard = parse_shard(args.shard);
  Selection selection = select_episodes(args, settings.eval);
  fs::create_directories(args.out);
  check_or_write_manifest(args.out, RunManifest{selection.benchmark, selection.source, args.seed, args.limit, args.shard,
                                                settings.eval.max_steps, selection.success_rule});
  RunPlan plan{selection.benchmark, std::move(selection.episodes), select_arms(settings.arms, args.arms),
               make_run_id(shard), args.seed, settings.eval.max_steps};
  validate_plan(plan);

  const std::string results_path = (fs::path(args.out) / "episodes.jsonl").string();
  const LoadedResults existing = load_results(results_path, TornTail::Tolerate);
  if (existing.torn_tail) spdlog::warn("{}: dropping a torn last line left by a killed run", results_path);
  std::set<std::string> recorded;
  for (const auto& r : existing.records) recorded.insert(r.key());
  ResultsWriter writer(results_path, existing.torn_tail ? existing.complete_bytes : -1);

  const size_t total = plan.episodes.size() * plan.arms.size();
  size_t already = 0;
  for (const auto& e : plan.episodes)
    for (const auto& a : plan.arms) already += recorded.count(a.name + "/" + e.episode_id);
  if (already > 0) spdlog::info("resuming: {} of {} episode runs already recorded", already, total);
  if (already < total) {
    const RunTally tally = execute_plan(args, settings, plan, shard, recorded, writer);
    spdlog::info("ran {} episode runs ({} errors), skipped {} recorded", tally.executed, tally.errors, tally.skipped);
    if (tally.interrupted) {
      spdlog::warn("interrupted; run the same command again to resume");
      return 130;
    }
  }
  print_and_report(settings, load_results(results_path).records, args.out, stack_bin_dir(args, settings.eval));
  return 0;
}

int command_merge(const std::string& out, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw std::invalid_argument("merge needs shard results files");
  const auto merged = merge_results(inputs);
  write_results(out, merged);
  spdlog::info("merged {} records from {} files into {}", merged.size(), inputs.size(), out);
  return 0;
}

namespace {
// Results for stats and report: the file must exist (a run treats a missing one as empty).
std::vector<EpisodeRecord> existing_results(const std::string& results) {
  if (!fs::exists(results)) throw std::runtime_error(results + ": no such results file");
  return load_results(results).records;
}
}  // namespace

int command_stats(const std::string& config_dir, const std::string& results, bool json) {
  const Settings settings = load_settings(config_dir);
  const auto records = existing_results(results);
  if (records.empty()) throw std::runtime_error(results + ": no records");
  const auto statistics = statistics_per_benchmark(records, settings.arms, settings.eval.bootstrap);
  if (!json) {
    std::cout << format_tables(statistics, settings.arms);
    return 0;
  }
  std::vector<std::string> order;
  for (const auto& arm : settings.arms.arms) order.push_back(arm.name);
  // All records together at the top (the common single-benchmark case), and per benchmark.
  nlohmann::json out = to_json(compute_statistics(records, order, settings.eval.bootstrap));
  for (const auto& b : statistics) {
    out["benchmarks"][b.benchmark] = to_json(b.statistics);
    if (b.has_cross_floor_split()) out["benchmarks"][b.benchmark]["splits"][kCrossFloorSplit] = cross_floor_json(b);
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

int command_report(const std::string& config_dir, const std::string& results, const std::string& out) {
  const Settings settings = load_settings(config_dir);
  const auto records = existing_results(results);
  if (records.empty()) throw std::runtime_error(results + ": no records");
  fs::create_directories(out);
  print_and_report(settings, records, out, stack_bin_dir(std::string(), settings.eval));
  return 0;
}

int command_audit(const std::string& results, const std::string& episodes_dir) {
  const auto records = existing_results(results);
  if (records.empty()) throw std::runtime_error(results + ": no records");
  const std::string dir =
      episodes_dir.empty() ? (fs::path(results).parent_path() / "logs" / "episodes").string() : episodes_dir;
  std::vector<std::string> problems;
  const auto logs = read_episode_triggers(dir, problems);
  for (const std::string& p : problems) spdlog::warn("audit: {}", p);
  if (logs.empty()) throw std::runtime_error(dir + ": no readable episode logs");
  std::cout << format_audit(audit_slow_layer(records, logs));
  return 0;
}

int command_compare(const CompareArgs& args) {
  if (args.before.size() != args.after.size())
    throw std::invalid_argument(fmt::format("--before names {} runs and --after {}: one of each per draw",
                                            args.before.size(), args.after.size()));
  const Settings settings = load_settings(args.config_dir);
  std::vector<DrawPair> draws;
  for (size_t k = 0; k < args.before.size(); ++k) draws.push_back({load_run(args.before[k]), load_run(args.after[k])});
  const RunComparison comparison = compare_runs(draws, args.arm_before, args.arm_after, settings.eval.bootstrap);
  if (args.json)
    std::cout << to_json(comparison).dump(2) << "\n";
  else
    std::cout << format_comparison(comparison);
  return 0;
}

}  // namespace fsnav::eval
