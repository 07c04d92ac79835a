#include "fsnav/reactive_base/episode_recorder.hpp"

#include <algorithm>
#include <set>

namespace fsnav::reactive_base {
namespace {

constexpr int kCropMarginCells = 20;       // 1 m of context around the explored area at 5 cm
constexpr size_t kMaxFootprintPoints = 64;  // per logged instance

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::GoalReached: return "goal_reached";
    case StopReason::NoFrontier: return "no_frontier";
    case StopReason::None: return "none";
  }
  return "none";
}

episode_log::LoggedInstance logged(const ObjectInstance& instance) {
  episode_log::LoggedInstance out;
  out.x = instance.centroid.x();
  out.y = instance.centroid.y();
  out.z = instance.centroid.z();
  out.support = instance.support;
  out.confirmed = instance.confirmed;
  out.best_score = instance.best_score;
  const size_t stride = std::max<size_t>(1, (instance.footprint.size() + kMaxFootprintPoints - 1) / kMaxFootprintPoints);
  for (size_t i = 0; i < instance.footprint.size(); i += stride)
    out.footprint.emplace_back(instance.footprint[i].x(), instance.footprint[i].y());
  return out;
}

episode_log::LoggedTrigger logged(const TriggerOutcome& t) {
  episode_log::LoggedTrigger out;
  out.step = t.step;
  out.kind = to_string(t.kind);
  out.floor = t.floor;
  out.x = t.pose.x, out.y = t.pose.y, out.yaw = t.pose.yaw;
  out.resolution = to_string(t.resolution);
  if (t.resolution == TriggerResolution::Fallback) out.fallback = to_string(t.fallback);
  out.base_choice = t.base_choice;
  out.model_choice = t.model_choice;
  out.base_value = t.base_value;
  out.model_value = t.model_value;
  out.calls = t.calls;
  out.image_calls = t.image_calls;
  out.think_s = t.think_s;
  return out;
}

std::vector<episode_log::LoggedInstance> logged(const std::vector<ObjectInstance>& instances) {
  std::vector<episode_log::LoggedInstance> out;
  for (const ObjectInstance& i : instances) out.push_back(logged(i));
  return out;
}

GridTransform cropped(const GridTransform& grid, const CellBounds& b) {
  return GridTransform{grid.origin_x + b.col_min * grid.resolution, grid.origin_y + b.row_min * grid.resolution,
                       grid.resolution};
}

}  // namespace

EpisodeRecorder::EpisodeRecorder(EpisodeLogHeader header, int semantic_block)
    : header_(std::move(header)), semantic_block_(std::max(1, semantic_block)) {}

size_t EpisodeRecorder::room_index(const std::string& room_type) {
  auto it = std::find(room_types_.begin(), room_types_.end(), room_type);
  if (it != room_types_.end()) return static_cast<size_t>(it - room_types_.begin());
  room_types_.push_back(room_type);
  return room_types_.size() - 1;
}

void EpisodeRecorder::record(long step, const PerceptionOutput& out) {
  for (const KeyframeWrite& k : out.keyframes)
    keyframes_.push_back(episode_log::LoggedKeyframe{k.keyframe_id, k.step, k.floor, k.pose.x, k.pose.y, k.pose.yaw});
  for (const GateCandidate& c : out.gate_requests)
    candidates_.push_back(episode_log::LoggedCandidate{step, c.floor, c.x, c.y, c.z, c.detection.score});
  for (const SemanticWrite& s : out.semantics) {
    if (s.room_probabilities.empty()) continue;
    std::vector<size_t> index;
    for (const RoomProbability& p : s.room_probabilities) index.push_back(room_index(p.room_type));
    auto& votes = room_votes_[s.floor];
    for (const CellRef& cell : s.footprint) {
      RoomVotes& v = votes[{cell.row / semantic_block_, cell.col / semantic_block_}];
      v.resize(room_types_.size(), 0.0f);
      for (size_t i = 0; i < index.size(); ++i) v[index[i]] += s.room_probabilities[i].probability;
    }
  }
}

void EpisodeRecorder::record(const Decision& decision) {
  const StepTraceOut& t = decision.trace;
  trajectory_.push_back(
      episode_log::LoggedPose{t.step, t.floor, t.pose.x, t.pose.y, t.pose.yaw, to_string(t.mode), to_string(t.action),
                              t.pose.z});
  stop_reason_ = decision.stop_reason;
  counters_ = decision.counters;
}

episode_log::Layer<uint8_t> EpisodeRecorder::room_layer(int floor, const CellBounds& cells, const GridTransform& grid) const {
  auto votes = room_votes_.find(floor);
  if (votes == room_votes_.end()) return {};
  const CellBounds blocks{cells.row_min / semantic_block_, cells.row_max / semantic_block_,
                          cells.col_min / semantic_block_, cells.col_max / semantic_block_};
  episode_log::Layer<uint8_t> layer;
  layer.grid = GridTransform{grid.origin_x + blocks.col_min * semantic_block_ * grid.resolution,
                             grid.origin_y + blocks.row_min * semantic_block_ * grid.resolution,
                             grid.resolution * semantic_block_};
  layer.rows = blocks.row_max - blocks.row_min + 1;
  layer.cols = blocks.col_max - blocks.col_min + 1;
  layer.cells.assign(static_cast<size_t>(layer.rows) * layer.cols, 0);
  for (const auto& [key, v] : votes->second) {
    const int r = key.first - blocks.row_min, c = key.second - blocks.col_min;
    if (r < 0 || c < 0 || r >= layer.rows || c >= layer.cols) continue;
    const auto best = std::max_element(v.begin(), v.end());
    if (best != v.end() && *best > 0) layer.cells[static_cast<size_t>(r) * layer.cols + c] =
        static_cast<uint8_t>(1 + (best - v.begin()));
  }
  return layer;
}

episode_log::FloorLog EpisodeRecorder::floor_log(const FloorState& floor) const {
  const OccupancyMap& map = floor.occupancy;
  CellBounds bounds = map.explored_bounds();
  for (const episode_log::LoggedPose& p : trajectory_) {
    const Cell c = map.transform().world_to_cell(p.x, p.y);
    if (p.floor == floor.index && map.contains(c)) bounds.include(c);
  }
  if (bounds.empty()) bounds.include(Cell{map.rows() / 2, map.cols() / 2});
  bounds = bounds.grown(kCropMarginCells, map.rows(), map.cols());

  episode_log::FloorLog out;
  out.floor = floor.index;
  const GridTransform grid = cropped(map.transform(), bounds);
  const int rows = bounds.row_max - bounds.row_min + 1, cols = bounds.col_max - bounds.col_min + 1;
  out.occupancy = episode_log::Layer<episode_log::MapCell>{grid, rows, cols, {}};
  out.value = episode_log::Layer<float>{grid, rows, cols, {}};
  out.occupancy.cells.reserve(static_cast<size_t>(rows) * cols);
  out.value.cells.reserve(static_cast<size_t>(rows) * cols);
  for (int r = bounds.row_min; r <= bounds.row_max; ++r) {
    for (int c = bounds.col_min; c <= bounds.col_max; ++c) {
      const Cell cell{r, c};
      out.occupancy.cells.push_back(static_cast<episode_log::MapCell>(map.state(cell)));
      const FusedValue v = floor.values.at(cell);
      out.value.cells.push_back(v.confidence > 0 ? v.value : episode_log::kUnseenValue);
    }
  }
  out.rooms = room_layer(floor.index, bounds, map.transform());
  for (const Frontier& f : floor.frontiers)
    out.frontiers.push_back(episode_log::LoggedFrontier{f.id, f.waypoint.x(), f.waypoint.y(), f.value, f.size_cells});
  out.goal_instances = logged(floor.goals.instances());
  out.stairs = logged(floor.stairs_seen.instances());
  return out;
}

episode_log::EpisodeLog EpisodeRecorder::finish(const ReactiveBase& base, const std::string& end) const {
  episode_log::EpisodeLog log;
  log.episode_id = header_.episode_id;
  log.arm = header_.arm;
  log.building = header_.building;
  log.goal_category = header_.goal_category;
  log.end = end;
  log.stop_reason = stop_reason_name(stop_reason_);
  log.steps = static_cast<long>(trajectory_.size());
  log.calls = counters_.calls;
  log.triggers_fired = counters_.triggers;
  log.fallbacks = counters_.fallbacks;
  log.room_types = room_types_;
  log.trajectory = trajectory_;
  for (const TriggerOutcome& t : base.trigger_outcomes()) log.triggers.push_back(logged(t));
  log.keyframes = keyframes_;
  log.candidates = candidates_;
  std::set<int> floors;
  for (const episode_log::LoggedPose& p : trajectory_) floors.insert(p.floor);
  for (int index : floors) {
    if (const FloorState* f = base.floor(index)) log.floors.push_back(floor_log(*f));
  }
  return log;
}

}  // namespace fsnav::reactive_base
