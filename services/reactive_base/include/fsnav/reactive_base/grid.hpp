#pragma once
// A dense row-major 2-D grid over a floor's GridTransform.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

#include <sys/mman.h>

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

// A large grid's cells live in their own anonymous mapping: a floor's grids (tens of MB at 60 m
// and 5 cm) come as the kernel's zero pages, so the cells a floor never reaches cost neither a
// fill nor a page, where a vector wrote every cell once more. Not calloc: once a freed block
// of that size raised glibc's dynamic mmap threshold (the first episode's), the next
// episode's grids came from the heap, which calloc clears with a memset over every page.
// Small grids (tests, narrow floors) are calloc'd. A fill other than all-zero bytes is written.
template <class T>
class Grid {
  static_assert(std::is_trivially_copyable_v<T>, "a grid's cells are plain values");

 public:
  Grid() = default;
  Grid(int rows, int cols, T fill) : rows_(rows), cols_(cols), data_(allocate(size())) {
    if (!all_zero_bytes(fill)) std::fill_n(data_.get(), size(), fill);
  }
  Grid(const Grid& other) : rows_(other.rows_), cols_(other.cols_), data_(allocate(size())) {
    std::copy_n(other.data(), size(), data_.get());
  }
  Grid(Grid&& other) noexcept
      : rows_(std::exchange(other.rows_, 0)), cols_(std::exchange(other.cols_, 0)), data_(std::move(other.data_)) {}
  Grid& operator=(Grid other) noexcept {
    std::swap(rows_, other.rows_);
    std::swap(cols_, other.cols_);
    std::swap(data_, other.data_);
    return *this;
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool contains(const Cell& c) const { return c.row >= 0 && c.col >= 0 && c.row < rows_ && c.col < cols_; }
  T& operator[](const Cell& c) { return data_[index(c)]; }
  const T& operator[](const Cell& c) const { return data_[index(c)]; }
  size_t index(const Cell& c) const { return static_cast<size_t>(c.row) * cols_ + c.col; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }

 private:
  static constexpr size_t kMappedBytes = size_t{1} << 20;  // from here on, a mapping of its own
  struct Free {
    size_t mapped_bytes = 0;  // 0: calloc'd
    void operator()(T* p) const {
      if (mapped_bytes > 0)
        munmap(p, mapped_bytes);
      else
        std::free(p);
    }
  };
  size_t size() const { return static_cast<size_t>(rows_) * static_cast<size_t>(cols_); }
  static std::unique_ptr<T[], Free> allocate(size_t n) {
    const size_t bytes = std::max<size_t>(n, 1) * sizeof(T);
    if (bytes >= kMappedBytes) {
      void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      return std::unique_ptr<T[], Free>(static_cast<T*>(p), Free{bytes});
    }
    void* p = std::calloc(std::max<size_t>(n, 1), sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    return std::unique_ptr<T[], Free>(static_cast<T*>(p));
  }
  static bool all_zero_bytes(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    return std::all_of(std::begin(bytes), std::end(bytes), [](unsigned char b) { return b == 0; });
  }

  int rows_ = 0;
  int cols_ = 0;
  std::unique_ptr<T[], Free> data_;
};

}  // namespace fsnav::reactive_base
