#pragma once
// What the renderer's 2-D march (Renderer::march_rays) reads of a floor's cells, taken once
// per floor. Private to the sim.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "fsnav/building/building.hpp"

namespace fsnav::sim_bridge::raycast {

// What the 2-D march needs of a floor's cells, one byte each in one array one cell wider on
// every side, so that a ray's next cell is one load without bounds checks (a ray stops at the
// first cell outside, so it never steps past the border): outside the masks, solid, with
// objects (object_slot ≥ 0), and the frame's mark of the cells already in seen_cells (clear
// between frames).
struct FloorCells {
  enum : uint8_t { kSolid = 1, kOutside = 2, kObjects = 4, kSeen = 8 };
  std::vector<uint8_t> flags;
  ptrdiff_t stride = 0;  // the floor's columns + 2

  explicit FloorCells(const building::Floor& floor) : stride(floor.cols() + 2) {
    flags.assign(static_cast<size_t>(floor.rows() + 2) * static_cast<size_t>(stride), kOutside);
    for (int r = 0; r < floor.rows(); ++r)
      for (int c = 0; c < floor.cols(); ++c) {
        const bool objects = floor.object_slot[static_cast<size_t>(r) * floor.cols() + c] >= 0;
        flags[index(r, c)] = static_cast<uint8_t>((floor.solid.at(r, c) ? kSolid : 0) | (objects ? kObjects : 0));
      }
  }
  size_t index(int row, int col) const { return static_cast<size_t>(row + 1) * static_cast<size_t>(stride) + static_cast<size_t>(col + 1); }
};

// FloorCells by floor, made on a floor's first frame.
class FloorCellsCache {
 public:
  FloorCells& of(const building::Floor& floor) {
    auto& slot = by_floor_[&floor];
    if (!slot) slot = std::make_unique<FloorCells>(floor);
    return *slot;
  }

 private:
  std::map<const building::Floor*, std::unique_ptr<FloorCells>> by_floor_;
};

}  // namespace fsnav::sim_bridge::raycast
