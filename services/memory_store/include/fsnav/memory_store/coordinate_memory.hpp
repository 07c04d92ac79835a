#pragma once
// The coordinate-anchored memory of one episode: the semantic grid (abstract tier) and the
// keyframe store (literal tier), their validated writes, and every read the deliberator uses.
// Single-threaded: the service calls it from its one DDS dispatch loop.
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/common/jpeg_decoder.hpp"
#include "fsnav/memory_store/keyframe_store.hpp"
#include "fsnav/memory_store/memory_config.hpp"
#include "fsnav/memory_store/records.hpp"
#include "fsnav/memory_store/semantic_grid.hpp"
#include "fsnav/memory_store/view_ranking.hpp"
#include "fsnav/voxel_map/voxel_map.hpp"

namespace fsnav::memory_store {

enum class QueryStatus { Ok, Empty, Invalid, Disabled };
// The recall ladder, in order.
enum class RecallRung { ExactFootprint, RelaxedFootprint, DiscoveryFrame, Empty };

const char* to_string(RecallRung rung);

struct Instance {
  std::string category;
  double x = 0;
  double y = 0;
  double z = 0;
  uint32_t count = 0;
  std::vector<KeyframeId> supports;
};

struct RoomEstimate {
  std::string room_type;  // empty: unknown
  float confidence = 0;
};

struct RetrievalQuery {
  int floor = 0;
  double x = 0;
  double y = 0;
  KeyframeId discovery_keyframe = kNoKeyframe;  // the frontier's discovery frame, 0 = none
  int max_keyframes = 0;                        // 0 = the configured default
};

struct Retrieval {
  QueryStatus status = QueryStatus::Empty;
  std::string message;
  RecallRung rung = RecallRung::Empty;
  RoomEstimate room;
  float coverage = 0;
  std::vector<Instance> instances;  // confirmed, nearest first
  std::vector<RankedView> keyframes;
};

struct ViewRecall {
  QueryStatus status = QueryStatus::Empty;
  std::string message;
  const KeyframeRecord* keyframe = nullptr;  // valid until the next write
};

struct Montage {
  QueryStatus status = QueryStatus::Empty;
  std::string message;
  std::vector<uint8_t> jpeg;
  std::vector<KeyframeId> tiles;  // keyframe of tile 1, 2, ...
};

// A hole in a floor's plane the 3-D map saw through: a stairwell down from that floor.
struct StairOpening {
  double x = 0;
  double y = 0;
  double area_m2 = 0;  // the part of it seen through
};

struct FloorSummary {
  int floor = 0;
  std::vector<std::string> rooms_seen;  // most cells first
  std::vector<Instance> confirmed_objects;
  double explored_m2 = 0;
  size_t keyframes = 0;
  // From the 3-D map (docs/memory.md "Floors in 3-D"); 0 and none for a floor without keyframes.
  double plane_z = 0;      // the floor's height: the median pose z of its keyframes
  double explored_m3 = 0;  // known voxels from this floor's plane up to the plane above
  std::vector<StairOpening> stair_openings;
};

struct FloorSummaries {
  QueryStatus status = QueryStatus::Empty;
  std::string message;
  std::vector<FloorSummary> floors;
};

struct StepContext {
  QueryStatus status = QueryStatus::Empty;
  std::string text;
};

class CoordinateMemory {
 public:
  explicit CoordinateMemory(MemoryConfig config);

  // Forgets everything (a new episode). `semantic_grid` false is the "w/o Semantic Grid" arm,
  // `occlusion_check` false the "w/o Occlusion Check" arm (the check also needs
  // retrieval.occlusion_check in the config).
  void reset(bool semantic_grid, bool occlusion_check = true);
  bool occlusion_check_enabled() const { return occlusion_check_enabled_; }
  bool semantic_grid_enabled() const { return semantic_grid_enabled_; }

  // Each write is validated whole; a rejected write changes nothing.
  WriteOutcome add_keyframe(KeyframeRecord keyframe);
  WriteOutcome add_observation(const ObservationRecord& observation);

  Retrieval retrieve(const RetrievalQuery& query) const;
  ViewRecall recall_view(KeyframeId id) const;
  Montage montage(int floor, int max_tiles) const;
  // One floor, or every floor seen when `floor` is negative.
  FloorSummaries floor_summaries(int floor) const;
  // Text about the floor's keyframes nearest (x, y), one line per keyframe in step order.
  StepContext step_context(int floor, double x, double y) const;

  // The back-filled room label of a keyframe: the grid's current winning vote at its position.
  RoomEstimate room_label(const KeyframeRecord& keyframe) const;

  const MemoryConfig& config() const { return config_; }
  const KeyframeStore& keyframes() const { return store_; }
  const SemanticGrid& grid() const { return grid_; }
  // The episode's 3-D map, built from keyframe depth (docs/memory.md "The 3-D map").
  const voxel_map::VoxelMap& map() const { return map_; }
  // Whether keyframe `k`'s camera sees (x, y) through the 3-D map (RetrievalSettings::occlusion_check).
  bool sees(const KeyframeRecord& k, double x, double y) const;
  size_t dropped_sightings() const { return dropped_sightings_; }
  size_t approximate_bytes() const {
    return grid_.approximate_bytes() + store_.approximate_bytes() + map_.approximate_bytes();
  }

 private:
  WriteOutcome validate(const KeyframeRecord& keyframe);
  WriteOutcome validate(const ObservationRecord& observation) const;
  WriteOutcome validate_floor(int floor) const;
  WriteOutcome validate_depth(const KeyframeDepth& depth) const;
  void insert_depth(KeyframeRecord& keyframe);
  WriteOutcome validate_sightings(const std::vector<Sighting>& sightings, const char* field) const;
  void add_3d_view(std::vector<FloorSummary>& floors) const;
  bool floor_seen(int floor) const;
  bool floor_in_range(int floor) const;
  std::string floor_problem(int floor) const;
  void recall_ladder(const RetrievalQuery& query, const std::vector<KeyframeId>& instance_views,
                     Retrieval& out) const;
  Instance named(const IndexedInstance& instance) const;

  MemoryConfig config_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, int> room_index_;
  SemanticGrid grid_;
  KeyframeStore store_;
  voxel_map::VoxelMap map_;
  // A keyframe's thumbnail is decoded to be checked (decode_image's outcome, through TurboJPEG
  // into a buffer kept from one keyframe to the next).
  std::unique_ptr<JpegDecoder> jpeg_decoder_ = std::make_unique<JpegDecoder>();
  Image thumbnail_;
  bool semantic_grid_enabled_ = true;
  bool occlusion_check_enabled_ = true;  // this episode's: config and arm
  size_t dropped_sightings_ = 0;
};

}  // namespace fsnav::memory_store
