#pragma once
// A dense row-major 2-D grid over a floor's GridTransform.
#include <vector>

#include "fsnav/common/geometry.hpp"

namespace fsnav::reactive_base {

// Inclusive cell bounds of the part of a grid that has been touched.
struct CellBounds {
  int row_min = 0;
  int row_max = -1;
  int col_min = 0;
  int col_max = -1;
  bool empty() const { return row_max < row_min; }
  void include(const Cell& c) {
    if (empty()) {
      row_min = row_max = c.row;
      col_min = col_max = c.col;
      return;
    }
    row_min = std::min(row_min, c.row);
    row_max = std::max(row_max, c.row);
    col_min = std::min(col_min, c.col);
    col_max = std::max(col_max, c.col);
  }
  CellBounds grown(int margin, int rows, int cols) const {
    if (empty()) return *this;
    return CellBounds{std::max(0, row_min - margin), std::min(rows - 1, row_max + margin),
                      std::max(0, col_min - margin), std::min(cols - 1, col_max + margin)};
  }
};

template <class T>
class Grid {
 public:
  Grid() = default;
  Grid(int rows, int cols, T fill) : rows_(rows), cols_(cols), data_(static_cast<size_t>(rows) * cols, fill) {}

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool contains(const Cell& c) const { return c.row >= 0 && c.col >= 0 && c.row < rows_ && c.col < cols_; }
  T& operator[](const Cell& c) { return data_[index(c)]; }
  const T& operator[](const Cell& c) const { return data_[index(c)]; }
  size_t index(const Cell& c) const { return static_cast<size_t>(c.row) * cols_ + c.col; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<T> data_;
};

}  // namespace fsnav::reactive_base
