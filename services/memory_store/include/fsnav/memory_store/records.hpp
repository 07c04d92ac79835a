#pragma once
// The writes the memory accepts, as plain C++ values (the DDS samples are converted into
// these by MemoryService), and why a write can be rejected.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/geometry.hpp"

namespace fsnav::memory_store {

using KeyframeId = uint32_t;
inline constexpr KeyframeId kNoKeyframe = 0;

struct Sighting {
  std::string category;
  double x = 0;
  double y = 0;
  double z = 0;
  float score = 0;
};

struct RoomVote {
  std::string room_type;
  float probability = 0;
};

// A keyframe's subsampled depth (idl KeyframeDepth), for the 3-D map. 0×0 = none.
struct KeyframeDepth {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // at this resolution
  double camera_height_m = 0;             // optical centre above the pose's z
  double tilt_rad = 0;
  std::vector<uint16_t> depth_mm;  // row-major, 0 = no return; dropped once inserted into the map
  bool empty() const { return width == 0 && height == 0 && depth_mm.empty(); }
};

// One thumbnail of the keyframe store (the fsnav/memory/keyframe write).
struct KeyframeRecord {
  KeyframeId id = kNoKeyframe;
  int floor = 0;
  int step = 0;
  Pose2 pose;
  double z = 0;
  double hfov_rad = 0;
  std::vector<uint8_t> jpeg;
  std::vector<Sighting> visible_objects;
  KeyframeDepth depth;
};

// The semantics of one view over the occupancy cells it covered (fsnav/memory/observation).
struct ObservationRecord {
  int floor = 0;
  int step = 0;
  Pose2 pose;
  KeyframeId keyframe_id = kNoKeyframe;
  GridTransform grid;  // the floor's occupancy (5 cm) world->cell transform
  std::vector<RoomVote> room_votes;
  std::vector<Cell> footprint;  // occupancy cells
  std::vector<Sighting> objects;
};

enum class RejectReason {
  NonFinitePose,
  BadFloor,
  BadGrid,
  CellOutOfRange,
  FootprintTooLarge,
  UnknownCategory,
  UnknownRoomType,
  BadProbability,
  MissingKeyframeId,
  DuplicateKeyframe,
  OversizedImage,
  UndecodableImage,
  BadFieldOfView,
  MalformedDepth,
  PreviousEpisode,  // a late write of the episode that just ended: expected at a switch
  WrongEpisode,
};
inline constexpr size_t kRejectReasonCount = static_cast<size_t>(RejectReason::WrongEpisode) + 1;

const char* to_string(RejectReason reason);

struct Rejection {
  RejectReason reason;
  std::string detail;  // names the field and the value
};

// A write either goes in whole or is rejected whole (nothing of it is applied).
using WriteOutcome = std::optional<Rejection>;

}  // namespace fsnav::memory_store
