#pragma once
// Arms: named sets of the ablation switches of DESIGN.md §4, loaded from config/arms.yaml.
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"

namespace fsnav::eval {

enum class FrontierChoice { DeliberateFar, Argmax, DeliberateAll };  // IDL order
enum class EvidenceMode { Adaptive, OneShot };                        // IDL order

struct Ablation {
  FrontierChoice frontier_choice = FrontierChoice::DeliberateFar;
  EvidenceMode evidence = EvidenceMode::Adaptive;
  bool semantic_grid = true;
  bool rescan = true;
  bool slow_layer = true;  // false = reactive_only: no gate, no deliberator
  bool occlusion_check = true;  // false = no_occlusion_check: recall ignores the memory's 3-D map
};

struct Arm {
  std::string name;
  std::string label;  // as the report's tables print it
  Ablation ablation;
};

struct ArmCatalog {
  std::vector<Arm> arms;               // in file order
  std::vector<std::string> default_arms;
};

// Throws ConfigError naming the file, key, value and what is allowed.
ArmCatalog load_arms(const Config& config);
// The arms named in a comma-separated list (empty: the catalog's default), in the catalog's
// order. Throws ConfigError naming an unknown arm and the known ones.
std::vector<Arm> select_arms(const ArmCatalog& catalog, const std::string& names);
const Arm* find_arm(const ArmCatalog& catalog, const std::string& name);

std::vector<std::string> split_list(const std::string& text);

}  // namespace fsnav::eval
