// bench_stack: the stack's throughput (issue 16's figure). Starts fresh stacks through each
// stack's own fsnav-eval (its binaries, its configuration), K shards side by side, runs the
// episodes under the arms, and prints per stack the aggregate env steps/s and the CPU ms per
// env step of each service, from /proc (utime + stime over the run / env steps). With
// --baseline-bin-dir it runs a baseline stack from those binaries on the same episodes
// afterwards and prints the ratio of steps/s.
//
//   bench_stack --episodes FILE.jsonl --buildings DIR [--benchmark NAME] [--limit 40]
//               [--arms full,reactive_only] [--seed 7] [--shards 2] [--out DIR]
//               [--bin-dir DIR] [--config-dir config] [--name current]
//               [--baseline-bin-dir DIR [--baseline-config-dir DIR] [--baseline-name baseline]]
//
// A built-in set is made once by `sim_bridge --make-set hm3d-like --cache cache/sets --config
// config/sets.yaml` (any `fsnav-eval run --set hm3d-like` has done it); the baseline reads the
// same files, so both stacks run the same episodes.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/common/command_line.hpp"
#include "fsnav/common/process.hpp"
#include "process_cpu.hpp"

namespace {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

struct StackSpec {
  std::string name;
  std::string bin_dir;
  std::string config_dir;
};

struct Options {
  std::string episodes, buildings, benchmark = "bench", arms = "full,reactive_only";
  long limit = 40;
  long seed = 7;
  int shards = 2;
  fs::path out = "bench-stack-out";
  StackSpec current;
  std::optional<StackSpec> baseline;
};

const std::vector<fsnav::Flag> kFlags{
    {"--episodes", "FILE.jsonl", "the episodes (fsnav-episodes/1), e.g. cache/sets/hm3d-like/episodes.jsonl"},
    {"--buildings", "DIR", "their buildings, e.g. cache/sets/hm3d-like"},
    {"--benchmark", "NAME", "the records' label (default bench)"},
    {"--limit", "N", "episodes per stack (default 40)"},
    {"--arms", "A,B", "arms (default full,reactive_only)"},
    {"--seed", "S", "the run's seed (default 7)"},
    {"--shards", "K", "shards side by side per stack (default 2)"},
    {"--out", "DIR", "results and logs, one folder per stack, emptied first (default bench-stack-out)"},
    {"--bin-dir", "DIR", "the stack's binaries (default: beside bench_stack)"},
    {"--config-dir", "DIR", "the stack's configuration (default config)"},
    {"--name", "NAME", "the stack's name in the output (default current)"},
    {"--baseline-bin-dir", "DIR", "a baseline stack's binaries, run on the same episodes"},
    {"--baseline-config-dir", "DIR", "the baseline's configuration (default: --config-dir)"},
    {"--baseline-name", "NAME", "its name in the output (default baseline)"}};

Options parse(int argc, char** argv) {
  const auto line = fsnav::CommandLine::parse(kFlags, argc, argv);
  if (line.help()) {
    std::cout << fsnav::usage_text("bench_stack", kFlags);
    std::exit(0);
  }
  Options o;
  if (!line.has("--episodes") || !line.has("--buildings"))
    throw fsnav::CommandLineError("--episodes FILE.jsonl and --buildings DIR are required");
  o.episodes = fs::absolute(*line.value("--episodes")).string();
  o.buildings = fs::absolute(*line.value("--buildings")).string();
  o.benchmark = line.value_or("--benchmark", o.benchmark);
  o.limit = static_cast<long>(line.integer("--limit", 1, 1000000).value_or(o.limit));
  o.arms = line.value_or("--arms", o.arms);
  o.seed = static_cast<long>(line.integer("--seed", 0, 1L << 40).value_or(o.seed));
  o.shards = static_cast<int>(line.integer("--shards", 1, 16).value_or(o.shards));
  o.out = fs::absolute(line.value_or("--out", o.out.string()));
  const std::string config_dir = line.value_or("--config-dir", "config");
  o.current = {line.value_or("--name", "current"),
               line.value_or("--bin-dir", fs::path(fsnav::sibling_executable("x")).parent_path().string()), config_dir};
  if (line.has("--baseline-bin-dir"))
    o.baseline = StackSpec{line.value_or("--baseline-name", "baseline"), *line.value("--baseline-bin-dir"),
                           line.value_or("--baseline-config-dir", config_dir)};
  else if (line.has("--baseline-config-dir") || line.has("--baseline-name"))
    throw fsnav::CommandLineError("--baseline-config-dir and --baseline-name need --baseline-bin-dir");
  if (o.baseline && o.baseline->name == o.current.name)
    throw fsnav::CommandLineError("--name and --baseline-name are both " + o.current.name);
  for (const StackSpec* s : {&o.current, o.baseline ? &*o.baseline : nullptr}) {
    if (!s) continue;
    if (!fs::exists(fs::path(s->bin_dir) / "fsnav-eval"))
      throw fsnav::CommandLineError(s->bin_dir + " holds no fsnav-eval (the " + s->name + " stack's binaries)");
    if (!fs::exists(fs::path(s->config_dir) / "eval.yaml"))
      throw fsnav::CommandLineError(s->config_dir + " holds no eval.yaml (the " + s->name + " stack's configuration)");
  }
  return o;
}

struct StackFigures {
  long steps = 0;
  long episodes = 0;
  long errors = 0;
  double wall_s = 0;
  std::map<std::string, double> cpu_ms;  // by service label
};

// Sums the env steps of a shard's records; error lines count apart.
void add_records(const fs::path& results, StackFigures& figures) {
  std::ifstream in(results);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded()) continue;
    ++figures.episodes;
    if (!record.value("error", std::string()).empty()) ++figures.errors;
    else figures.steps += record.value("steps", 0L);
  }
}

fsnav::ProcessSpec shard_command(const Options& o, const StackSpec& stack, int shard, const fs::path& dir) {
  fsnav::ProcessSpec spec;
  spec.program = (fs::path(stack.bin_dir) / "fsnav-eval").string();
  spec.args = {"run",          "--episodes",  o.episodes,  "--buildings", o.buildings,
               "--benchmark",  o.benchmark,   "--limit",   std::to_string(o.limit),
               "--seed",       std::to_string(o.seed),     "--arms",      o.arms,
               "--shard",      std::to_string(shard) + "/" + std::to_string(o.shards),
               "--out",        dir.string(),  "--stack-bin-dir", stack.bin_dir,
               "--config-dir", stack.config_dir};
  spec.stdout_file = (dir / "eval.log").string();
  spec.stderr_file = spec.stdout_file;
  return spec;
}

StackFigures run_stack(const Options& o, const StackSpec& stack) {
  const fs::path stack_dir = o.out / stack.name;
  fs::remove_all(stack_dir);  // a fresh run, never a resumed one
  std::vector<fsnav::Process> shards;
  std::vector<pid_t> roots;
  const auto started = SteadyClock::now();
  for (int k = 0; k < o.shards; ++k) {
    const fs::path dir = stack_dir / ("shard-" + std::to_string(k));
    fs::create_directories(dir);
    shards.emplace_back(shard_command(o, stack, k, dir));
    roots.push_back(shards.back().pid());
  }
  std::cerr << "bench_stack: " << stack.name << ": " << o.limit << " episodes x " << o.arms << " in " << o.shards << " shards"
            << " (" << stack.bin_dir << ", " << stack.config_dir << "), logs in " << stack_dir.string() << "\n";
  fsnav::bench::ServiceCpuSampler sampler(roots);
  // The run ends when the last service is gone (the shards' reports after it are not timed).
  auto last_alive = started;
  for (bool running = true; running;) {
    if (sampler.sample() > 0) last_alive = SteadyClock::now();
    running = false;
    for (auto& shard : shards) running = shard.running() || running;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  StackFigures figures;
  figures.wall_s = std::chrono::duration<double>(last_alive - started).count();
  figures.cpu_ms = sampler.cpu_ms();
  for (int k = 0; k < o.shards; ++k) {
    const auto status = shards[static_cast<size_t>(k)].exit_status();
    if (!status || *status != 0)
      std::cerr << "bench_stack: " << stack.name << " shard " << k << " exited with status " << status.value_or(-1)
                << " (" << (stack_dir / ("shard-" + std::to_string(k)) / "eval.log").string() << ")\n";
    add_records(stack_dir / ("shard-" + std::to_string(k)) / "episodes.jsonl", figures);
  }
  return figures;
}

double steps_per_s(const StackFigures& f) { return f.wall_s > 0 ? static_cast<double>(f.steps) / f.wall_s : 0; }

void print_stack(const std::string& name, const StackFigures& f) {
  const double steps = static_cast<double>(std::max(1L, f.steps));
  double total = 0;
  for (const auto& [label, ms] : f.cpu_ms) total += ms;
  std::printf("stack=%s steps_per_s=%.1f cpu_ms_per_step=%.2f", name.c_str(), steps_per_s(f), total / steps);
  for (const auto& s : fsnav::bench::kServices) std::printf(" %s=%.2f", s.label, f.cpu_ms.at(s.label) / steps);
  std::printf("\n");
  std::fprintf(stderr, "bench_stack: %s: %ld episode runs (%ld errors), %ld env steps in %.1f s\n", name.c_str(),
               f.episodes, f.errors, f.steps, f.wall_s);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const fsnav::CommandLineError& e) {
    std::cerr << "bench_stack: " << e.what() << "\n";
    return fsnav::kUsageExitStatus;
  }
  const StackFigures current = run_stack(options, options.current);
  print_stack(options.current.name, current);
  if (!options.baseline) return current.errors == 0 ? 0 : 1;
  const StackFigures baseline = run_stack(options, *options.baseline);
  print_stack(options.baseline->name, baseline);
  std::printf("speedup=%.2f\n", steps_per_s(baseline) > 0 ? steps_per_s(current) / steps_per_s(baseline) : 0.0);
  return current.errors == 0 && baseline.errors == 0 ? 0 : 1;
}
