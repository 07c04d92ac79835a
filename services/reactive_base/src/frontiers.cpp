#include "fsnav/reactive_base/frontiers.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace fsnav::reactive_base {
namespace {

bool touches_unknown(const OccupancyMap& map, const Cell& c) {
  static constexpr int kDr[4] = {-1, 1, 0, 0};
  static constexpr int kDc[4] = {0, 0, -1, 1};
  for (int k = 0; k < 4; ++k) {
    const Cell n{c.row + kDr[k], c.col + kDc[k]};
    if (map.contains(n) && map.state(n) == CellState::Unknown) return true;
  }
  return false;
}

// Breadth-first distances (8-connected) inside one component, from `source`.
std::vector<int> bfs(const cv::Mat& labels, int label, const cv::Rect& box, const Cell& source,
                     std::vector<int>& parent) {
  std::vector<int> distance(static_cast<size_t>(box.area()), -1);
  parent.assign(distance.size(), -1);
  auto local = [&](int r, int c) { return (r - box.y) * box.width + (c - box.x); };
  std::deque<Cell> queue{source};
  distance[local(source.row, source.col)] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = c.row + dr, col = c.col + dc;
        if (!box.contains(cv::Point(col, r)) || labels.at<int>(r, col) != label) continue;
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
Cell arc_midpoint(const cv::Mat& labels, int label, const cv::Rect& box, const Cell& any) {
  std::vector<int> parent;
  auto farthest = [&](const std::vector<int>& distance) {
    int best = 0;
    for (size_t i = 0; i < distance.size(); ++i) {
      if (distance[i] > distance[static_cast<size_t>(best)]) best = static_cast<int>(i);
    }
    return best;
  };
  auto to_cell = [&](int i) { return Cell{box.y + i / box.width, box.x + i % box.width}; };
  const Cell end_a = to_cell(farthest(bfs(labels, label, box, any, parent)));
  const std::vector<int> distance = bfs(labels, label, box, end_a, parent);
  int walk = farthest(distance);
  const int half = distance[static_cast<size_t>(walk)] / 2;
  while (distance[static_cast<size_t>(walk)] > half) walk = parent[static_cast<size_t>(walk)];
  return to_cell(walk);
}

}  // namespace

std::vector<Frontier> extract_frontiers(const OccupancyMap& map, int min_size_cells, FrontierCells cells) {
  const bool band_allowed = cells == FrontierCells::IncludingInflation;
  const CellBounds roi = map.explored_bounds().grown(1, map.rows(), map.cols());
  if (roi.empty()) return {};
  const int rows = roi.row_max - roi.row_min + 1, cols = roi.col_max - roi.col_min + 1;
  cv::Mat mask(rows, cols, CV_8U, cv::Scalar(0));
  for (int r = 0; r < rows; ++r) {
    uint8_t* out = mask.ptr<uint8_t>(r);
    for (int c = 0; c < cols; ++c) {
      const Cell cell{roi.row_min + r, roi.col_min + c};
      // Cells in the inflation band are left out: the robot cannot stand there, and gaps in
      // a projected wall would otherwise show up as frontiers.
      if (map.state(cell) == CellState::Free && (band_allowed || !map.inflated(cell)) && touches_unknown(map, cell))
        out[c] = 1;
    }
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Frontier> frontiers;
  for (int label = 1; label < count; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < min_size_cells) continue;
    const cv::Rect box(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                       stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
    Cell any{-1, -1};
    for (int r = box.y; r < box.y + box.height && any.row < 0; ++r) {
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (labels.at<int>(r, c) == label) {
          any = Cell{r, c};
          break;
        }
      }
    }
    const Cell mid = arc_midpoint(labels, label, box, any);
    Frontier f;
    f.waypoint_cell = Cell{mid.row + roi.row_min, mid.col + roi.col_min};
    f.waypoint = map.transform().cell_center(f.waypoint_cell);
    f.size_cells = area;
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
  return std::max(frontier.value, config.cue_min_value) - config.distance_weight_per_m * frontier.distance_m;
}

std::vector<Frontier>::const_iterator best_frontier(const std::vector<Frontier>& frontiers, const FrontierConfig& config) {
  return std::max_element(frontiers.begin(), frontiers.end(), [&](const Frontier& a, const Frontier& b) {
    const double ua = frontier_utility(a, config), ub = frontier_utility(b, config);
    if (std::abs(ua - ub) > 1e-6) return ua < ub;
    return a.distance_m > b.distance_m;
  });
}

}  // namespace fsnav::reactive_base
