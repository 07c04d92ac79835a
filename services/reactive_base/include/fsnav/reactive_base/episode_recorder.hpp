#pragma once
// Collects what the episode log needs while an episode runs (cheap appends per step) and
// takes the snapshot of the base's maps once, at episode end.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fsnav/episode_log/episode_log.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"

namespace fsnav::reactive_base {

struct EpisodeLogHeader {
  std::string episode_id;
  std::string arm;
  std::string building;
  std::string goal_category;
};

class EpisodeRecorder {
 public:
  // `semantic_block`: occupancy cells per side of a semantic block (config memory.semantic_block).
  EpisodeRecorder(EpisodeLogHeader header, int semantic_block);

  void record(long step, const PerceptionOutput& out);
  void record(const Decision& decision);
  // The log of the episode so far with the base's final maps, frontiers and objects;
  // `end` says what closed it ("stop", "new_episode", "shutdown").
  episode_log::EpisodeLog finish(const ReactiveBase& base, const std::string& end) const;

 private:
  // Summed room probabilities of one semantic block, indexed like room_types_.
  using RoomVotes = std::vector<float>;
  using BlockKey = std::pair<int, int>;  // (block row, block col) in the floor's full grid

  size_t room_index(const std::string& room_type);
  episode_log::FloorLog floor_log(const FloorState& floor) const;
  episode_log::Layer<uint8_t> room_layer(int floor, const CellBounds& cells, const GridTransform& grid) const;

  EpisodeLogHeader header_;
  int semantic_block_;
  std::vector<episode_log::LoggedPose> trajectory_;
  std::vector<episode_log::LoggedKeyframe> keyframes_;
  std::vector<episode_log::LoggedCandidate> candidates_;
  std::vector<std::string> room_types_;
  std::map<int, std::map<BlockKey, RoomVotes>> room_votes_;  // per floor
  StopReason stop_reason_ = StopReason::None;
  SlowLayerCounters counters_;
};

}  // namespace fsnav::reactive_base
