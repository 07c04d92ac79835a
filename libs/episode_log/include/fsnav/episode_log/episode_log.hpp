#pragma once
// The per-episode log of the reactive base (format `fsnav-episode-log/1`), written once at
// episode end and read by fsnav-map. One directory per episode:
//   episode.json            header, trajectory, triggers, keyframes, per-floor objects/frontiers
//   occupancy.f<F>.png      8-bit: 255 free, 0 obstacle, 128 unknown (the map_server look)
//   value.f<F>.png          16-bit: 0 never seen, else 1 + round(value·65534), value in [0, 1]
//   rooms.f<F>.png          8-bit, one pixel per semantic block: 0 none, i = room_types[i-1]
//   map3d.bt                memory_store's 3-D map of the episode (an OctoMap OcTree, .bt), written
//                           by memory_store beside the base's files (fsnav/memory_store/map_archive.hpp)
// Grid row r is y (cell (r, c) as in DESIGN.md §5), so the PNGs are upside down when viewed.
// Maps are cropped to the explored area, so each floor records its own grid transform.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/common/geometry.hpp"

namespace fsnav::episode_log {

inline constexpr const char* kEpisodeLogFormat = "fsnav-episode-log/1";
inline constexpr const char* kEpisodeLogFile = "episode.json";
inline constexpr const char* kMap3dFile = "map3d.bt";
inline constexpr float kUnseenValue = -1.0f;

enum class MapCell : uint8_t { Unknown = 0, Free = 1, Obstacle = 2 };

struct LoggedPose {
  long step = 0;
  int floor = 0;
  double x = 0;
  double y = 0;
  double yaw = 0;
  std::string mode;    // ControlMode name ("frontier", "goal", ...)
  std::string action;  // ActionKind name ("MOVE_FORWARD", ...)
  double z = 0;        // the pose's height (0 in logs written before it was recorded)
};

struct LoggedTrigger {
  long step = 0;
  std::string kind;  // TriggerKind name ("contact_stall", ...)
  int floor = 0;
  double x = 0;
  double y = 0;
  double yaw = 0;
  // What became of it, for the slow-layer audit (logs written before these were recorded
  // read as unanswered with empty choices).
  std::string resolution = "unanswered";  // "command", "fallback" or "unanswered" (no slow layer waited)
  std::string fallback;                   // the cause name, for a fallback
  std::string base_choice;   // the base's own answer: the argmax frontier "frontier 12", "heading +60", ...
  std::string model_choice;  // the command's answer in the same words; empty unless a command
  std::optional<double> base_value;   // frontier values, for a frontier choice
  std::optional<double> model_value;
  uint64_t calls = 0;
  uint64_t image_calls = 0;
  double think_s = 0;
};

struct LoggedKeyframe {
  uint32_t id = 0;
  long step = 0;
  int floor = 0;
  double x = 0;
  double y = 0;
  double yaw = 0;
};

// A goal candidate sent to the verification gate (its position before fusion).
struct LoggedCandidate {
  long step = 0;
  int floor = 0;
  double x = 0;
  double y = 0;
  double z = 0;
  float score = 0;
};

struct LoggedFrontier {
  uint32_t id = 0;
  double x = 0;
  double y = 0;
  double value = 0;
  int size_cells = 0;
};

struct LoggedInstance {
  double x = 0;  // centroid
  double y = 0;
  double z = 0;
  int support = 0;
  bool confirmed = false;
  float best_score = 0;
  std::vector<std::pair<double, double>> footprint;  // floor-plane points, subsampled
};

// A dense 2-D layer of one floor with its own grid transform.
template <class T>
struct Layer {
  GridTransform grid;
  int rows = 0;
  int cols = 0;
  std::vector<T> cells;  // row-major
  bool empty() const { return cells.empty(); }
  const T& at(int row, int col) const { return cells[static_cast<size_t>(row) * cols + col]; }
};

struct FloorLog {
  int floor = 0;
  Layer<MapCell> occupancy;
  Layer<float> value;    // same grid as occupancy; kUnseenValue where never seen
  Layer<uint8_t> rooms;  // coarser grid; may be empty (no room observations)
  std::vector<LoggedFrontier> frontiers;  // at the end of the episode
  std::vector<LoggedInstance> goal_instances;
  std::vector<LoggedInstance> stairs;
};

struct EpisodeLog {
  std::string episode_id;
  std::string arm;
  std::string building;  // EpisodeSpec.building: a JSON path or a built-in set's building name
  std::string goal_category;
  std::string end;          // "stop", "new_episode" or "shutdown": what closed the log
  std::string stop_reason;  // "goal_reached", "no_frontier" or "none"
  long steps = 0;
  uint64_t calls = 0;
  uint64_t triggers_fired = 0;
  uint64_t fallbacks = 0;
  std::vector<std::string> room_types;
  std::vector<LoggedPose> trajectory;
  std::vector<LoggedTrigger> triggers;  // those published on delib/trigger
  std::vector<LoggedKeyframe> keyframes;
  std::vector<LoggedCandidate> candidates;
  std::vector<FloorLog> floors;  // sorted by floor index
};

// The directory name of an episode: its id with every character but [A-Za-z0-9._-]
// replaced by '_' (so "full/hm3d:12" becomes "full_hm3d_12").
std::string episode_log_dirname(const std::string& episode_id);

// Writes `<root>/<episode_log_dirname(id)>/`; returns that directory or an error naming
// the file that could not be written.
Expected<std::string, std::string> write_episode_log(const EpisodeLog& log, const std::string& root_dir);

// Reads and validates an episode directory; the error names the file and the field.
Expected<EpisodeLog, std::string> read_episode_log(const std::string& episode_dir);

}  // namespace fsnav::episode_log
