#include "fsnav/reactive_base/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "fsnav/reactive_base/cell_offset.hpp"

namespace fsnav::reactive_base {
namespace {

double octile(int dr, int dc) {
  const int a = std::abs(dr), b = std::abs(dc);
  return std::max(a, b) + (M_SQRT2 - 1) * std::min(a, b);
}

// A diagonal move between two obstacle cells that touch at a corner: a line of obstacle cells
// at a slant (a collision mark across a heading, a wall seen obliquely) joins its cells by
// corners, and the path slipped through it: the robot drove into a pane of glass it had marked,
// nine times at one spot (ReactiveBase.CollisionsMapWhatTheDepthMissedAndTheDoorIsPassed).
bool cuts_a_corner(const OccupancyMap& map, const Cell& from, int dr, int dc) {
  if (dr == 0 || dc == 0) return false;
  return map.state(Cell{from.row + dr, from.col}) == CellState::Obstacle &&
         map.state(Cell{from.row, from.col + dc}) == CellState::Obstacle;
}

}  // namespace

std::optional<Path> Planner::plan(const OccupancyMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                  double goal_radius_m) {
  const GridTransform& t = map.transform();
  const Cell s = t.world_to_cell(start.x(), start.y());
  const Cell g = t.world_to_cell(goal.x(), goal.y());
  if (!map.contains(s) || !map.contains(g)) return std::nullopt;
  // Search window: what was explored, the start and the goal, plus a margin.
  CellBounds window = map.explored_bounds();
  window.include(s);
  window.include(g);
  window = window.grown(static_cast<int>(config_.search_margin_m / t.resolution), map.rows(), map.cols());
  const int rows = window.row_max - window.row_min + 1, cols = window.col_max - window.col_min + 1;
  const size_t n = static_cast<size_t>(rows) * cols;
  cost_.assign(n, std::numeric_limits<float>::infinity());
  parent_.assign(n, -1);
  closed_.assign(n, 0);
  auto local = [&](const Cell& c) { return (c.row - window.row_min) * cols + (c.col - window.col_min); };
  auto cell_of = [&](int i) { return Cell{window.row_min + i / cols, window.col_min + i % cols}; };
  const double goal_radius_cells = goal_radius_m / t.resolution;
  auto heuristic = [&](const Cell& c) {
    return std::max(0.0, octile(c.row - g.row, c.col - g.col) - goal_radius_cells);
  };
  auto is_goal = [&](const Cell& c) { return offset_within(c.row - g.row, c.col - g.col, goal_radius_cells); };

  // std::greater on (f, local index), so that the smallest is on top, spelled out: C++20's
  // pair comparison goes through <=> (a partial ordering of the doubles), which decides by f
  // unless the two f are equal, and then by the index; unordered (a NaN) is not greater. The
  // same answers without the three-way compare's branches.
  const auto min_heap_order = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  };
  const auto push = [&](double f, int j) {
    open_.emplace_back(f, j);
    std::push_heap(open_.begin(), open_.end(), min_heap_order);
  };
  open_.clear();
  cost_[local(s)] = 0;
  push(heuristic(s), local(s));
  int reached = -1;
  while (!open_.empty()) {
    const int i = open_.front().second;
    std::pop_heap(open_.begin(), open_.end(), min_heap_order);
    open_.pop_back();
    if (closed_[i]) continue;
    closed_[i] = 1;
    const Cell c = cell_of(i);
    if (is_goal(c)) {
      reached = i;
      break;
    }
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const Cell nb{c.row + dr, c.col + dc};
        if (nb.row < window.row_min || nb.row > window.row_max || nb.col < window.col_min || nb.col > window.col_max) {
          continue;
        }
        const CellState state = map.state(nb);
        if (state == CellState::Obstacle || cuts_a_corner(map, c, dr, dc)) continue;
        double step = (dr != 0 && dc != 0) ? M_SQRT2 : 1.0;
        double extra = 0;
        if (map.inflated(nb)) extra += config_.inflated_cost;
        if (state == CellState::Unknown) extra += config_.unknown_cost;
        step *= 1.0 + extra;
        const int j = local(nb);
        const float candidate = static_cast<float>(cost_[i] + step);
        if (candidate < cost_[j]) {
          cost_[j] = candidate;
          parent_[j] = i;
          push(candidate + heuristic(nb), j);
        }
      }
    }
  }
  if (reached < 0) return std::nullopt;
  Path path;
  path.cost = cost_[reached];
  for (int i = reached; i >= 0; i = parent_[i]) path.cells.push_back(cell_of(i));
  std::reverse(path.cells.begin(), path.cells.end());
  for (const Cell& c : path.cells) path.points.push_back(t.cell_center(c));
  for (size_t k = 1; k < path.points.size(); ++k) path.length_m += (path.points[k] - path.points[k - 1]).norm();
  return path;
}

ActionKind face(double yaw, double heading_rad, double threshold_rad) {
  const double error = wrap_angle(heading_rad - yaw);
  if (error > threshold_rad) return ActionKind::TurnLeft;
  if (error < -threshold_rad) return ActionKind::TurnRight;
  return ActionKind::MoveForward;
}

namespace {

// Inflated cells on the straight line between two cells, or -1 when it crosses an obstacle
// (cells sampled at half-cell spacing: the line cannot slip between two cells unseen).
int inflated_on_line(const OccupancyMap& map, const Cell& from, const Cell& to) {
  const int steps = 2 * std::max(std::abs(to.row - from.row), std::abs(to.col - from.col));
  int inflated = 0;
  Cell last{-1, -1};
  for (int k = 0; k <= steps; ++k) {
    const double u = steps == 0 ? 0.0 : static_cast<double>(k) / steps;
    const Cell c{static_cast<int>(std::lround(from.row + u * (to.row - from.row))),
                 static_cast<int>(std::lround(from.col + u * (to.col - from.col)))};
    if (c.row == last.row && c.col == last.col) continue;
    last = c;
    if (!map.contains(c) || map.state(c) == CellState::Obstacle) return -1;
    inflated += map.inflated(c) ? 1 : 0;
  }
  return inflated;
}

// The path point the robot has got to: the first one the next point is farther from. The path
// was planned where the robot stood up to replan_interval steps ago, and the points before this
// one are behind it (the nearest point overall could be a later stretch of a path that doubles
// back past a wall).
size_t progress_along(const Path& path, const Eigen::Vector2d& here) {
  size_t k = 0;
  while (k + 1 < path.points.size() && (path.points[k + 1] - here).norm() <= (path.points[k] - here).norm()) ++k;
  return k;
}

}  // namespace

ActionKind follow_path(const Path& path, const OccupancyMap& map, double x, double y, double yaw,
                       const PlannerConfig& config) {
  const Eigen::Vector2d here(x, y);
  const size_t from = progress_along(path, here);
  // The first path point ahead at least the lookahead away (or the last point) ...
  size_t aim = path.points.size() - 1;
  for (size_t k = from; k < path.points.size(); ++k) {
    if ((path.points[k] - here).norm() >= config.lookahead_m) {
      aim = k;
      break;
    }
  }
  // ... or a farther one the robot can head straight for. An 8-connected path turns in 45°
  // steps, and aiming half a metre along it made the heading swing past the turn threshold
  // and back: half the steps of a run were turns, one in sixteen undoing the one before.
  if (!path.cells.empty() && path.cells.size() == path.points.size()) {
    const Cell start = path.cells[from];
    int inflated_on_path = map.inflated(start) ? 1 : 0;
    for (size_t k = from + 1; k < path.points.size(); ++k) {
      inflated_on_path += map.inflated(path.cells[k]) ? 1 : 0;
      if ((path.points[k] - here).norm() > config.lookahead_max_m) break;
      if (k <= aim) continue;
      const int on_line = inflated_on_line(map, start, path.cells[k]);
      if (on_line >= 0 && on_line <= inflated_on_path) aim = k;
    }
  }
  const Eigen::Vector2d d = path.points[aim] - here;
  return face(yaw, std::atan2(d.y(), d.x()), config.turn_threshold_rad);
}

}  // namespace fsnav::reactive_base
