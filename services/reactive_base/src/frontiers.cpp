#include "fsnav/reactive_base/frontiers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace fsnav::reactive_base {
namespace {

// A component's bounding box, in map cells.
struct CellBox {
  int row0 = 0, col0 = 0, rows = 0, cols = 0;
  bool contains(int r, int c) const { return r >= row0 && c >= col0 && r < row0 + rows && c < col0 + cols; }
  size_t area() const { return static_cast<size_t>(rows) * cols; }
};

// Breadth-first distances (8-connected) inside one component (`member`), from `source`.
template <class Member>
std::vector<int> bfs(const Member& member, const CellBox& box, const Cell& source, std::vector<int>& parent) {
  std::vector<int> distance(box.area(), -1);
  parent.assign(distance.size(), -1);
  auto local = [&](int r, int c) { return (r - box.row0) * box.cols + (c - box.col0); };
  // First in, first out: the cells in the order they were reached, `head` the next to expand.
  std::vector<Cell> queue{source};
  distance[local(source.row, source.col)] = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = c.row + dr, col = c.col + dc;
        if (!box.contains(r, col) || !member(r, col)) continue;
        const int i = local(r, col);
        if (distance[i] >= 0) continue;
        distance[i] = distance[local(c.row, c.col)] + 1;
        parent[i] = local(c.row, c.col);
        queue.push_back(Cell{r, col});
      }
    }
  }
  return distance;
}

// The cell half-way along the longest path through the component (its arc-length midpoint).
template <class Member>
Cell arc_midpoint(const Member& member, const CellBox& box, const Cell& any) {
  std::vector<int> parent;
  auto farthest = [&](const std::vector<int>& distance) {
    int best = 0;
    for (size_t i = 0; i < distance.size(); ++i) {
      if (distance[i] > distance[static_cast<size_t>(best)]) best = static_cast<int>(i);
    }
    return best;
  };
  auto to_cell = [&](int i) { return Cell{box.row0 + i / box.cols, box.col0 + i % box.cols}; };
  const Cell end_a = to_cell(farthest(bfs(member, box, any, parent)));
  const std::vector<int> distance = bfs(member, box, end_a, parent);
  int walk = farthest(distance);
  const int half = distance[static_cast<size_t>(walk)] / 2;
  while (distance[static_cast<size_t>(walk)] > half) walk = parent[static_cast<size_t>(walk)];
  return to_cell(walk);
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) i = parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
  return i;
}

// One 8-connected run of frontier cells.
struct Component {
  long order_key = std::numeric_limits<long>::max();
  long first_raster = std::numeric_limits<long>::max();
  Cell first;
  int area = 0;
  int row_min = std::numeric_limits<int>::max(), row_max = -1;
  int col_min = std::numeric_limits<int>::max(), col_max = -1;
};

}  // namespace

// The frontier cells are the map's frontier candidates (kept as cells change), less the
// inflation band unless it is allowed; their 8-connected runs by union-find. The runs come out
// in the order OpenCV's connectedComponentsWithStats numbered them when it labelled the
// explored box grown by one cell (the order of their first 2×2 block of that box, blocks in
// raster order), each with its raster-first cell as the midpoint search's start, so the
// frontiers are the same as that extraction's.
std::vector<Frontier> extract_frontiers(const OccupancyMap& map, int min_size_cells, FrontierCells cells) {
  const bool band_allowed = cells == FrontierCells::IncludingInflation;
  const CellBounds roi = map.explored_bounds().grown(1, map.rows(), map.cols());
  if (roi.empty()) return {};
  const std::vector<Cell>& candidates = map.frontier_candidates();
  const int n = static_cast<int>(candidates.size());
  std::vector<int> parent(static_cast<size_t>(n), -1);  // -1: not a frontier cell under this rule
  for (int i = 0; i < n; ++i) {
    if (band_allowed || !map.inflated(candidates[static_cast<size_t>(i)])) parent[static_cast<size_t>(i)] = i;
  }
  const auto frontier_index = [&](int r, int c) {
    const Cell cell{r, c};
    if (!map.contains(cell)) return -1;
    const int j = map.candidate_index(cell);
    return j >= 0 && parent[static_cast<size_t>(j)] >= 0 ? j : -1;
  };
  // Each 8-adjacent pair once: from its later cell to the earlier neighbours in raster order.
  static constexpr int kEarlier[4][2] = {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1}};
  for (int i = 0; i < n; ++i) {
    if (parent[static_cast<size_t>(i)] < 0) continue;
    const Cell& c = candidates[static_cast<size_t>(i)];
    for (const auto& d : kEarlier) {
      const int j = frontier_index(c.row + d[0], c.col + d[1]);
      if (j >= 0) parent[static_cast<size_t>(find_root(parent, i))] = find_root(parent, j);
    }
  }
  std::vector<int> component_of(static_cast<size_t>(n), -1);
  std::vector<int> component_of_root(static_cast<size_t>(n), -1);
  std::vector<Component> components;
  for (int i = 0; i < n; ++i) {
    if (parent[static_cast<size_t>(i)] < 0) continue;
    int& k = component_of_root[static_cast<size_t>(find_root(parent, i))];
    if (k < 0) {
      k = static_cast<int>(components.size());
      components.emplace_back();
    }
    component_of[static_cast<size_t>(i)] = k;
    Component& comp = components[static_cast<size_t>(k)];
    const Cell& c = candidates[static_cast<size_t>(i)];
    const long block_row = (c.row - roi.row_min) / 2, block_col = (c.col - roi.col_min) / 2;
    comp.order_key = std::min(comp.order_key, block_row * map.cols() + block_col);
    const long raster = static_cast<long>(c.row) * map.cols() + c.col;
    if (raster < comp.first_raster) {
      comp.first_raster = raster;
      comp.first = c;
    }
    ++comp.area;
    comp.row_min = std::min(comp.row_min, c.row);
    comp.row_max = std::max(comp.row_max, c.row);
    comp.col_min = std::min(comp.col_min, c.col);
    comp.col_max = std::max(comp.col_max, c.col);
  }
  std::vector<int> order(components.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return components[static_cast<size_t>(a)].order_key < components[static_cast<size_t>(b)].order_key;
  });
  std::vector<Frontier> frontiers;
  for (const int k : order) {
    const Component& comp = components[static_cast<size_t>(k)];
    if (comp.area < min_size_cells) continue;
    const CellBox box{comp.row_min, comp.col_min, comp.row_max - comp.row_min + 1, comp.col_max - comp.col_min + 1};
    const auto member = [&](int r, int c) {
      const int j = frontier_index(r, c);
      return j >= 0 && component_of[static_cast<size_t>(j)] == k;
    };
    Frontier f;
    f.waypoint_cell = arc_midpoint(member, box, comp.first);
    f.waypoint = map.transform().cell_center(f.waypoint_cell);
    f.size_cells = comp.area;
    frontiers.push_back(f);
  }
  return frontiers;
}

void FrontierTracker::track(std::vector<Frontier>& frontiers, uint32_t keyframe_id) {
  for (Frontier& f : frontiers) {
    const Frontier* match = nullptr;
    double best = match_radius_m_;
    for (const Frontier& p : previous_) {
      const double d = (p.waypoint - f.waypoint).norm();
      if (d <= best) {
        best = d;
        match = &p;
      }
    }
    if (match) {
      f.id = match->id;
      f.discovery_keyframe_id = match->discovery_keyframe_id;
    } else {
      f.id = next_id_++;
      f.discovery_keyframe_id = keyframe_id;
    }
  }
  previous_ = frontiers;
}

double frontier_utility(const Frontier& frontier, const FrontierConfig& config) {
  const double distance_m = frontier.distance_m - config.stair_search_nearer_m * frontier.stair_room;
  return std::max(frontier.value, config.cue_min_value) - config.distance_weight_per_m * distance_m;
}

std::vector<Frontier>::const_iterator best_frontier(const std::vector<Frontier>& frontiers, const FrontierConfig& config) {
  return std::max_element(frontiers.begin(), frontiers.end(), [&](const Frontier& a, const Frontier& b) {
    const double ua = frontier_utility(a, config), ub = frontier_utility(b, config);
    if (std::abs(ua - ub) > 1e-6) return ua < ub;
    return a.distance_m > b.distance_m;
  });
}

}  // namespace fsnav::reactive_base
