// Writes of the coordinate-anchored memory: validation and application.
#include "fsnav/memory_store/coordinate_memory.hpp"

#include <cmath>
#include <sstream>

#include "fsnav/common/image.hpp"

namespace fsnav::memory_store {

const char* to_string(RejectReason reason) {
  switch (reason) {
    case RejectReason::NonFinitePose: return "non_finite_pose";
    case RejectReason::BadFloor: return "bad_floor";
    case RejectReason::BadGrid: return "bad_grid";
    case RejectReason::CellOutOfRange: return "cell_out_of_range";
    case RejectReason::FootprintTooLarge: return "footprint_too_large";
    case RejectReason::UnknownCategory: return "unknown_category";
    case RejectReason::UnknownRoomType: return "unknown_room_type";
    case RejectReason::BadProbability: return "bad_probability";
    case RejectReason::MissingKeyframeId: return "missing_keyframe_id";
    case RejectReason::DuplicateKeyframe: return "duplicate_keyframe";
    case RejectReason::OversizedImage: return "oversized_image";
    case RejectReason::UndecodableImage: return "undecodable_image";
    case RejectReason::BadFieldOfView: return "bad_field_of_view";
    case RejectReason::MalformedDepth: return "malformed_depth";
    case RejectReason::PreviousEpisode: return "previous_episode";
    case RejectReason::WrongEpisode: return "wrong_episode";
  }
  return "unknown";
}

namespace {

std::unordered_map<std::string, int> index_of(const std::vector<std::string>& names) {
  std::unordered_map<std::string, int> out;
  for (size_t i = 0; i < names.size(); ++i) out.emplace(names[i], static_cast<int>(i));
  return out;
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

template <class T>
std::string text(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Rejection reject(RejectReason reason, std::string detail) { return Rejection{reason, std::move(detail)}; }

}  // namespace

CoordinateMemory::CoordinateMemory(MemoryConfig config)
    : config_(std::move(config)),
      object_index_(index_of(config_.object_categories)),
      room_index_(index_of(config_.room_types)),
      grid_(config_.grid, config_.room_types.size()),
      store_(config_.keyframes.per_floor_capacity),
      map_(voxel_map::MapSettings{config_.map3d.resolution_m, config_.map3d.max_range_m}),
      occlusion_check_enabled_(config_.retrieval.occlusion_check) {}

void CoordinateMemory::reset(bool semantic_grid, bool occlusion_check) {
  grid_.clear();
  store_.clear();
  map_.clear();
  dropped_sightings_ = 0;
  semantic_grid_enabled_ = semantic_grid;
  occlusion_check_enabled_ = config_.retrieval.occlusion_check && occlusion_check;
}

WriteOutcome CoordinateMemory::validate_floor(int floor) const {
  if (floor < 0 || floor >= config_.keyframes.max_floors) {
    return reject(RejectReason::BadFloor, "floor = " + std::to_string(floor) + ": allowed are 0.." +
                                              std::to_string(config_.keyframes.max_floors - 1));
  }
  return std::nullopt;
}

WriteOutcome CoordinateMemory::validate_sightings(const std::vector<Sighting>& sightings, const char* field) const {
  for (size_t i = 0; i < sightings.size(); ++i) {
    const Sighting& s = sightings[i];
    const std::string where = std::string(field) + "[" + std::to_string(i) + "]";
    if (!object_index_.count(s.category)) {
      return reject(RejectReason::UnknownCategory,
                    where + ".category = '" + s.category + "': not in the configured object categories");
    }
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z)) {
      return reject(RejectReason::NonFinitePose,
                    where + " position = (" + text(s.x) + ", " + text(s.y) + ", " + text(s.z) + ")");
    }
  }
  return std::nullopt;
}

WriteOutcome CoordinateMemory::validate(const KeyframeRecord& k) {
  if (k.id == kNoKeyframe) return reject(RejectReason::MissingKeyframeId, "keyframe_id = 0: ids start at 1");
  if (auto bad = validate_floor(k.floor)) return bad;
  if (!finite(k.pose) || !std::isfinite(k.z)) {
    return reject(RejectReason::NonFinitePose,
                  "pose = (" + text(k.pose.x) + ", " + text(k.pose.y) + ", " + text(k.pose.yaw) + ")");
  }
  if (!std::isfinite(k.hfov_rad) || k.hfov_rad <= 0 || k.hfov_rad >= M_PI) {
    return reject(RejectReason::BadFieldOfView, "hfov_rad = " + text(k.hfov_rad) + ": allowed is (0, pi)");
  }
  if (store_.contains(k.id)) {
    return reject(RejectReason::DuplicateKeyframe, "keyframe_id = " + std::to_string(k.id) + " is already stored");
  }
  const auto& limits = config_.keyframes;
  if (k.jpeg.size() > static_cast<size_t>(limits.max_jpeg_bytes)) {
    return reject(RejectReason::OversizedImage, "jpeg of " + std::to_string(k.jpeg.size()) +
                                                    " bytes: at most " + std::to_string(limits.max_jpeg_bytes));
  }
  if (auto problem = jpeg_decoder_->decode(k.jpeg.data(), k.jpeg.size(), thumbnail_))
    return reject(RejectReason::UndecodableImage, "jpeg: " + *problem);
  const Image& image = thumbnail_;
  if (image.width > limits.max_width || image.height > limits.max_height) {
    return reject(RejectReason::OversizedImage,
                  "jpeg of " + std::to_string(image.width) + "x" + std::to_string(image.height) + ": at most " +
                      std::to_string(limits.max_width) + "x" + std::to_string(limits.max_height));
  }
  if (auto bad = validate_depth(k.depth)) return bad;
  return validate_sightings(k.visible_objects, "visible_objects");
}

WriteOutcome CoordinateMemory::validate(const ObservationRecord& o) const {
  if (auto bad = validate_floor(o.floor)) return bad;
  if (!finite(o.pose)) {
    return reject(RejectReason::NonFinitePose,
                  "pose = (" + text(o.pose.x) + ", " + text(o.pose.y) + ", " + text(o.pose.yaw) + ")");
  }
  const GridTransform& g = o.grid;
  if (!std::isfinite(g.origin_x) || !std::isfinite(g.origin_y) || !std::isfinite(g.resolution) ||
      g.resolution <= 0 || g.resolution > 1.0) {
    return reject(RejectReason::BadGrid, "grid origin (" + text(g.origin_x) + ", " + text(g.origin_y) +
                                             "), resolution " + text(g.resolution) + ": resolution must be in (0, 1] m");
  }
  if (o.footprint.size() > static_cast<size_t>(config_.grid.max_footprint_cells)) {
    return reject(RejectReason::FootprintTooLarge, "footprint of " + std::to_string(o.footprint.size()) +
                                                       " cells: at most " +
                                                       std::to_string(config_.grid.max_footprint_cells));
  }
  const int limit = config_.grid.max_occupancy_cells;
  for (size_t i = 0; i < o.footprint.size(); ++i) {
    const Cell& c = o.footprint[i];
    if (c.row < 0 || c.col < 0 || c.row >= limit || c.col >= limit) {
      return reject(RejectReason::CellOutOfRange, "footprint[" + std::to_string(i) + "] = (" +
                                                      std::to_string(c.row) + ", " + std::to_string(c.col) +
                                                      "): rows and columns must be in [0, " +
                                                      std::to_string(limit) + ")");
    }
  }
  for (size_t i = 0; i < o.room_votes.size(); ++i) {
    const RoomVote& v = o.room_votes[i];
    const std::string where = "room_probabilities[" + std::to_string(i) + "]";
    if (!room_index_.count(v.room_type)) {
      return reject(RejectReason::UnknownRoomType,
                    where + ".room_type = '" + v.room_type + "': not in the configured room types");
    }
    if (!std::isfinite(v.probability) || v.probability < 0 || v.probability > 1) {
      return reject(RejectReason::BadProbability, where + ".probability = " + text(v.probability) + ": allowed [0, 1]");
    }
  }
  return validate_sightings(o.objects, "objects");
}

WriteOutcome CoordinateMemory::add_keyframe(KeyframeRecord keyframe) {
  if (auto bad = validate(keyframe)) return bad;
  insert_depth(keyframe);
  store_.insert(std::move(keyframe));
  return std::nullopt;
}

WriteOutcome CoordinateMemory::add_observation(const ObservationRecord& o) {
  if (auto bad = validate(o)) return bad;
  std::vector<IndexedVote> votes;
  votes.reserve(o.room_votes.size());
  for (const auto& v : o.room_votes) votes.push_back(IndexedVote{room_index_.at(v.room_type), v.probability});
  std::vector<IndexedSighting> sightings;
  sightings.reserve(o.objects.size());
  for (const auto& s : o.objects) sightings.push_back(IndexedSighting{object_index_.at(s.category), s.x, s.y, s.z});
  dropped_sightings_ += static_cast<size_t>(grid_.add_view(o.floor, o.grid, o.footprint, votes, sightings,
                                                           o.keyframe_id));
  return std::nullopt;
}

}  // namespace fsnav::memory_store
