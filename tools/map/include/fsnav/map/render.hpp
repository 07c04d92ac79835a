#pragma once
// The top-down picture of one episode (fsnav-map): two panels of the same floor side by side,
//   left:  occupancy with the value-map heat on seen free cells, frontiers, goal candidates and
//          object-map instances, the goal objects' ground-truth boxes, the trajectory, start and
//          stop poses and the points where deliberation woke (triggers);
//   right: occupancy with the semantic-grid room tints, keyframe positions and the trajectory;
// and a legend strip. The building (when given) adds its walls and the unexplored floor area.
// OpenCV stays in render.cpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "fsnav/building/building.hpp"
#include "fsnav/common/expected.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/episode_log/episode_log.hpp"

namespace fsnav::map {

using Rgb = std::array<uint8_t, 3>;
inline constexpr Rgb kTrajectoryColour{30, 90, 255};
inline constexpr Rgb kGoalBoxColour{0, 170, 0};
inline constexpr Rgb kObstacleColour{0, 0, 0};
inline constexpr Rgb kFreeColour{255, 255, 255};
inline constexpr Rgb kUnknownColour{150, 150, 150};

struct RenderOptions {
  std::optional<int> floor;  // default: the floor of the last trajectory pose
  int max_panel_px = 900;    // the longer side of one panel, at most (cells never shrink below 1 px)
};

// The picture and where world points land in it.
struct MapPicture {
  Image image;  // RGB
  int floor = 0;
  double world_min_x = 0;
  double world_max_y = 0;
  double metres_per_px = 0.05;
  int panel_width = 0;
  int panel_height = 0;
  int panel_gap = 0;
  int title_height = 0;

  // (column, row) of a world point in panel 0 (left) or 1 (right).
  std::pair<int, int> pixel_of(double x, double y, int panel = 0) const;
};

// Renders a floor of the log; the error names what is missing (e.g. a floor not in the log).
Expected<MapPicture, std::string> render_map(const episode_log::EpisodeLog& log, const building::Building* building,
                                             const RenderOptions& options);

}  // namespace fsnav::map
