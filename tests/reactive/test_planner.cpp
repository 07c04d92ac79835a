#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "fsnav/reactive_base/cell_offset.hpp"
#include "fsnav/reactive_base/planner.hpp"

namespace fsnav::reactive_base {
namespace {

OccupancyMap free_map(double agent_radius = 0.0) {
  OccupancyMap map(GridTransform{0, 0, 0.05}, 60, 60, agent_radius);
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 60; ++c) map.mark_free(Cell{r, c});
  }
  return map;
}

Eigen::Vector2d centre(const OccupancyMap& map, int r, int c) { return map.transform().cell_center(Cell{r, c}); }

TEST(Planner, StraightLineInOpenSpace) {
  const OccupancyMap map = free_map();
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 10, 30), 0.0);
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->cost, 20.0, 1e-4);
  EXPECT_EQ(path->cells.size(), 21u);
  EXPECT_NEAR(path->length_m, 1.0, 1e-9);
}

TEST(Planner, KnownShortestPathAroundAWall) {
  OccupancyMap map = free_map();
  for (int r = 0; r <= 15; ++r) map.mark_obstacle(Cell{r, 20});
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 10, 30), 0.0);
  ASSERT_TRUE(path);
  // Two octile legs through the gap cell (16, 20): 2 × (10 + (√2 − 1)·6).
  EXPECT_NEAR(path->cost, 2 * (10 + (M_SQRT2 - 1) * 6), 1e-3);
  for (const Cell& c : path->cells) EXPECT_NE(map.state(c), CellState::Obstacle);
  EXPECT_EQ(path->cells.back(), (Cell{10, 30}));
}

TEST(Planner, InflationBandCostsExtraAndGoalRadiusEndsEarly) {
  OccupancyMap map = free_map(0.18);
  for (int c = 0; c < 60; ++c) map.mark_obstacle(Cell{12, c});  // wall 2 cells beside the straight line
  PlannerConfig config;
  config.inflated_cost = 8;
  Planner planner(config);
  const auto path = planner.plan(map, centre(map, 20, 10), centre(map, 20, 30), 0.5);
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->cost, 10.0, 1e-4);  // stops 10 cells (0.5 m) short of the goal
  const auto blocked = planner.plan(map, centre(map, 20, 10), centre(map, 5, 10), 0.0);
  EXPECT_FALSE(blocked.has_value());    // beyond a full wall
}

// offset_within is hypot(dr, dc) <= radius, which it replaced in the planner's goal test and
// the value map's disc: every offset up to 80 cells against radii on the offsets' own lengths
// (Pythagorean triples land exactly on integers), a hair either side, halves, and odd radii.
TEST(CellOffset, WithinIsHypotsComparison) {
  std::vector<double> radii{0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), 0.5, 1e-300, 3.6, 9.0};
  for (int n = 0; n <= 2 * 80 * 80; n += 7) {
    const double length = std::sqrt(static_cast<double>(n));
    radii.insert(radii.end(), {length, std::nextafter(length, 0.0), std::nextafter(length, 1e9), length + 1e-12});
  }
  for (int k = 0; k <= 160; ++k) radii.push_back(k / 2.0);
  int checked = 0;
  for (const double radius : radii) {
    for (int dr = -80; dr <= 80; dr += 1) {
      for (int dc = -80; dc <= 80; dc += 3) {
        ASSERT_EQ(offset_within(dr, dc, radius), std::hypot(dr, dc) <= radius)
            << dr << " " << dc << " radius " << radius;
        ++checked;
      }
    }
  }
  for (int dr = 0; dr <= 100; ++dr)  // every offset, on the integer radii (the value map's)
    for (int dc = 0; dc <= 100; ++dc)
      for (int radius = 0; radius <= 142; radius += 1) ASSERT_EQ(offset_within(dr, dc, radius), std::hypot(dr, dc) <= radius);
  EXPECT_GT(checked, 1000000);
}

// The planner keeps its buffers (and its open list) between calls: a planner that planned
// elsewhere before finds the same path, bit for bit, as a new one.
TEST(Planner, AReusedPlannerPlansAsANewOne) {
  OccupancyMap map = free_map(0.1);
  for (int r = 0; r <= 40; ++r) map.mark_obstacle(Cell{r, 25});
  for (int c = 30; c < 60; ++c) map.mark_obstacle(Cell{35, c});
  Planner reused(PlannerConfig{});
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector2d from = centre(map, 5 + 3 * k, 5 + k), to = centre(map, 50 - 2 * k, 45 - k);
    Planner fresh(PlannerConfig{});
    const auto want = fresh.plan(map, from, to, 0.05 * (k % 4));
    const auto got = reused.plan(map, from, to, 0.05 * (k % 4));
    ASSERT_EQ(want.has_value(), got.has_value()) << k;
    if (!want) continue;
    EXPECT_EQ(want->cost, got->cost) << k;
    ASSERT_EQ(want->cells.size(), got->cells.size()) << k;
    for (size_t i = 0; i < want->cells.size(); ++i) ASSERT_TRUE(want->cells[i] == got->cells[i]) << k << " " << i;
  }
}

// The search as it was written with a std::priority_queue<pair<double, int>, ..., std::greater<>>
// and hypot's goal test: the reference for the planner's own open list and comparison.
std::optional<std::vector<Cell>> reference_plan(const OccupancyMap& map, const Eigen::Vector2d& start,
                                                const Eigen::Vector2d& goal, double goal_radius_m,
                                                const PlannerConfig& config, float& cost_out) {
  const GridTransform& t = map.transform();
  const Cell s = t.world_to_cell(start.x(), start.y()), g = t.world_to_cell(goal.x(), goal.y());
  if (!map.contains(s) || !map.contains(g)) return std::nullopt;
  CellBounds window = map.explored_bounds();
  window.include(s);
  window.include(g);
  window = window.grown(static_cast<int>(config.search_margin_m / t.resolution), map.rows(), map.cols());
  const int cols = window.col_max - window.col_min + 1;
  const size_t n = static_cast<size_t>(window.row_max - window.row_min + 1) * cols;
  std::vector<float> cost(n, std::numeric_limits<float>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  const auto local = [&](const Cell& c) { return (c.row - window.row_min) * cols + (c.col - window.col_min); };
  const auto cell_of = [&](int i) { return Cell{window.row_min + i / cols, window.col_min + i % cols}; };
  const double goal_cells = goal_radius_m / t.resolution;
  const auto heuristic = [&](const Cell& c) {
    const int a = std::abs(c.row - g.row), b = std::abs(c.col - g.col);
    return std::max(0.0, std::max(a, b) + (M_SQRT2 - 1) * std::min(a, b) - goal_cells);
  };
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> open;
  cost[local(s)] = 0;
  open.emplace(heuristic(s), local(s));
  int reached = -1;
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    const Cell c = cell_of(i);
    if (std::hypot(c.row - g.row, c.col - g.col) <= goal_cells) {
      reached = i;
      break;
    }
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell nb{c.row + dr, c.col + dc};
        if ((dr == 0 && dc == 0) || nb.row < window.row_min || nb.row > window.row_max ||
            nb.col < window.col_min || nb.col > window.col_max)
          continue;
        const CellState state = map.state(nb);
        if (state == CellState::Obstacle) continue;
        const bool corner_cut = dr != 0 && dc != 0 && map.state(Cell{c.row + dr, c.col}) == CellState::Obstacle &&
                                map.state(Cell{c.row, c.col + dc}) == CellState::Obstacle;
        if (corner_cut) continue;
        double step = (dr != 0 && dc != 0) ? M_SQRT2 : 1.0;
        double extra = 0;
        if (map.inflated(nb)) extra += config.inflated_cost;
        if (state == CellState::Unknown) extra += config.unknown_cost;
        step *= 1.0 + extra;
        const int j = local(nb);
        const float candidate = static_cast<float>(cost[i] + step);
        if (candidate < cost[j]) {
          cost[j] = candidate;
          parent[j] = i;
          open.emplace(candidate + heuristic(nb), j);
        }
      }
  }
  if (reached < 0) return std::nullopt;
  cost_out = cost[reached];
  std::vector<Cell> cells;
  for (int i = reached; i >= 0; i = parent[i]) cells.push_back(cell_of(i));
  std::reverse(cells.begin(), cells.end());
  return cells;
}

// The planner's paths are the reference's, cell for cell, on random maps (free, unknown and
// obstacle cells, an inflation band; many paths of equal cost, so the heap's order among equal
// f decides), one planner reused for all of them, goal radii from 0 to a few cells.
TEST(Planner, PathsAreThePriorityQueueSearchs) {
  uint32_t state = 21;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<int>(state >> 8);
  };
  const PlannerConfig config;
  Planner planner(config);
  int found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    OccupancyMap map(GridTransform{0, 0, 0.05}, 70, 70, trial % 2 ? 0.1 : 0.0);
    const int obstacles = next() % 12;
    for (int r = 5; r < 65; ++r)
      for (int c = 5; c < 65; ++c) {
        const int roll = next() % 100;
        if (roll < obstacles) map.mark_obstacle(Cell{r, c});
        else if (roll < 85) map.mark_free(Cell{r, c});
      }
    const Eigen::Vector2d from = centre(map, 5 + next() % 60, 5 + next() % 60);
    const Eigen::Vector2d to = centre(map, 5 + next() % 60, 5 + next() % 60);
    const double radius = 0.05 * (next() % 5) + (trial % 3 == 0 ? 0.0 : 0.013);
    float want_cost = 0;
    const auto want = reference_plan(map, from, to, radius, config, want_cost);
    const auto got = planner.plan(map, from, to, radius);
    ASSERT_EQ(want.has_value(), got.has_value()) << "trial " << trial;
    if (!want) continue;
    ++found;
    EXPECT_EQ(got->cost, want_cost) << "trial " << trial;
    ASSERT_EQ(got->cells.size(), want->size()) << "trial " << trial;
    for (size_t i = 0; i < want->size(); ++i) ASSERT_TRUE(got->cells[i] == (*want)[i]) << "trial " << trial << " " << i;
  }
  EXPECT_GT(found, 40);
}

// A slanted line of obstacle cells joined only by their corners is a wall: no diagonal move
// slips between two cells that touch at a corner.
TEST(Planner, NeverSlipsThroughADiagonalLineOfObstacles) {
  OccupancyMap map = free_map();
  for (int k = 0; k < 60; ++k) map.mark_obstacle(Cell{k, 59 - k});  // the anti-diagonal, corner to corner
  Planner planner(PlannerConfig{});
  EXPECT_FALSE(planner.plan(map, centre(map, 10, 10), centre(map, 50, 50), 0.0))
      << "the two halves are apart";
  map.mark_free(Cell{30, 29});  // a gap of one cell
  EXPECT_TRUE(planner.plan(map, centre(map, 10, 10), centre(map, 50, 50), 0.0));
}

TEST(Follower, TurnsTowardThePathThenMovesForward) {
  const OccupancyMap map = free_map();
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 40, 10), 0.0);  // due north (+y)
  ASSERT_TRUE(path);
  const Eigen::Vector2d s = centre(map, 10, 10);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), 0.0, PlannerConfig{}), ActionKind::TurnLeft);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), M_PI, PlannerConfig{}), ActionKind::TurnRight);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), M_PI / 2 + 0.2, PlannerConfig{}), ActionKind::MoveForward);
}

// An 8-connected path to a goal 8° off an axis starts with diagonals. Facing a little right
// of the goal, the robot moves on: it aims at the path pulled straight (within 10° of the
// goal), not at the point half a metre along it (22° off, past the turn threshold).
TEST(Follower, AimsAtThePathPulledStraight) {
  const OccupancyMap map = free_map();
  Planner planner(PlannerConfig{});
  const Eigen::Vector2d s = centre(map, 10, 10), g = centre(map, 15, 45);
  const auto path = planner.plan(map, s, g, 0.0);
  ASSERT_TRUE(path);
  const double yaw = std::atan2(g.y() - s.y(), g.x() - s.x()) - 0.15;
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), yaw, PlannerConfig{}), ActionKind::MoveForward);
  PlannerConfig unpulled;
  unpulled.lookahead_max_m = unpulled.lookahead_m;
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), yaw, unpulled), ActionKind::TurnLeft);
}

// The straight line never cuts a wall's corner the path goes round.
TEST(Follower, NeverAimsThroughAWall) {
  OccupancyMap map = free_map();
  for (int r = 0; r <= 15; ++r) map.mark_obstacle(Cell{r, 20});
  Planner planner(PlannerConfig{});
  const Eigen::Vector2d s = centre(map, 10, 10), g = centre(map, 10, 30);
  const auto path = planner.plan(map, s, g, 0.0);
  ASSERT_TRUE(path);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), 0.0, PlannerConfig{}), ActionKind::TurnLeft)
      << "facing the goal through the wall, it turns toward the gap";
}

// The follower keeps a path for a few steps (replan_interval), so the robot is partway along
// it. Looking ahead from the path's start made a robot that had gone round a wall's end aim
// back at where it set off: two turns away, two back after the replan (hm3d-like b18: 12 of
// one episode's 30 turn reversals).
TEST(Follower, LooksAheadFromWhereTheRobotIsOnTheKeptPath) {
  OccupancyMap map = free_map();
  for (int r = 0; r <= 15; ++r) map.mark_obstacle(Cell{r, 20});
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 10, 30), 0.0);
  ASSERT_TRUE(path);
  size_t top = 0;  // round the wall's end: the path's northernmost point
  for (size_t k = 0; k < path->cells.size(); ++k)
    if (path->cells[k].row > path->cells[top].row) top = k;
  ASSERT_LT(top + 8, path->points.size());
  const Eigen::Vector2d here = path->points[top], ahead = path->points[top + 8] - here;
  EXPECT_EQ(follow_path(*path, map, here.x(), here.y(), std::atan2(ahead.y(), ahead.x()), PlannerConfig{}),
            ActionKind::MoveForward)
      << "facing along the path ahead, it moves on";
}

}  // namespace
}  // namespace fsnav::reactive_base
