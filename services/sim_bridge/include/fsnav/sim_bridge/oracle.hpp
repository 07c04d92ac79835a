#pragma once
// Ground-truth answers for the simulated VLM (docs/oracle.md), about the running episode.
#include <string>
#include <utility>
#include <vector>

#include "fsnav/common/oracle_kind.hpp"
#include "fsnav/sim_bridge/running_episode.hpp"

namespace fsnav::sim_bridge {

struct OracleQuestion {
  OracleKind kind = fsnav_msg_ORACLE_GOAL_FLOOR;
  int floor = 0;
  double x = 0, y = 0, yaw = 0;  // the frontier, the detection or the (keyframe) pose
  double from_x = 0, from_y = 0;
  std::string category;
  std::vector<std::pair<double, double>> targets;  // LineOfSight: the points asked about
};

struct OracleAnswer {
  bool ok = false;
  std::string json;  // the answer, or {"error": "..."} when !ok
};

OracleAnswer answer_oracle(const Episode& episode, const OracleQuestion& question);

}  // namespace fsnav::sim_bridge
