#pragma once
// config/eval.yaml, validated at start: a wrong value stops fsnav-eval naming key, value
// and what is allowed.
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/eval/stats.hpp"

namespace fsnav::eval {

struct EvalConfig {
  int max_steps = 500;
  double episode_timeout_s = 900;
  double stack_ready_timeout_s = 120;
  int first_domain = 160;
  int last_domain = 230;
  std::string domain_lock_dir;     // domain-<N>.lock files: stacks sharing it never share a domain
  double presence_check_s = 1.0;   // how long to look for fsnav participants before claiming a domain
  BootstrapOptions bootstrap;
  std::string sets_cache_dir;      // where built-in sets are generated
  std::string set_episodes;        // template with {cache} and {set}
  std::string set_buildings;       // template with {cache} and {set}
  std::string stack_bin_dir;       // empty: next to fsnav-eval
  std::string gnuplot = "gnuplot";
  int maps_per_class = 2;
  std::vector<std::string> map_command;
  std::vector<std::string> map3d_command;
};

EvalConfig load_eval_config(const Config& config);

// "{cache}/{set}/episodes.jsonl" with both filled in.
std::string expand_set_path(const std::string& pattern, const std::string& cache_dir, const std::string& set);

// What is wrong with the skills the stack's deliberator would read (deliberator.yaml's
// skills_dir, relative to `config_dir`): nothing, or a sentence for the user. The deliberator
// falls back to its built-in skills for files it cannot read and says so only in its own log;
// an evaluation from a copied config folder would then measure other prompts than intended.
std::optional<std::string> skills_problem(const std::string& config_dir);

}  // namespace fsnav::eval
