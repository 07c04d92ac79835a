#pragma once
// Each episode's 3-D map into its episode log: <episode log dir>/<episode>/map3d.bt (OctoMap's
// binary format, episode_log::kMap3dFile), beside the reactive base's files of the same
// episode. Written once per episode, when the memory leaves it (a new episode, or shutdown).
#include <string>

#include "fsnav/common/expected.hpp"
#include "fsnav/voxel_map/voxel_map.hpp"

namespace fsnav::memory_store {

class MapArchive {
 public:
  // `root`: the episode log directory (episode_log::prepare_episode_log_dir); empty: off.
  explicit MapArchive(std::string root) : root_(std::move(root)) {}

  bool enabled() const { return !root_.empty(); }
  // Writes the file (through a temporary, so a reader never sees half of it); returns its path,
  // or an error naming the file.
  Expected<std::string, std::string> save(const std::string& episode_id, const voxel_map::VoxelMap& map) const;

 private:
  std::string root_;
};

}  // namespace fsnav::memory_store
