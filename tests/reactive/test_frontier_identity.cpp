// The frontiers kept cell by cell (OccupancyMap's candidates, union-find) are those of the
// extraction they replaced, frontier for frontier and in the same order: OpenCV's
// connectedComponentsWithStats over the explored box grown by one cell, each run's waypoint
// at its arc-length midpoint. That extraction is the reference below; the maps are random
// explorations (free discs, obstacle strokes, cells that flip), checked after every stroke.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <deque>
#include <random>

#include "fsnav/reactive_base/frontiers.hpp"

namespace fsnav::reactive_base {
namespace {

bool touches_unknown(const OccupancyMap& map, const Cell& c) {
  for (const Cell& n : {Cell{c.row - 1, c.col}, Cell{c.row + 1, c.col}, Cell{c.row, c.col - 1}, Cell{c.row, c.col + 1}})
    if (map.contains(n) && map.state(n) == CellState::Unknown) return true;
  return false;
}

// Breadth-first distances (8-connected) inside one label of `labels`, from `source`.
std::vector<int> label_bfs(const cv::Mat& labels, int label, const cv::Rect& box, const Cell& source,
                           std::vector<int>& parent) {
  std::vector<int> distance(static_cast<size_t>(box.area()), -1);
  parent.assign(distance.size(), -1);
  auto local = [&](int r, int c) { return (r - box.y) * box.width + (c - box.x); };
  std::deque<Cell> queue{source};
  distance[local(source.row, source.col)] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int dr = -1; dr <= 1; ++dr)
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
  return distance;
}

std::vector<Frontier> reference_frontiers(const OccupancyMap& map, int min_size_cells, FrontierCells cells) {
  const bool band_allowed = cells == FrontierCells::IncludingInflation;
  const CellBounds roi = map.explored_bounds().grown(1, map.rows(), map.cols());
  if (roi.empty()) return {};
  const int rows = roi.row_max - roi.row_min + 1, cols = roi.col_max - roi.col_min + 1;
  cv::Mat mask(rows, cols, CV_8U, cv::Scalar(0));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Cell cell{roi.row_min + r, roi.col_min + c};
      if (map.state(cell) == CellState::Free && (band_allowed || !map.inflated(cell)) && touches_unknown(map, cell))
        mask.at<uint8_t>(r, c) = 1;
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
    for (int r = box.y; r < box.y + box.height && any.row < 0; ++r)
      for (int c = box.x; c < box.x + box.width; ++c)
        if (labels.at<int>(r, c) == label) {
          any = Cell{r, c};
          break;
        }
    std::vector<int> parent;
    const auto farthest = [](const std::vector<int>& d) {
      return static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin());
    };
    const auto to_cell = [&](int i) { return Cell{box.y + i / box.width, box.x + i % box.width}; };
    const Cell end_a = to_cell(farthest(label_bfs(labels, label, box, any, parent)));
    const std::vector<int> distance = label_bfs(labels, label, box, end_a, parent);
    int walk = farthest(distance);
    const int half = distance[static_cast<size_t>(walk)] / 2;
    while (distance[static_cast<size_t>(walk)] > half) walk = parent[static_cast<size_t>(walk)];
    Frontier f;
    f.waypoint_cell = Cell{to_cell(walk).row + roi.row_min, to_cell(walk).col + roi.col_min};
    f.waypoint = map.transform().cell_center(f.waypoint_cell);
    f.size_cells = area;
    frontiers.push_back(f);
  }
  return frontiers;
}

void expect_same(const OccupancyMap& map, int min_size, FrontierCells cells, const std::string& where) {
  const std::vector<Frontier> got = extract_frontiers(map, min_size, cells);
  const std::vector<Frontier> want = reference_frontiers(map, min_size, cells);
  ASSERT_EQ(got.size(), want.size()) << where;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].waypoint_cell, want[i].waypoint_cell) << where << " frontier " << i;
    ASSERT_EQ(got[i].size_cells, want[i].size_cells) << where << " frontier " << i;
    ASSERT_EQ(got[i].waypoint, want[i].waypoint) << where << " frontier " << i;
  }
}

TEST(FrontierIdentity, SameFrontiersInTheSameOrderAsConnectedComponents) {
  std::mt19937 rng(20261224);
  int compared = 0;
  for (int map_index = 0; map_index < 12; ++map_index) {
    const int size = 60 + static_cast<int>(rng() % 80);
    OccupancyMap map(GridTransform{-1.0, 2.0, 0.05}, size, size, 0.05 * static_cast<double>(rng() % 5));
    const auto any_cell = [&] { return Cell{static_cast<int>(rng() % size), static_cast<int>(rng() % size)}; };
    for (int stroke = 0; stroke < 60; ++stroke) {
      const Cell at = any_cell();
      const int kind = static_cast<int>(rng() % 10);
      if (kind < 6) {  // a free disc, as a view's free cells
        const int radius = 1 + static_cast<int>(rng() % 9);
        for (int dr = -radius; dr <= radius; ++dr)
          for (int dc = -radius; dc <= radius; ++dc)
            if (dr * dr + dc * dc <= radius * radius && rng() % 8 != 0) map.mark_free(Cell{at.row + dr, at.col + dc});
      } else if (kind < 9) {  // an obstacle stroke, as a wall's points
        const int length = 2 + static_cast<int>(rng() % 20), dr = static_cast<int>(rng() % 3) - 1,
                  dc = static_cast<int>(rng() % 3) - 1;
        for (int k = 0; k < length; ++k) map.mark_obstacle(Cell{at.row + k * dr, at.col + k * dc});
      } else {  // scattered flips: obstacles cleared by a footprint, free cells hit by a collision
        for (int k = 0; k < 30; ++k) {
          const Cell c = any_cell();
          if (rng() % 2) map.mark_free(c); else map.mark_obstacle(c);
        }
      }
      const std::string where = "map " + std::to_string(map_index) + " stroke " + std::to_string(stroke);
      for (const int min_size : {1, 6}) {
        expect_same(map, min_size, FrontierCells::OutsideInflation, where);
        expect_same(map, min_size, FrontierCells::IncludingInflation, where);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 12 * 60 * 2);
}

}  // namespace
}  // namespace fsnav::reactive_base
