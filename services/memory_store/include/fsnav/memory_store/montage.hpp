#pragma once
// The rescan montage: up to N thumbnails in one image, row-major in a near-square grid,
// each tile labelled with its 1-based index in its top-left corner.
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/memory_store/memory_config.hpp"

namespace fsnav::memory_store {

struct MontageLayout {
  int columns = 0;
  int rows = 0;
};

// At most four columns (8 tiles: 4×2, a 640×240 image at 160×120 tiles), rows as needed.
MontageLayout montage_layout(size_t tiles);

// Indices of `chosen` items spread uniformly over [0, available): the middle of each of
// `chosen` equal strata, in increasing order.
std::vector<size_t> uniform_subsample(size_t available, size_t chosen);

// Scales every tile to the configured size and draws its index label.
Image compose_montage(const std::vector<Image>& tiles, const MontageSettings& settings);

}  // namespace fsnav::memory_store
