#pragma once
// A hand-made episode log: one 5 m × 4 m floor walled around, a straight trajectory along
// y = 2 from x = 1 to x = 4, one trigger, keyframes, a frontier and a goal instance.
#include <filesystem>
#include <string>
#include <unistd.h>

#include "fsnav/episode_log/episode_log.hpp"
#include "support/temp_dir.hpp"

namespace fsnav::map::testing {

using namespace fsnav::episode_log;

inline EpisodeLog sample_log() {
  EpisodeLog log;
  log.episode_id = "reactive_only/sample:7";
  log.arm = "reactive_only";
  log.building = "";
  log.goal_category = "chair";
  log.end = "stop";
  log.stop_reason = "no_frontier";
  log.calls = 3;
  log.triggers_fired = 1;
  log.room_types = {"kitchen", "bedroom"};
  FloorLog f;
  f.floor = 0;
  const GridTransform grid{0.0, 0.0, 0.05};
  f.occupancy = Layer<MapCell>{grid, 80, 100, {}};
  f.value = Layer<float>{grid, 80, 100, {}};
  for (int r = 0; r < 80; ++r) {
    for (int c = 0; c < 100; ++c) {
      const bool border = r < 2 || c < 2 || r >= 78 || c >= 98;
      const bool unknown = c >= 90 && !border;
      f.occupancy.cells.push_back(border ? MapCell::Obstacle : unknown ? MapCell::Unknown : MapCell::Free);
      f.value.cells.push_back(border || unknown ? kUnseenValue : static_cast<float>(c) / 100.0f);
    }
  }
  f.rooms = Layer<uint8_t>{GridTransform{0.0, 0.0, 0.4}, 10, 13, {}};
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 13; ++c) f.rooms.cells.push_back(c < 6 ? 1 : c < 11 ? 2 : 0);
  f.frontiers.push_back(LoggedFrontier{4, 4.45, 1.0, 0.42, 30});
  LoggedInstance chair;
  chair.x = 3.0;
  chair.y = 3.2;
  chair.z = 0.4;
  chair.support = 1;
  chair.best_score = 0.7f;
  chair.footprint = {{2.9, 3.1}, {3.1, 3.1}, {3.1, 3.3}, {2.9, 3.3}};
  f.goal_instances.push_back(chair);
  log.floors.push_back(f);
  for (int i = 0; i <= 12; ++i)
    log.trajectory.push_back(LoggedPose{i, 0, 1.0 + 0.25 * i, 2.0, 0.0, "frontier", "MOVE_FORWARD"});
  log.steps = static_cast<long>(log.trajectory.size());
  log.triggers.push_back(LoggedTrigger{6, "contact_stall", 0, 2.5, 2.0, 0.0});
  log.keyframes.push_back(LoggedKeyframe{1, 0, 0, 1.0, 2.0, 0.0});
  log.keyframes.push_back(LoggedKeyframe{2, 4, 0, 2.0, 2.0, 0.0});
  log.candidates.push_back(LoggedCandidate{5, 0, 3.0, 3.2, 0.4, 0.7f});
  return log;
}

using fsnav::testing::TempDir;

}  // namespace fsnav::map::testing
