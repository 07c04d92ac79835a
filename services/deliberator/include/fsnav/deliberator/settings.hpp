#pragma once
// config/deliberator.yaml, validated at start.
#include <string>

#include "fsnav/common/config.hpp"

namespace fsnav::deliberator {

struct RecoverySettings {
  int same_stall_steps = 60;       // a stall trigger this soon after the last one ...
  double same_stall_radius_m = 1.0;  // ... and this close to it continues the same stall
  int forward_steps = 4;           // MOVE_FORWARD actions after turning to the heading
  double turn_deg = 30;            // one TURN_LEFT/RIGHT (the sim's action)
  double disable_radius_m = 1.0;   // DISABLE_REGION radius on exhaustion
};

struct FrontierSettings {
  int max_candidates = 4;        // nearest frontiers offered, labelled A, B, ...
  int validity_steps = 80;       // persistent-target horizon
  int one_shot_max_images = 4;   // the one_shot ablation: every candidate's view in one call
  int retrieve_items = 8;        // instances and keyframes per RETRIEVE
  int objects_per_candidate = 5; // categories named in a description
  bool text_commit_needs_view = true;  // a text-round commitment is looked at before it is followed
};

struct RescanSettings {
  int per_floor = 2;        // paper: rescan <= 2 per floor
  int montage_tiles = 8;    // paper: a montage of <= 8 keyframes
  int validity_steps = 100;
};

struct DeliberatorSettings {
  std::string proxy_address;
  std::string skills_dir;           // resolved against the config folder when relative
  std::string knowledge_graph;      // likewise
  double reload_check_s = 1.0;
  double call_timeout_s = 60;       // per model call, inside the skill's wall-clock cap
  double memory_timeout_s = 2.0;
  int retrigger_min_steps = 15;     // paper: >= 15 steps between re-triggers of a loop
  RecoverySettings recovery;
  FrontierSettings frontier;
  RescanSettings rescan;
};

// Relative paths in the file are resolved against `config_dir`.
DeliberatorSettings load_deliberator_settings(const Config& config, const std::string& config_dir);

}  // namespace fsnav::deliberator
