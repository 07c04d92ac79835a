#include "fsnav/sim_bridge/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace fsnav::sim_bridge {

namespace {
size_t position_of(const building::Building& b, int floor_index) {
  for (size_t i = 0; i < b.floors.size(); ++i)
    if (b.floors[i].index == floor_index) return i;
  return b.floors.size();
}
}  // namespace

DistanceField::DistanceField(const building::Building& building) : building_(&building) {
  for (const auto& f : building.floors) distances_.emplace_back(f.navigable.cells.size(), kUnreachable);
}

float DistanceField::at(int floor, const Cell& cell) const {
  if (!building_) return kUnreachable;
  const size_t p = position_of(*building_, floor);
  if (p >= distances_.size()) return kUnreachable;
  const building::Floor& f = building_->floors[p];
  if (!f.navigable.inside(cell.row, cell.col)) return kUnreachable;
  return distances_[p][static_cast<size_t>(cell.row) * f.cols() + cell.col];
}

float DistanceField::at_world(int floor, double x, double y) const {
  if (!building_) return kUnreachable;
  const building::Floor* f = building_->floor(floor);
  return f ? at(floor, f->grid.world_to_cell(x, y)) : kUnreachable;
}

DistanceField geodesic_field(const building::Building& building, const std::vector<FloorCell>& sources) {
  DistanceField field(building);
  using Node = std::pair<float, std::pair<uint32_t, uint32_t>>;  // distance, (floor position, cell)
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  for (const auto& s : sources) {
    const size_t p = position_of(building, s.floor);
    if (p >= building.floors.size()) continue;
    const building::Floor& f = building.floors[p];
    if (!f.navigable.get(s.cell.row, s.cell.col)) continue;
    const size_t k = static_cast<size_t>(s.cell.row) * f.cols() + s.cell.col;
    field.ref(p, k) = 0.0f;
    open.push({0.0f, {static_cast<uint32_t>(p), static_cast<uint32_t>(k)}});
  }
  // Stair links: for each floor position, the cells that continue on another floor.
  std::vector<std::vector<std::pair<size_t, size_t>>> links_from(building.floors.size());
  for (const auto& s : building.stairs) {
    const size_t lo = position_of(building, s.lower_floor), hi = position_of(building, s.upper_floor);
    const building::Floor& fl = building.floors[lo];
    const building::Floor& fu = building.floors[hi];
    for (int r = 0; r < fl.rows(); ++r)
      for (int c = 0; c < fl.cols(); ++c) {
        const auto centre = fl.grid.cell_center({r, c});
        if (!s.contains(centre.x(), centre.y()) || !fl.navigable.at(r, c)) continue;
        const Cell cu = fu.grid.world_to_cell(centre.x(), centre.y());
        if (!fu.navigable.get(cu.row, cu.col)) continue;
        const size_t kl = static_cast<size_t>(r) * fl.cols() + c, ku = static_cast<size_t>(cu.row) * fu.cols() + cu.col;
        links_from[lo].push_back({kl, hi * (1ull << 32) + ku});
        links_from[hi].push_back({ku, lo * (1ull << 32) + kl});
      }
  }
  for (auto& links : links_from) std::sort(links.begin(), links.end());
  const float res = static_cast<float>(building.resolution_m);
  const float diagonal = res * std::sqrt(2.0f);
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    const auto [p, k] = node;
    if (d > field.ref(p, k)) continue;
    const building::Floor& f = building.floors[p];
    const int r = static_cast<int>(k / f.cols()), c = static_cast<int>(k % f.cols());
    auto relax = [&](size_t fp, size_t kk, float nd) {
      if (nd < field.ref(fp, kk)) {
        field.ref(fp, kk) = nd;
        open.push({nd, {static_cast<uint32_t>(fp), static_cast<uint32_t>(kk)}});
      }
    };
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dr && !dc) continue;
        const int nr = r + dr, nc = c + dc;
        if (!f.navigable.get(nr, nc)) continue;
        // No corner cutting: a diagonal step needs both side cells.
        if (dr && dc && (!f.navigable.get(r, nc) || !f.navigable.get(nr, c))) continue;
        relax(p, static_cast<size_t>(nr) * f.cols() + nc, d + ((dr && dc) ? diagonal : res));
      }
    const auto& links = links_from[p];
    for (auto it = std::lower_bound(links.begin(), links.end(), std::pair<size_t, size_t>{k, 0});
         it != links.end() && it->first == k; ++it)
      relax(it->second >> 32, it->second & 0xffffffffull, d);
  }
  return field;
}

bool for_each_cell_on_segment(const GridTransform& grid, double ax, double ay, double bx, double by,
                              const std::function<bool(int, int)>& visit) {
  // Amanatides–Woo traversal in cell units; equal crossing times mean a corner, where the
  // two side cells and the diagonal cell are all entered.
  const double x0 = (ax - grid.origin_x) / grid.resolution, y0 = (ay - grid.origin_y) / grid.resolution;
  const double x1 = (bx - grid.origin_x) / grid.resolution, y1 = (by - grid.origin_y) / grid.resolution;
  int col = static_cast<int>(std::floor(x0)), row = static_cast<int>(std::floor(y0));
  const int end_col = static_cast<int>(std::floor(x1)), end_row = static_cast<int>(std::floor(y1));
  if (!visit(row, col)) return false;
  const double dx = x1 - x0, dy = y1 - y0;
  const int step_c = dx > 0 ? 1 : -1, step_r = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_delta_x = dx != 0 ? std::abs(1.0 / dx) : inf, t_delta_y = dy != 0 ? std::abs(1.0 / dy) : inf;
  double t_max_x = dx != 0 ? ((dx > 0 ? (col + 1 - x0) : (x0 - col)) * t_delta_x) : inf;
  double t_max_y = dy != 0 ? ((dy > 0 ? (row + 1 - y0) : (y0 - row)) * t_delta_y) : inf;
  constexpr double kCornerEps = 1e-9;
  while (row != end_row || col != end_col) {
    const double t = std::min(t_max_x, t_max_y);
    if (t > 1.0) break;
    if (std::abs(t_max_x - t_max_y) < kCornerEps) {
      if (!visit(row, col + step_c) || !visit(row + step_r, col)) return false;
      col += step_c, row += step_r;
      t_max_x += t_delta_x, t_max_y += t_delta_y;
    } else if (t_max_x < t_max_y) {
      col += step_c;
      t_max_x += t_delta_x;
    } else {
      row += step_r;
      t_max_y += t_delta_y;
    }
    if (!visit(row, col)) return false;
  }
  return true;
}

std::vector<int> object_group(const building::Building& building, size_t object_index) {
  std::vector<int> group{static_cast<int>(object_index)};
  const double touch = 1e-6 + 0.5 * building.resolution_m;
  for (size_t g = 0; g < group.size(); ++g) {
    const building::ObjectBox& a = building.objects[static_cast<size_t>(group[g])];
    for (size_t j = 0; j < building.objects.size(); ++j) {
      const building::ObjectBox& b = building.objects[j];
      if (b.category != a.category || b.floor != a.floor) continue;
      if (std::find(group.begin(), group.end(), static_cast<int>(j)) != group.end()) continue;
      const bool touches = b.x_min <= a.x_max + touch && a.x_min <= b.x_max + touch && b.y_min <= a.y_max + touch &&
                           a.y_min <= b.y_max + touch;
      if (touches) group.push_back(static_cast<int>(j));
    }
  }
  return group;
}

bool blocks_sight(const building::Building& b, const building::Floor& f, int r, int c, const std::vector<int>& group) {
  if (!f.navigable.inside(r, c)) return true;
  if (f.solid.at(r, c)) return true;
  for (int j : f.objects_at(r, c)) {
    if (std::find(group.begin(), group.end(), j) != group.end()) continue;
    const building::ObjectBox& o = b.objects[static_cast<size_t>(j)];
    if (o.z_min <= kCameraHeightM && kCameraHeightM <= o.z_max) return true;
  }
  return false;
}

bool line_of_sight(const building::Building& b, const building::Floor& f, double ax, double ay, double bx, double by,
                   double target_slack_m) {
  return for_each_cell_on_segment(f.grid, ax, ay, bx, by, [&](int r, int c) {
    const auto centre = f.grid.cell_center({r, c});
    if (std::hypot(centre.x() - bx, centre.y() - by) <= target_slack_m) return true;
    return !blocks_sight(b, f, r, c);
  });
}

namespace {
bool in_group(const building::Floor& f, int r, int c, const std::vector<int>& group) {
  for (int j : f.objects_at(r, c))
    if (std::find(group.begin(), group.end(), j) != group.end()) return true;
  return false;
}
}  // namespace

std::vector<Cell> view_points(const building::Building& b, size_t object_index, double max_distance_m) {
  const building::ObjectBox& o = b.objects[object_index];
  const building::Floor& f = *b.floor(o.floor);
  const std::vector<int> group = object_group(b, object_index);
  const int self = static_cast<int>(object_index);
  // Exposed cells: cells of this box with a 4-neighbour outside the box that blocks nothing.
  std::vector<Cell> exposed;
  const Cell lo = f.grid.world_to_cell(o.x_min, o.y_min), hi = f.grid.world_to_cell(o.x_max, o.y_max);
  auto in_self = [&](int r, int c) {
    const auto& list = f.objects_at(r, c);
    return std::find(list.begin(), list.end(), self) != list.end();
  };
  for (int r = lo.row; r <= hi.row; ++r)
    for (int c = lo.col; c <= hi.col; ++c) {
      if (!in_self(r, c)) continue;
      static constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& n : kNeighbours) {
        const int nr = r + n[0], nc = c + n[1];
        if (in_self(nr, nc) || !f.navigable.inside(nr, nc) || blocks_sight(b, f, nr, nc, group)) continue;
        exposed.push_back({r, c});
        break;
      }
    }
  std::vector<Cell> out;
  if (exposed.empty()) return out;
  const int reach = static_cast<int>(std::ceil(max_distance_m / b.resolution_m)) + 1;
  for (int r = lo.row - reach; r <= hi.row + reach; ++r)
    for (int c = lo.col - reach; c <= hi.col + reach; ++c) {
      if (!f.navigable.get(r, c)) continue;
      const auto from = f.grid.cell_center({r, c});
      if (o.distance_to(from.x(), from.y()) > max_distance_m) continue;
      // The nearest exposed cell is the likeliest visible one: try it first, then the rest.
      size_t nearest = 0;
      for (size_t i = 1; i < exposed.size(); ++i)
        if (std::abs(exposed[i].row - r) + std::abs(exposed[i].col - c) <
            std::abs(exposed[nearest].row - r) + std::abs(exposed[nearest].col - c))
          nearest = i;
      for (size_t n = 0; n < exposed.size(); ++n) {
        const Cell& target = exposed[n == 0 ? nearest : (n == nearest ? 0 : n)];
        const auto to = f.grid.cell_center(target);
        const bool clear = for_each_cell_on_segment(f.grid, from.x(), from.y(), to.x(), to.y(), [&](int rr, int cc) {
          return in_group(f, rr, cc, group) || !blocks_sight(b, f, rr, cc, group);
        });
        if (clear) {
          out.push_back({r, c});
          break;
        }
      }
    }
  return out;
}

GoalField goal_field(const building::Building& building, const std::string& category, double success_distance_m) {
  GoalField goal;
  for (size_t i : building.instances_of(category)) {
    const auto cells = view_points(building, i, success_distance_m);
    if (cells.empty()) continue;
    goal.instances_with_view_points.push_back(i);
    for (const auto& c : cells) goal.view_points.push_back({building.objects[i].floor, c});
  }
  goal.distance = geodesic_field(building, goal.view_points);
  return goal;
}

std::vector<FloorCell> footprint_region(const building::Building& building, const std::string& category, double success_distance_m) {
  std::vector<FloorCell> region;
  for (const building::Floor& f : building.floors) {
    std::vector<uint8_t> taken(f.navigable.cells.size(), 0);
    for (size_t i : building.instances_of(category)) {
      const building::ObjectBox& o = building.objects[i];
      if (o.floor != f.index) continue;
      const Cell lo = f.grid.world_to_cell(o.x_min - success_distance_m, o.y_min - success_distance_m);
      const Cell hi = f.grid.world_to_cell(o.x_max + success_distance_m, o.y_max + success_distance_m);
      for (int r = lo.row; r <= hi.row; ++r)
        for (int c = lo.col; c <= hi.col; ++c) {
          if (!f.navigable.get(r, c)) continue;
          uint8_t& seen = taken[static_cast<size_t>(r) * f.cols() + c];
          const auto centre = f.grid.cell_center({r, c});
          if (seen || o.distance_to(centre.x(), centre.y()) > success_distance_m) continue;
          seen = 1;
          region.push_back({f.index, {r, c}});
        }
    }
  }
  return region;
}

bool GoalField::reachable_from(int floor, double x, double y) const {
  return std::isfinite(distance.at_world(floor, x, y));
}

}  // namespace fsnav::sim_bridge
