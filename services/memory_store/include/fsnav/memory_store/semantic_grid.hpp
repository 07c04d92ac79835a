#pragma once
// The semantic grid: per floor, cells Π(x) = ⌊Π_px(x)/8⌋ of the floor's own occupancy
// transform, each holding an accumulated room-vote histogram, a bounded ring of the keyframes
// whose view covered it, which of its occupancy cells were seen, and object instances.
// Categories and room types are indices into the configured lists (CoordinateMemory maps names).
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

#include "fsnav/common/geometry.hpp"
#include "fsnav/memory_store/memory_config.hpp"
#include "fsnav/memory_store/records.hpp"

namespace fsnav::memory_store {

struct IndexedVote {
  int room_type = 0;
  float probability = 0;
};

struct IndexedSighting {
  int category = 0;
  double x = 0;
  double y = 0;
  double z = 0;
};

struct IndexedInstance {
  int category = 0;
  double x = 0;  // running mean of the sightings
  double y = 0;
  double z = 0;
  uint32_t count = 0;
  std::vector<KeyframeId> supports;  // bounded, newest replace oldest
};

struct RoomVoteResult {
  int room_type = -1;  // -1: no votes in reach
  float confidence = 0;  // the winner's share of all votes
};

struct FloorGridStats {
  std::map<int, int> cells_per_room;  // room type -> cells it wins
  double explored_m2 = 0;
};

class SemanticGrid {
 public:
  SemanticGrid(const GridSettings& settings, size_t room_type_count);

  // Applies one (validated) view. The first transform seen on a floor anchors its cells;
  // later views are mapped through world coordinates, so a grid that grows keeps its cells.
  // Returns the number of sightings dropped because their cell was full.
  int add_view(int floor, const GridTransform& occupancy, const std::vector<Cell>& footprint,
               const std::vector<IndexedVote>& votes, const std::vector<IndexedSighting>& sightings,
               KeyframeId keyframe);

  bool has_floor(int floor) const { return floors_.count(floor) > 0; }
  std::vector<int> floors() const;

  // The cell's votes, or when it has none the summed votes of cells within `radius_m`.
  RoomVoteResult room_at(int floor, double x, double y, double radius_m) const;
  // Confirmed instances within `radius_m`, nearest first.
  std::vector<IndexedInstance> confirmed_near(int floor, double x, double y, double radius_m) const;
  std::vector<IndexedInstance> confirmed_on(int floor) const;
  // Seen fraction of the occupancy cells within `radius_m` (0 on an unseen floor).
  float coverage(int floor, double x, double y, double radius_m) const;
  // Keyframe ids of the cells within `ring` cells (Chebyshev) of the query's cell; 0 = the cell only.
  std::vector<KeyframeId> footprint_views(int floor, double x, double y, int ring) const;
  FloorGridStats floor_stats(int floor) const;

  size_t cell_count() const;
  size_t approximate_bytes() const;
  void clear() { floors_.clear(); }

 private:
  struct SemanticCell {
    std::vector<float> room_votes;  // empty until the first vote, then one entry per room type
    uint64_t observed_mask = 0;     // bit (r·k + c): occupancy cell (r, c) of the k×k block was seen
    std::vector<KeyframeId> views;  // ring of at most keyframe_ring ids
    size_t next_view = 0;           // ring slot to overwrite once full
    uint64_t last_view = 0;         // stamp of the last view that touched the cell
    std::vector<IndexedInstance> instances;
  };
  struct FloorGrid {
    GridTransform occupancy;  // anchor transform (5 cm)
    GridTransform semantic;   // coarsened by `coarsening`
    std::unordered_map<int64_t, SemanticCell> cells;
  };

  static int64_t key(const Cell& c) { return (static_cast<int64_t>(c.row) << 32) ^ static_cast<uint32_t>(c.col); }
  const SemanticCell* find_cell(const FloorGrid& grid, const Cell& c) const;
  const FloorGrid* find_floor(int floor) const;
  template <class Visit>
  void for_cells_within(const FloorGrid& grid, double x, double y, double radius_m, Visit visit) const;
  void add_view_id(SemanticCell& cell, KeyframeId keyframe) const;
  bool add_sighting(FloorGrid& grid, const IndexedSighting& sighting, KeyframeId keyframe) const;

  GridSettings settings_;
  size_t room_type_count_;
  std::map<int, FloorGrid> floors_;
  uint64_t view_stamp_ = 0;  // one per add_view
};

}  // namespace fsnav::memory_store
