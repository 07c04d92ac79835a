#include "fsnav/map/render.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace fsnav::map {
namespace {

using episode_log::EpisodeLog;
using episode_log::FloorLog;
using episode_log::LoggedInstance;
using episode_log::MapCell;

constexpr int kPanelGap = 12;
constexpr int kTitleHeight = 44;
constexpr int kLegendHeight = 64;
constexpr double kMinMetresPerPx = 0.0125;  // at most 4 px per 5 cm cell
constexpr double kMarginM = 0.5;
const Rgb kUnseenWallColour{90, 90, 90};
const Rgb kUnseenFloorColour{178, 178, 178};
const Rgb kFrontierColour{0, 200, 220};
const Rgb kInstanceColour{255, 140, 0};
const Rgb kStairColour{150, 60, 200};
const Rgb kTriggerColour{230, 0, 180};
const Rgb kKeyframeColour{200, 150, 0};
const Rgb kStartColour{0, 200, 0};
const Rgb kStopColour{220, 0, 0};
const Rgb kTextColour{20, 20, 20};
// Room tints (the tab10 palette, its grey swapped for a green unlike unseen floor), by room index.
const std::array<Rgb, 10> kRoomPalette{{{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189},
                                        {140, 86, 75}, {227, 119, 194}, {120, 200, 90}, {188, 189, 34}, {23, 190, 207}}};

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c[2], c[1], c[0]); }
cv::Vec3b bgr_pixel(const Rgb& c) { return cv::Vec3b(c[2], c[1], c[0]); }
Rgb blend(const Rgb& a, const Rgb& b, double alpha) {
  Rgb out;
  for (int i = 0; i < 3; ++i) out[i] = static_cast<uint8_t>(std::lround((1 - alpha) * a[i] + alpha * b[i]));
  return out;
}

// Inferno-like ramp from dark purple (low) through red to yellow (high).
Rgb heat(double t) {
  static const std::array<Rgb, 5> stops{{{20, 11, 52}, {120, 28, 109}, {205, 60, 70}, {250, 140, 20}, {252, 255, 164}}};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const size_t i = std::min(stops.size() - 2, static_cast<size_t>(t));
  return blend(stops[i], stops[i + 1], t - i);
}

struct Box2 {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void include(double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

template <class T>
std::optional<T> cell_of(const episode_log::Layer<T>& layer, double x, double y) {
  const Cell c = layer.grid.world_to_cell(x, y);
  if (c.row < 0 || c.col < 0 || c.row >= layer.rows || c.col >= layer.cols) return std::nullopt;
  return layer.at(c.row, c.col);
}

std::vector<const building::ObjectBox*> goal_boxes(const EpisodeLog& log, const building::Building* building, int floor) {
  std::vector<const building::ObjectBox*> out;
  if (!building) return out;
  for (size_t i : building->instances_of(log.goal_category))
    if (building->objects[i].floor == floor) out.push_back(&building->objects[i]);
  return out;
}

int pick_floor(const EpisodeLog& log, const RenderOptions& options) {
  if (options.floor) return *options.floor;
  if (!log.trajectory.empty()) return log.trajectory.back().floor;
  return log.floors.empty() ? 0 : log.floors.back().floor;
}

class Painter {
 public:
  Painter(const EpisodeLog& log, const FloorLog& floor, const building::Building* building, const RenderOptions& options)
      : log_(log), floor_(floor), building_(building), building_floor_(building ? building->floor(floor.floor) : nullptr),
        goals_(goal_boxes(log, building, floor.floor)) {
    layout(options);
  }

  MapPicture paint() {
    canvas_ = cv::Mat(p_.title_height + p_.panel_height + kLegendHeight, 2 * p_.panel_width + p_.panel_gap, CV_8UC3,
                      cv::Scalar(255, 255, 255));
    paint_cells();
    for (int panel = 0; panel < 2; ++panel) {
      draw_goal_boxes(panel);
      if (panel == 0) draw_value_panel_marks();
      if (panel == 1) draw_keyframes();
      draw_trajectory(panel);
      draw_start_stop(panel);
    }
    draw_triggers();
    draw_title();
    draw_legend();
    p_.image = make_image(canvas_.cols, canvas_.rows, 3);
    cv::Mat rgb(canvas_.rows, canvas_.cols, CV_8UC3, p_.image.pixels.data());
    cv::cvtColor(canvas_, rgb, cv::COLOR_BGR2RGB);
    return p_;
  }

 private:
  // The window covers the explored map, the trajectory, the goal boxes and the building floor.
  void layout(const RenderOptions& options) {
    const auto& occ = floor_.occupancy;
    Box2 w;
    w.include(occ.grid.origin_x, occ.grid.origin_y);
    w.include(occ.grid.origin_x + occ.cols * occ.grid.resolution, occ.grid.origin_y + occ.rows * occ.grid.resolution);
    for (const auto& pose : log_.trajectory)
      if (pose.floor == floor_.floor) w.include(pose.x, pose.y);
    for (const building::ObjectBox* b : goals_) {
      w.include(b->x_min - kMarginM, b->y_min - kMarginM);
      w.include(b->x_max + kMarginM, b->y_max + kMarginM);
    }
    if (building_floor_) {
      const GridTransform& g = building_floor_->grid;
      w.include(g.origin_x, g.origin_y);
      w.include(g.origin_x + building_floor_->cols() * g.resolution, g.origin_y + building_floor_->rows() * g.resolution);
    }
    const double span = std::max(w.x1 - w.x0, w.y1 - w.y0);
    p_.floor = floor_.floor;
    p_.metres_per_px = std::max(kMinMetresPerPx, span / std::max(64, options.max_panel_px));
    p_.world_min_x = w.x0;
    p_.world_max_y = w.y1;
    p_.panel_width = static_cast<int>(std::ceil((w.x1 - w.x0) / p_.metres_per_px));
    p_.panel_height = static_cast<int>(std::ceil((w.y1 - w.y0) / p_.metres_per_px));
    p_.panel_gap = kPanelGap;
    p_.title_height = kTitleHeight;
  }

  // What a person knows of a point before the robot saw it: the building, else unknown.
  Rgb unexplored(double x, double y) const {
    if (!building_floor_) return kUnknownColour;
    const Cell c = building_floor_->grid.world_to_cell(x, y);
    if (building_floor_->solid.get(c.row, c.col)) return kUnseenWallColour;
    if (building_floor_->navigable.get(c.row, c.col)) return kUnseenFloorColour;
    return kUnknownColour;
  }

  void paint_cells() {
    const auto [low, high] = value_range();
    for (int r = 0; r < p_.panel_height; ++r) {
      for (int c = 0; c < p_.panel_width; ++c) {
        const double x = p_.world_min_x + (c + 0.5) * p_.metres_per_px;
        const double y = p_.world_max_y - (r + 0.5) * p_.metres_per_px;
        const auto cell = cell_of(floor_.occupancy, x, y);
        Rgb left = unexplored(x, y), right = left;
        if (cell == MapCell::Obstacle) left = right = kObstacleColour;
        if (cell == MapCell::Free) {
          const auto v = cell_of(floor_.value, x, y);
          left = v && *v >= 0 ? blend(kFreeColour, heat((*v - low) / std::max(1e-6, high - low)), 0.65) : kFreeColour;
          const auto room = cell_of(floor_.rooms, x, y);
          right = room && *room > 0 ? blend(kFreeColour, kRoomPalette[(*room - 1) % kRoomPalette.size()], 0.45)
                                    : kFreeColour;
        }
        canvas_.at<cv::Vec3b>(p_.title_height + r, c) = bgr_pixel(left);
        canvas_.at<cv::Vec3b>(p_.title_height + r, p_.panel_width + p_.panel_gap + c) = bgr_pixel(right);
      }
    }
  }

  std::pair<double, double> value_range() const {
    double low = INFINITY, high = -INFINITY;
    for (float v : floor_.value.cells) {
      if (v < 0) continue;
      low = std::min<double>(low, v);
      high = std::max<double>(high, v);
    }
    return std::isfinite(low) ? std::make_pair(low, high) : std::make_pair(0.0, 1.0);
  }

  cv::Point at(double x, double y, int panel) const {
    const auto [c, r] = p_.pixel_of(x, y, panel);
    return {c, r};
  }

  void draw_goal_boxes(int panel) {
    for (const building::ObjectBox* b : goals_)
      cv::rectangle(canvas_, at(b->x_min, b->y_max, panel), at(b->x_max, b->y_min, panel), bgr(kGoalBoxColour), 2);
  }

  void draw_instance(const LoggedInstance& i, const Rgb& colour) {
    std::vector<cv::Point> points;
    for (const auto& [x, y] : i.footprint) points.push_back(at(x, y, 0));
    if (points.size() >= 3) {
      std::vector<cv::Point> hull;
      cv::convexHull(points, hull);
      if (i.confirmed) cv::fillConvexPoly(canvas_, hull, bgr(colour));
      cv::polylines(canvas_, hull, true, bgr(colour), 2);
    }
    const cv::Point c = at(i.x, i.y, 0);
    cv::drawMarker(canvas_, c, bgr(colour), cv::MARKER_CROSS, 12, 2);
    if (!i.confirmed) cv::circle(canvas_, c, 7, bgr(colour), 1);
  }

  void draw_value_panel_marks() {
    for (const auto& c : log_.candidates)
      if (c.floor == floor_.floor) cv::circle(canvas_, at(c.x, c.y, 0), 3, bgr(kInstanceColour), cv::FILLED);
    for (const auto& i : floor_.goal_instances) draw_instance(i, kInstanceColour);
    for (const auto& s : floor_.stairs) draw_instance(s, kStairColour);
    for (const auto& f : floor_.frontiers) {
      cv::circle(canvas_, at(f.x, f.y, 0), 6, bgr(kFrontierColour), cv::FILLED);
      cv::circle(canvas_, at(f.x, f.y, 0), 6, bgr(kTextColour), 1);
    }
  }

  void draw_keyframes() {
    for (const auto& k : log_.keyframes) {
      if (k.floor != floor_.floor) continue;
      const cv::Point p = at(k.x, k.y, 1);
      const cv::Point tip = at(k.x + 0.35 * std::cos(k.yaw), k.y + 0.35 * std::sin(k.yaw), 1);
      cv::line(canvas_, p, tip, bgr(kKeyframeColour), 2);
      cv::circle(canvas_, p, 4, bgr(kKeyframeColour), cv::FILLED);
    }
  }

  // Consecutive poses on this floor; a floor change breaks the line.
  void draw_trajectory(int panel) {
    const auto& t = log_.trajectory;
    for (size_t i = 1; i < t.size(); ++i) {
      if (t[i - 1].floor != floor_.floor || t[i].floor != floor_.floor) continue;
      cv::line(canvas_, at(t[i - 1].x, t[i - 1].y, panel), at(t[i].x, t[i].y, panel), bgr(kTrajectoryColour), 2,
               cv::LINE_8);
    }
  }

  void draw_pose(double x, double y, double yaw, const Rgb& colour, int panel) {
    const cv::Point p = at(x, y, panel);
    cv::circle(canvas_, p, 7, bgr(colour), cv::FILLED);
    cv::line(canvas_, p, at(x + 0.6 * std::cos(yaw), y + 0.6 * std::sin(yaw), panel), bgr(colour), 3);
  }

  // The end pose is a filled disc when the base said STOP, a ring when the episode ran out.
  void draw_start_stop(int panel) {
    const auto& t = log_.trajectory;
    if (t.empty()) return;
    if (t.front().floor == floor_.floor) draw_pose(t.front().x, t.front().y, t.front().yaw, kStartColour, panel);
    if (t.back().floor != floor_.floor) return;
    draw_pose(t.back().x, t.back().y, t.back().yaw, kStopColour, panel);
    if (t.back().action != "STOP") cv::circle(canvas_, at(t.back().x, t.back().y, panel), 4, bgr(kFreeColour), cv::FILLED);
  }

  static std::string short_name(const std::string& kind) {
    std::string out;
    bool word = true;
    for (char c : kind) {
      if (word && c != '_') out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      word = c == '_';
    }
    return out;
  }

  void draw_triggers() {
    for (const auto& t : log_.triggers) {
      if (t.floor != floor_.floor) continue;
      const cv::Point p = at(t.x, t.y, 0);
      cv::drawMarker(canvas_, p, bgr(kTriggerColour), cv::MARKER_DIAMOND, 14, 2);
      text(short_name(t.kind) + " " + std::to_string(t.step), p + cv::Point(9, -6), kTriggerColour, 0.4);
    }
  }

  void text(const std::string& s, cv::Point p, const Rgb& colour, double scale) {
    cv::putText(canvas_, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, bgr(colour), 1, cv::LINE_AA);
  }

  void draw_title() {
    std::ostringstream line1, line2;
    line1 << log_.episode_id << "  goal " << log_.goal_category << "  " << log_.stop_reason << " (" << log_.end
          << ")  " << log_.steps << " steps";
    line2 << "floor " << floor_.floor << "  arm " << (log_.arm.empty() ? "-" : log_.arm) << "  calls " << log_.calls
          << "  triggers " << log_.triggers.size() << "  fallbacks " << log_.fallbacks
          << (building_ ? "" : "  (no building: ground truth not shown)");
    text(line1.str(), {6, 18}, kTextColour, 0.5);
    text(line2.str(), {6, 36}, kTextColour, 0.45);
  }

  void swatch(cv::Point& at_px, const Rgb& colour, const std::string& label) {
    cv::rectangle(canvas_, at_px, at_px + cv::Point(12, 12), bgr(colour), cv::FILLED);
    cv::rectangle(canvas_, at_px, at_px + cv::Point(12, 12), bgr(kTextColour), 1);
    text(label, at_px + cv::Point(16, 11), kTextColour, 0.4);
    at_px.x += 24 + static_cast<int>(label.size()) * 8;
    if (at_px.x > canvas_.cols - 120) at_px = {6, at_px.y + 18};
  }

  void draw_legend() {
    cv::Point p{6, p_.title_height + p_.panel_height + 8};
    const auto [low, high] = value_range();
    std::ostringstream heat_label;
    heat_label.precision(2);
    heat_label << low << " value " << high;
    for (int i = 0; i < 40; ++i)
      cv::line(canvas_, p + cv::Point(i, 0), p + cv::Point(i, 12), bgr(blend(kFreeColour, heat(i / 39.0), 0.65)));
    p.x += 44;
    swatch(p, blend(kFreeColour, heat(1.0), 0.65), heat_label.str());
    swatch(p, kObstacleColour, "obstacle");
    swatch(p, kUnknownColour, "unknown");
    if (building_floor_) swatch(p, kUnseenFloorColour, "unseen floor");
    swatch(p, kTrajectoryColour, "trajectory");
    swatch(p, kStartColour, "start");
    swatch(p, kStopColour, "STOP (ring: ran out)");
    swatch(p, kFrontierColour, "frontier");
    swatch(p, kInstanceColour, "goal instance");
    swatch(p, kGoalBoxColour, "goal (truth)");
    swatch(p, kTriggerColour, "trigger");
    swatch(p, kKeyframeColour, "keyframe");
    for (size_t i = 0; i < log_.room_types.size(); ++i) {
      if (std::find(floor_.rooms.cells.begin(), floor_.rooms.cells.end(), i + 1) == floor_.rooms.cells.end()) continue;
      swatch(p, blend(kFreeColour, kRoomPalette[i % kRoomPalette.size()], 0.45), log_.room_types[i]);
    }
  }

  const EpisodeLog& log_;
  const FloorLog& floor_;
  const building::Building* building_;
  const building::Floor* building_floor_;
  std::vector<const building::ObjectBox*> goals_;
  MapPicture p_;
  cv::Mat canvas_;
};

}  // namespace

std::pair<int, int> MapPicture::pixel_of(double x, double y, int panel) const {
  const int col = static_cast<int>(std::floor((x - world_min_x) / metres_per_px));
  const int row = static_cast<int>(std::floor((world_max_y - y) / metres_per_px));
  return {panel * (panel_width + panel_gap) + col, title_height + row};
}

Expected<MapPicture, std::string> render_map(const episode_log::EpisodeLog& log, const building::Building* building,
                                             const RenderOptions& options) {
  const int wanted = pick_floor(log, options);
  const auto floor = std::find_if(log.floors.begin(), log.floors.end(),
                                  [&](const FloorLog& f) { return f.floor == wanted; });
  if (floor == log.floors.end()) {
    std::string have;
    for (const FloorLog& f : log.floors) have += (have.empty() ? "" : ", ") + std::to_string(f.floor);
    return unexpected("floor " + std::to_string(wanted) + " is not in the log of " + log.episode_id + " (floors: " +
                      (have.empty() ? "none" : have) + ")");
  }
  return Painter(log, *floor, building, options).paint();
}

}  // namespace fsnav::map
