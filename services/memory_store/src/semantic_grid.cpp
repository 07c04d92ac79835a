#include "fsnav/memory_store/semantic_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace fsnav::memory_store {

namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int floor_mod(int a, int b) { return a - floor_div(a, b) * b; }

void push_bounded(std::vector<KeyframeId>& ids, KeyframeId id, size_t capacity) {
  if (id == kNoKeyframe || std::find(ids.begin(), ids.end(), id) != ids.end()) return;
  if (ids.size() >= capacity) ids.erase(ids.begin());
  ids.push_back(id);
}

}  // namespace

SemanticGrid::SemanticGrid(const GridSettings& settings, size_t room_type_count)
    : settings_(settings), room_type_count_(room_type_count) {}

std::vector<int> SemanticGrid::floors() const {
  std::vector<int> out;
  for (const auto& [floor, grid] : floors_) out.push_back(floor);
  return out;
}

const SemanticGrid::FloorGrid* SemanticGrid::find_floor(int floor) const {
  const auto it = floors_.find(floor);
  return it == floors_.end() ? nullptr : &it->second;
}

const SemanticGrid::SemanticCell* SemanticGrid::find_cell(const FloorGrid& grid, const Cell& c) const {
  const auto it = grid.cells.find(key(c));
  return it == grid.cells.end() ? nullptr : &it->second;
}

template <class Visit>
void SemanticGrid::for_cells_within(const FloorGrid& grid, double x, double y, double radius_m, Visit visit) const {
  const Cell center = grid.semantic.world_to_cell(x, y);
  const int reach = static_cast<int>(std::ceil(radius_m / grid.semantic.resolution));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const Cell c{center.row + dr, center.col + dc};
      const Eigen::Vector2d mid = grid.semantic.cell_center(c);
      if (dr != 0 || dc != 0) {
        if (distance(mid.x(), mid.y(), x, y) > radius_m) continue;
      }
      visit(c, find_cell(grid, c));
    }
  }
}

int SemanticGrid::add_view(int floor, const GridTransform& occupancy, const std::vector<Cell>& footprint,
                           const std::vector<IndexedVote>& votes, const std::vector<IndexedSighting>& sightings,
                           KeyframeId keyframe) {
  auto [it, created] = floors_.try_emplace(floor);
  FloorGrid& grid = it->second;
  if (created) {
    grid.occupancy = occupancy;
    grid.semantic = occupancy.coarsened(settings_.coarsening);
  }
  const int k = settings_.coarsening;
  const uint64_t stamp = ++view_stamp_;
  // Consecutive footprint cells mostly share a semantic cell: remember the last one.
  int64_t last_key = 0;
  SemanticCell* cell = nullptr;
  for (const Cell& written : footprint) {
    const Eigen::Vector2d world = occupancy.cell_center(written);
    const Cell fine = grid.occupancy.world_to_cell(world.x(), world.y());
    const Cell coarse{floor_div(fine.row, k), floor_div(fine.col, k)};
    if (!cell || key(coarse) != last_key) {
      last_key = key(coarse);
      cell = &grid.cells[last_key];  // node-based map: the pointer survives rehashing
    }
    cell->observed_mask |= uint64_t{1} << (floor_mod(fine.row, k) * k + floor_mod(fine.col, k));
    if (cell->last_view == stamp) continue;  // views and votes count once per semantic cell
    cell->last_view = stamp;
    add_view_id(*cell, keyframe);
    if (votes.empty()) continue;
    if (cell->room_votes.empty()) cell->room_votes.assign(room_type_count_, 0.0f);
    for (const auto& vote : votes) cell->room_votes[vote.room_type] += vote.probability;
  }
  int dropped = 0;
  for (const auto& sighting : sightings) {
    if (!add_sighting(grid, sighting, keyframe)) ++dropped;
  }
  return dropped;
}

void SemanticGrid::add_view_id(SemanticCell& cell, KeyframeId keyframe) const {
  if (keyframe == kNoKeyframe || std::find(cell.views.begin(), cell.views.end(), keyframe) != cell.views.end()) return;
  const auto capacity = static_cast<size_t>(settings_.keyframe_ring);
  if (cell.views.size() < capacity) {
    cell.views.push_back(keyframe);
    return;
  }
  cell.views[cell.next_view] = keyframe;
  cell.next_view = (cell.next_view + 1) % capacity;
}

bool SemanticGrid::add_sighting(FloorGrid& grid, const IndexedSighting& s, KeyframeId keyframe) const {
  // Merge into the nearest instance of the same class within the merge radius, wherever it is anchored.
  IndexedInstance* best = nullptr;
  double best_distance = settings_.instance_merge_radius_m;
  const Cell center = grid.semantic.world_to_cell(s.x, s.y);
  const int reach = static_cast<int>(std::ceil(settings_.instance_merge_radius_m / grid.semantic.resolution));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const auto it = grid.cells.find(key(Cell{center.row + dr, center.col + dc}));
      if (it == grid.cells.end()) continue;
      for (auto& instance : it->second.instances) {
        const double d = distance(instance.x, instance.y, s.x, s.y);
        if (instance.category == s.category && d <= best_distance) {
          best = &instance;
          best_distance = d;
        }
      }
    }
  }
  if (best) {
    best->count += 1;
    const double w = 1.0 / best->count;
    best->x += w * (s.x - best->x);
    best->y += w * (s.y - best->y);
    best->z += w * (s.z - best->z);
    push_bounded(best->supports, keyframe, static_cast<size_t>(settings_.supports_per_instance));
    return true;
  }
  SemanticCell& cell = grid.cells[key(center)];
  if (cell.instances.size() >= static_cast<size_t>(settings_.instances_per_cell)) return false;
  IndexedInstance created{s.category, s.x, s.y, s.z, 1, {}};
  push_bounded(created.supports, keyframe, static_cast<size_t>(settings_.supports_per_instance));
  cell.instances.push_back(std::move(created));
  return true;
}

RoomVoteResult SemanticGrid::room_at(int floor, double x, double y, double radius_m) const {
  const FloorGrid* grid = find_floor(floor);
  if (!grid) return {};
  std::vector<float> sum;
  const SemanticCell* own = find_cell(*grid, grid->semantic.world_to_cell(x, y));
  if (own && !own->room_votes.empty()) {
    sum = own->room_votes;
  } else {
    for_cells_within(*grid, x, y, radius_m, [&](const Cell&, const SemanticCell* cell) {
      if (!cell || cell->room_votes.empty()) return;
      if (sum.empty()) sum.assign(room_type_count_, 0.0f);
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += cell->room_votes[i];
    });
  }
  if (sum.empty()) return {};
  const auto winner = std::max_element(sum.begin(), sum.end());
  float total = 0;
  for (float v : sum) total += v;
  if (total <= 0) return {};
  return RoomVoteResult{static_cast<int>(winner - sum.begin()), *winner / total};
}

std::vector<IndexedInstance> SemanticGrid::confirmed_near(int floor, double x, double y, double radius_m) const {
  std::vector<IndexedInstance> out;
  const FloorGrid* grid = find_floor(floor);
  if (!grid) return out;
  // Instances are anchored where first seen and may have drifted by up to the merge radius.
  for_cells_within(*grid, x, y, radius_m + settings_.instance_merge_radius_m,
                   [&](const Cell&, const SemanticCell* cell) {
                     if (!cell) return;
                     for (const auto& instance : cell->instances) {
                       if (instance.count >= static_cast<uint32_t>(settings_.confirm_sightings) &&
                           distance(instance.x, instance.y, x, y) <= radius_m) {
                         out.push_back(instance);
                       }
                     }
                   });
  std::sort(out.begin(), out.end(), [&](const IndexedInstance& a, const IndexedInstance& b) {
    return distance(a.x, a.y, x, y) < distance(b.x, b.y, x, y);
  });
  return out;
}

std::vector<IndexedInstance> SemanticGrid::confirmed_on(int floor) const {
  std::vector<IndexedInstance> out;
  const FloorGrid* grid = find_floor(floor);
  if (!grid) return out;
  for (const auto& [k, cell] : grid->cells) {
    for (const auto& instance : cell.instances) {
      if (instance.count >= static_cast<uint32_t>(settings_.confirm_sightings)) out.push_back(instance);
    }
  }
  // Best supported first; position breaks ties so the order does not depend on hashing.
  std::sort(out.begin(), out.end(), [](const IndexedInstance& a, const IndexedInstance& b) {
    if (a.count != b.count) return a.count > b.count;
    return a.x != b.x ? a.x < b.x : a.y < b.y;
  });
  return out;
}

float SemanticGrid::coverage(int floor, double x, double y, double radius_m) const {
  const FloorGrid* grid = find_floor(floor);
  if (!grid) return 0.0f;
  int seen = 0;
  int cells = 0;
  for_cells_within(*grid, x, y, radius_m, [&](const Cell&, const SemanticCell* cell) {
    ++cells;
    if (cell) seen += std::popcount(cell->observed_mask);
  });
  const int per_cell = settings_.coarsening * settings_.coarsening;
  return cells == 0 ? 0.0f : static_cast<float>(seen) / static_cast<float>(cells * per_cell);
}

std::vector<KeyframeId> SemanticGrid::footprint_views(int floor, double x, double y, int ring) const {
  std::vector<KeyframeId> out;
  const FloorGrid* grid = find_floor(floor);
  if (!grid) return out;
  const Cell center = grid->semantic.world_to_cell(x, y);
  for (int dr = -ring; dr <= ring; ++dr) {
    for (int dc = -ring; dc <= ring; ++dc) {
      const SemanticCell* cell = find_cell(*grid, Cell{center.row + dr, center.col + dc});
      if (!cell) continue;
      for (KeyframeId id : cell->views) {
        if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
      }
    }
  }
  return out;
}

FloorGridStats SemanticGrid::floor_stats(int floor) const {
  FloorGridStats stats;
  const FloorGrid* grid = find_floor(floor);
  if (!grid) return stats;
  size_t seen = 0;
  for (const auto& [k, cell] : grid->cells) {
    seen += static_cast<size_t>(std::popcount(cell.observed_mask));
    if (cell.room_votes.empty()) continue;
    const auto winner = std::max_element(cell.room_votes.begin(), cell.room_votes.end());
    if (*winner > 0) stats.cells_per_room[static_cast<int>(winner - cell.room_votes.begin())] += 1;
  }
  stats.explored_m2 = static_cast<double>(seen) * grid->occupancy.resolution * grid->occupancy.resolution;
  return stats;
}

size_t SemanticGrid::cell_count() const {
  size_t n = 0;
  for (const auto& [floor, grid] : floors_) n += grid.cells.size();
  return n;
}

size_t SemanticGrid::approximate_bytes() const {
  size_t bytes = 0;
  for (const auto& [floor, grid] : floors_) {
    // Hash node + bucket per cell, then what each cell owns.
    bytes += grid.cells.bucket_count() * sizeof(void*);
    for (const auto& [k, cell] : grid.cells) {
      bytes += sizeof(k) + sizeof(cell) + 2 * sizeof(void*);
      bytes += cell.room_votes.capacity() * sizeof(float) + cell.views.capacity() * sizeof(KeyframeId);
      for (const auto& instance : cell.instances) {
        bytes += sizeof(instance) + instance.supports.capacity() * sizeof(KeyframeId);
      }
    }
  }
  return bytes;
}

}  // namespace fsnav::memory_store
