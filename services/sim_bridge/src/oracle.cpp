#include "fsnav/sim_bridge/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <queue>
#include <set>

namespace fsnav::sim_bridge {

namespace {

using nlohmann::json;

OracleAnswer error(const std::string& what) { return {false, json{{"error", what}}.dump()}; }

size_t floor_position(const building::Building& b, int index) {
  for (size_t p = 0; p < b.floors.size(); ++p)
    if (b.floors[p].index == index) return p;
  return b.floors.size();
}

// Geodesic to the goal from a point that may sit just off the navigable mask (frontiers
// lie on the explored boundary): the best value within 0.5 m.
float goal_distance_near(const Episode& e, int floor, double x, double y) {
  const building::Floor& f = *e.building().floor(floor);
  const Cell c = f.grid.world_to_cell(x, y);
  const int reach = static_cast<int>(std::ceil(0.5 / f.grid.resolution));
  float best = kUnreachable;
  for (int dr = -reach; dr <= reach; ++dr)
    for (int dc = -reach; dc <= reach; ++dc) {
      if (dr * dr + dc * dc > reach * reach) continue;
      const float d = e.goal().distance.at(floor, {c.row + dr, c.col + dc});
      if (std::isfinite(d)) best = std::min(best, d + static_cast<float>(std::hypot(dr, dc) * f.grid.resolution));
    }
  return best;
}

OracleAnswer behind_frontier(const Episode& e, const OracleQuestion& q) {
  const building::Building& b = e.building();
  const building::Floor& f = *b.floor(q.floor);
  const double fx = q.x - q.from_x, fy = q.y - q.from_y;  // robot -> frontier
  auto beyond = [&](double x, double y) { return (x - q.x) * fx + (y - q.y) * fy >= 0; };
  constexpr double kRadius = 4.0;
  std::set<std::string> rooms, objects;
  for (const auto& o : b.objects) {
    if (o.floor != q.floor || o.distance_to(q.x, q.y) > kRadius || !beyond(o.centre_x(), o.centre_y())) continue;
    objects.insert(o.category);
  }
  // Unexplored navigable area reachable from the frontier within 4 m, beyond it.
  const size_t p = floor_position(b, q.floor);
  const auto& explored = e.explored()[p];
  const Cell start = f.grid.world_to_cell(q.x, q.y);
  const int reach = static_cast<int>(kRadius / f.grid.resolution);
  size_t unexplored = 0;
  std::vector<uint8_t> visited(f.navigable.cells.size(), 0);
  std::queue<Cell> open;
  for (int dr = -2; dr <= 2; ++dr)
    for (int dc = -2; dc <= 2; ++dc)
      if (f.navigable.get(start.row + dr, start.col + dc)) open.push({start.row + dr, start.col + dc});
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop();
    const size_t k = static_cast<size_t>(c.row) * f.cols() + c.col;
    if (visited[k]) continue;
    visited[k] = 1;
    const auto centre = f.grid.cell_center(c);
    if (!beyond(centre.x(), centre.y())) continue;
    const std::string room = f.room_at(c);
    if (room != "none") rooms.insert(room);
    if (!explored[k]) ++unexplored;
    for (const auto& [dr, dc] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const Cell n{c.row + dr, c.col + dc};
      if (std::abs(n.row - start.row) > reach || std::abs(n.col - start.col) > reach) continue;
      if (f.navigable.get(n.row, n.col)) open.push(n);
    }
  }
  const float geodesic = goal_distance_near(e, q.floor, q.x, q.y);
  double straight = 1e9;
  for (size_t i : e.goal().instances_with_view_points) {
    const building::ObjectBox& o = b.objects[i];
    const double dz = b.floor(o.floor)->elevation_m - f.elevation_m;
    straight = std::min(straight, std::hypot(o.distance_to(q.x, q.y), dz));
  }
  json answer{{"geodesic_to_goal_m", std::isfinite(geodesic) ? json(geodesic) : json(nullptr)},
              {"straight_to_goal_m", straight},
              {"rooms", std::vector<std::string>(rooms.begin(), rooms.end())},
              {"objects", std::vector<std::string>(objects.begin(), objects.end())},
              {"goal_within_m", {{"3", geodesic <= 3.0f}, {"6", geodesic <= 6.0f}}},
              {"leads_to_unexplored_m2", unexplored * f.grid.resolution * f.grid.resolution}};
  return {true, answer.dump()};
}

OracleAnswer is_goal_instance(const Episode& e, const OracleQuestion& q) {
  const building::Building& b = e.building();
  bool is_goal = false;
  double nearest = 1e9;
  std::string nearest_category;
  for (const auto& o : b.objects) {
    if (o.floor != q.floor) continue;
    const double d = o.distance_to(q.x, q.y);
    if (o.category == q.category && d <= 0.5) is_goal = true;
    if (d < nearest) nearest = d, nearest_category = o.category;
  }
  return {true, json{{"is_goal", is_goal}, {"nearest_instance_m", nearest_category.empty() ? json(nullptr) : json(nearest)},
                     {"nearest_category", nearest_category}}
                    .dump()};
}

double clearance(const building::Floor& f, double x, double y, double heading, double cap) {
  constexpr double kStep = 0.05;
  double travelled = 0;
  while (travelled + kStep <= cap + 1e-9) {
    if (!f.navigable_at(x + (travelled + kStep) * std::cos(heading), y + (travelled + kStep) * std::sin(heading))) break;
    travelled += kStep;
  }
  return travelled;
}

OracleAnswer free_headings(const Episode& e, const OracleQuestion& q) {
  const building::Floor& f = *e.building().floor(q.floor);
  json headings = json::array(), clear = json::array();
  for (int k = 0; k < 12; ++k) {
    const double h = wrap_angle(q.yaw + k * M_PI / 6.0);
    headings.push_back(h);
    clear.push_back(clearance(f, q.x, q.y, h, 3.0));
  }
  return {true, json{{"headings_rad", headings}, {"clearance_m", clear}}.dump()};
}

OracleAnswer keyframe_passage(const Episode& e, const OracleQuestion& q) {
  const building::Building& b = e.building();
  const building::Floor& f = *b.floor(q.floor);
  const auto& explored = e.explored()[floor_position(b, q.floor)];
  constexpr double kHfov = 79.0 * M_PI / 180.0, kRange = 5.0;
  // Visible navigable cells of the view (2-D rays against solid cells) that touch navigable
  // cells the robot has not explored: the edge of a region not yet visited.
  double sx = 0, sy = 0;
  int count = 0;
  std::vector<uint8_t> counted(f.navigable.cells.size(), 0);
  for (int n = 0; n <= 80; ++n) {
    const double h = q.yaw + kHfov * (n / 80.0 - 0.5);
    for (double s = 0.1; s <= kRange; s += f.grid.resolution) {
      const double x = q.x + s * std::cos(h), y = q.y + s * std::sin(h);
      const Cell c = f.grid.world_to_cell(x, y);
      if (blocks_sight(b, f, c.row, c.col)) break;  // a wall or tall furniture ends the ray
      const size_t k = static_cast<size_t>(c.row) * f.cols() + c.col;
      if (!f.navigable.at(c.row, c.col) || counted[k]) continue;
      counted[k] = 1;
      bool edge = false;
      for (const auto& [dr, dc] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (f.navigable.get(c.row + dr, c.col + dc) && !explored[static_cast<size_t>(c.row + dr) * f.cols() + c.col + dc]) edge = true;
      if (edge) sx += x, sy += y, ++count;
    }
  }
  constexpr int kMinEdgeCells = 8;  // 0.4 m of boundary: ignore speckle
  if (count < kMinEdgeCells) return {true, json{{"shows_passage", false}, {"passage_x", nullptr}, {"passage_y", nullptr}, {"kind", nullptr}}.dump()};
  const double px = sx / count, py = sy / count;
  std::string kind = "opening";
  for (const building::Stair& s : b.stairs)
    if ((s.lower_floor == q.floor || s.upper_floor == q.floor) && std::hypot(px - s.bottom_x, py - s.bottom_y) < 2.0) kind = "stairs";
  if (kind == "opening") {
    // A door: solid within 0.7 m on both sides across some direction.
    for (double a = 0; a < M_PI && kind == "opening"; a += M_PI / 8) {
      auto solid_within = [&](double dir) {
        for (double s = 0.05; s <= 0.7; s += 0.05) {
          const Cell c = f.grid.world_to_cell(px + s * std::cos(dir), py + s * std::sin(dir));
          if (!f.navigable.inside(c.row, c.col) || f.solid.at(c.row, c.col)) return true;
        }
        return false;
      };
      if (solid_within(a) && solid_within(a + M_PI)) kind = "door";
    }
  }
  return {true, json{{"shows_passage", true}, {"passage_x", px}, {"passage_y", py}, {"kind", kind}}.dump()};
}

OracleAnswer line_of_sight_answer(const Episode& e, const OracleQuestion& q) {
  const building::Building& b = e.building();
  const building::Floor& f = *b.floor(q.floor);
  json in_sight = json::array();
  for (const auto& [x, y] : q.targets) in_sight.push_back(line_of_sight(b, f, q.x, q.y, x, y, kSightTargetSlackM));
  return {true, json{{"in_sight", in_sight}}.dump()};
}

OracleAnswer goal_floor(const Episode& e, const OracleQuestion& q) {
  const std::string category = q.category.empty() ? e.setup().goal_category : q.category;
  std::set<int> floors;
  if (category == e.setup().goal_category) {
    for (size_t i : e.goal().instances_with_view_points) floors.insert(e.building().objects[i].floor);
  } else {
    for (size_t i : e.building().instances_of(category))
      if (!view_points(e.building(), i).empty()) floors.insert(e.building().objects[i].floor);
  }
  return {true, json{{"goal_floors", std::vector<int>(floors.begin(), floors.end())}, {"robot_floor", e.agent().floor}}.dump()};
}

}  // namespace

OracleAnswer answer_oracle(const Episode& episode, const OracleQuestion& q) {
  if (q.kind != fsnav_msg_ORACLE_GOAL_FLOOR && !episode.building().floor(q.floor))
    return error("floor " + std::to_string(q.floor) + " does not exist in " + episode.building().name);
  switch (q.kind) {
    case fsnav_msg_ORACLE_BEHIND_FRONTIER: return behind_frontier(episode, q);
    case fsnav_msg_ORACLE_IS_GOAL_INSTANCE: return is_goal_instance(episode, q);
    case fsnav_msg_ORACLE_FREE_HEADINGS: return free_headings(episode, q);
    case fsnav_msg_ORACLE_KEYFRAME_PASSAGE: return keyframe_passage(episode, q);
    case fsnav_msg_ORACLE_GOAL_FLOOR: return goal_floor(episode, q);
    case fsnav_msg_ORACLE_LINE_OF_SIGHT: return line_of_sight_answer(episode, q);
  }
  return error("unknown oracle kind");
}

}  // namespace fsnav::sim_bridge
