// Reads of the coordinate-anchored memory: retrieval with the recall ladder, view recall,
// montage, floor summaries and the step-indexed text context.
#include <algorithm>
#include <cmath>

#include "fsnav/common/image.hpp"
#include "fsnav/memory_store/coordinate_memory.hpp"
#include "fsnav/memory_store/montage.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsnav::memory_store {

const char* to_string(RecallRung rung) {
  switch (rung) {
    case RecallRung::ExactFootprint: return "exact_footprint";
    case RecallRung::RelaxedFootprint: return "relaxed_footprint";
    case RecallRung::DiscoveryFrame: return "discovery_frame";
    case RecallRung::Empty: return "empty";
  }
  return "unknown";
}

bool CoordinateMemory::floor_seen(int floor) const { return grid_.has_floor(floor) || store_.count(floor) > 0; }

bool CoordinateMemory::floor_in_range(int floor) const { return floor >= 0 && floor < config_.keyframes.max_floors; }

// Why a floor cannot be read, or empty when it can.
std::string CoordinateMemory::floor_problem(int floor) const {
  if (!floor_in_range(floor)) {
    return fmt::format("floor {} is outside 0..{}", floor, config_.keyframes.max_floors - 1);
  }
  if (!floor_seen(floor)) return fmt::format("floor {} not seen yet in this episode", floor);
  return {};
}

Instance CoordinateMemory::named(const IndexedInstance& instance) const {
  return Instance{config_.object_categories[static_cast<size_t>(instance.category)],
                  instance.x,
                  instance.y,
                  instance.z,
                  instance.count,
                  instance.supports};
}

RoomEstimate CoordinateMemory::room_label(const KeyframeRecord& keyframe) const {
  if (!semantic_grid_enabled_) return {};
  const RoomVoteResult vote =
      grid_.room_at(keyframe.floor, keyframe.pose.x, keyframe.pose.y, config_.retrieval.room_radius_m);
  if (vote.room_type < 0) return {};
  return RoomEstimate{config_.room_types[static_cast<size_t>(vote.room_type)], vote.confidence};
}

void CoordinateMemory::recall_ladder(const RetrievalQuery& query, const std::vector<KeyframeId>& instance_views,
                                     Retrieval& out) const {
  const RetrievalSettings& r = config_.retrieval;
  const size_t limit = static_cast<size_t>(query.max_keyframes > 0 ? std::min(query.max_keyframes, 32)
                                                                   : r.default_keyframes);
  auto candidates_within = [&](int ring) {
    std::vector<KeyframeId> ids = grid_.footprint_views(query.floor, query.x, query.y, ring);
    ids.insert(ids.end(), instance_views.begin(), instance_views.end());
    return ids;
  };
  // Every rung: a view whose ray to the point meets a wall is no view of it (off: the ablation).
  SeesPoint sees_query;
  if (occlusion_check_enabled_) sees_query = [&](const KeyframeRecord& k) { return sees(k, query.x, query.y); };
  out.keyframes = rank_views(candidates_within(0), store_, query.floor, query.x, query.y, r, limit, sees_query);
  if (!out.keyframes.empty()) {
    out.rung = RecallRung::ExactFootprint;
    return;
  }
  out.keyframes = rank_views(candidates_within(r.relaxed_radius_cells), store_, query.floor, query.x, query.y, r,
                             limit, sees_query);
  if (!out.keyframes.empty()) {
    out.rung = RecallRung::RelaxedFootprint;
    return;
  }
  // The frame that discovered the frontier saw it by construction: no field-of-view gate on this
  // rung, but the occlusion check still (the map may since have found a wall in between).
  const KeyframeRecord* discovery = store_.find(query.discovery_keyframe);
  if (discovery && discovery->floor == query.floor && (!sees_query || sees_query(*discovery))) {
    const ViewScore s = score_view(discovery->pose, discovery->hfov_rad, query.x, query.y, r);
    out.keyframes = {RankedView{discovery->id, s.score}};
    out.rung = RecallRung::DiscoveryFrame;
    return;
  }
  out.rung = RecallRung::Empty;
}

Retrieval CoordinateMemory::retrieve(const RetrievalQuery& query) const {
  Retrieval out;
  if (!std::isfinite(query.x) || !std::isfinite(query.y)) {
    out.status = QueryStatus::Invalid;
    out.message = fmt::format("query position ({}, {}) is not finite", query.x, query.y);
    return out;
  }
  if (const std::string problem = floor_problem(query.floor); !problem.empty()) {
    out.status = floor_in_range(query.floor) ? QueryStatus::Empty : QueryStatus::Invalid;
    out.message = problem + ": nothing to recall, proceed text-only";
    return out;
  }
  const RetrievalSettings& r = config_.retrieval;
  std::vector<KeyframeId> instance_views;
  if (semantic_grid_enabled_) {
    const RoomVoteResult vote = grid_.room_at(query.floor, query.x, query.y, r.room_radius_m);
    if (vote.room_type >= 0) {
      out.room = RoomEstimate{config_.room_types[static_cast<size_t>(vote.room_type)], vote.confidence};
    }
    out.coverage = grid_.coverage(query.floor, query.x, query.y, r.coverage_radius_m);
    for (const auto& instance : grid_.confirmed_near(query.floor, query.x, query.y, r.instance_radius_m)) {
      if (out.instances.size() >= 64) break;  // MemoryReply.instances holds 64
      out.instances.push_back(named(instance));
      instance_views.insert(instance_views.end(), instance.supports.begin(), instance.supports.end());
    }
  }
  recall_ladder(query, instance_views, out);
  const bool anything = !out.room.room_type.empty() || !out.instances.empty() || !out.keyframes.empty();
  if (!semantic_grid_enabled_) {
    out.status = QueryStatus::Disabled;
    out.message = fmt::format("semantic grid disabled: keyframes only, rung {}", to_string(out.rung));
  } else if (anything) {
    out.status = QueryStatus::Ok;
    out.message = fmt::format("rung {}", to_string(out.rung));
  } else {
    out.status = QueryStatus::Empty;
    out.message = fmt::format("nothing known near ({:.2f}, {:.2f}) on floor {}: proceed text-only", query.x,
                              query.y, query.floor);
  }
  return out;
}

ViewRecall CoordinateMemory::recall_view(KeyframeId id) const {
  ViewRecall out;
  out.keyframe = store_.find(id);
  if (out.keyframe) {
    out.status = QueryStatus::Ok;
  } else {
    out.status = QueryStatus::Empty;
    out.message = fmt::format("keyframe {} is not stored (never written, or evicted)", id);
  }
  return out;
}

Montage CoordinateMemory::montage(int floor, int max_tiles) const {
  Montage out;
  if (const std::string problem = floor_problem(floor); !problem.empty() || store_.count(floor) == 0) {
    out.status = floor_in_range(floor) ? QueryStatus::Empty : QueryStatus::Invalid;
    out.message = problem.empty() ? fmt::format("floor {} has no keyframes", floor) : problem;
    return out;
  }
  const int cap = config_.montage.max_tiles;
  const size_t tiles = static_cast<size_t>(max_tiles > 0 ? std::min(max_tiles, cap) : cap);
  const auto frames = store_.on_floor(floor);
  std::vector<Image> images;
  for (size_t index : uniform_subsample(frames.size(), tiles)) {
    auto decoded = decode_image(frames[index]->jpeg);  // validated when written
    if (!decoded) continue;
    images.push_back(std::move(*decoded));
    out.tiles.push_back(frames[index]->id);
  }
  out.jpeg = encode_jpeg(compose_montage(images, config_.montage), config_.montage.jpeg_quality);
  out.status = QueryStatus::Ok;
  out.message = fmt::format("{} of {} keyframes of floor {}", out.tiles.size(), frames.size(), floor);
  return out;
}

FloorSummaries CoordinateMemory::floor_summaries(int floor) const {
  FloorSummaries out;
  std::vector<int> floors;
  if (floor < 0) {
    floors = store_.floors();
    for (int f : grid_.floors()) {
      if (std::find(floors.begin(), floors.end(), f) == floors.end()) floors.push_back(f);
    }
    std::sort(floors.begin(), floors.end());
  } else if (const std::string problem = floor_problem(floor); !problem.empty()) {
    out.status = floor_in_range(floor) ? QueryStatus::Empty : QueryStatus::Invalid;
    out.message = problem;
    return out;
  } else {
    floors = {floor};
  }
  for (int f : floors) {
    FloorSummary summary;
    summary.floor = f;
    summary.keyframes = store_.count(f);
    const FloorGridStats stats = grid_.floor_stats(f);
    summary.explored_m2 = stats.explored_m2;
    if (semantic_grid_enabled_) {
      std::vector<std::pair<int, int>> rooms(stats.cells_per_room.begin(), stats.cells_per_room.end());
      std::stable_sort(rooms.begin(), rooms.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      for (const auto& [room, cells] : rooms) summary.rooms_seen.push_back(config_.room_types[static_cast<size_t>(room)]);
      for (const auto& instance : grid_.confirmed_on(f)) summary.confirmed_objects.push_back(named(instance));
    }
    out.floors.push_back(std::move(summary));
  }
  add_3d_view(out.floors);
  if (out.floors.empty()) {
    out.status = QueryStatus::Empty;
    out.message = "no floor seen yet in this episode";
  } else {
    out.status = semantic_grid_enabled_ ? QueryStatus::Ok : QueryStatus::Disabled;
    out.message = fmt::format("{} floor(s)", out.floors.size());
  }
  return out;
}

StepContext CoordinateMemory::step_context(int floor, double x, double y) const {
  StepContext out;
  if (const std::string problem = floor_problem(floor); !problem.empty() || store_.count(floor) == 0) {
    out.status = floor_in_range(floor) ? QueryStatus::Empty : QueryStatus::Invalid;
    out.text = problem.empty() ? fmt::format("floor {} has no keyframes", floor) : problem;
    return out;
  }
  auto frames = store_.on_floor(floor);
  const bool has_point = std::isfinite(x) && std::isfinite(y);
  if (has_point) {
    std::stable_sort(frames.begin(), frames.end(), [&](const KeyframeRecord* a, const KeyframeRecord* b) {
      return distance(a->pose.x, a->pose.y, x, y) < distance(b->pose.x, b->pose.y, x, y);
    });
  }
  const size_t lines = std::min(frames.size(), static_cast<size_t>(config_.retrieval.context_lines));
  if (!has_point) frames.erase(frames.begin(), frames.end() - static_cast<std::ptrdiff_t>(lines));  // latest
  frames.resize(lines);
  std::sort(frames.begin(), frames.end(), [](const KeyframeRecord* a, const KeyframeRecord* b) {
    return a->step != b->step ? a->step < b->step : a->id < b->id;
  });
  out.text = fmt::format("floor {}: {} keyframes stored, {} listed{}\n", floor, store_.count(floor), lines,
                         has_point ? fmt::format(" (nearest to ({:.1f}, {:.1f}))", x, y) : std::string(" (latest)"));
  for (const KeyframeRecord* k : frames) {
    out.text += fmt::format("step {}: keyframe {} at ({:.1f}, {:.1f}) facing {:.0f} deg", k->step, k->id, k->pose.x,
                            k->pose.y, k->pose.yaw * 180.0 / M_PI);
    if (const RoomEstimate room = room_label(*k); !room.room_type.empty()) {
      out.text += fmt::format(", room {} ({:.2f})", room.room_type, room.confidence);
    }
    std::vector<std::string> seen;
    for (const auto& s : k->visible_objects) {
      if (std::find(seen.begin(), seen.end(), s.category) == seen.end()) seen.push_back(s.category);
    }
    if (!seen.empty()) out.text += ", sees " + fmt::format("{}", fmt::join(seen, ", "));
    out.text += "\n";
  }
  out.status = QueryStatus::Ok;
  return out;
}

}  // namespace fsnav::memory_store
