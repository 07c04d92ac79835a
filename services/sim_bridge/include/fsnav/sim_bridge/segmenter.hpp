#pragma once
// The simulated segmenter (MobileSAM prompted with each detection's box, DESIGN.md §5): the
// ground-truth pixels of the detection's instance inside its box, with three errors of the
// published SAM/MobileSAM masks (figures and sources: config/perception.yaml, docs/sim.md):
//   thin parts missed  runs of the instance narrower than `thin_part_px` (rows or columns) are
//                      dropped, for a detection with probability `thin_miss_probability`;
//   leaks              with probability `leak_probability` the mask grows 1..`leak_max_px` px
//                      into the pixels of another object it touches (an occluder, a neighbour);
//   boundary error     every edge moves by N(0, σ) px, σ = boundary_sd_px +
//                      boundary_sd_fraction × √(instance pixels): each row's run ends, and the
//                      top and bottom rows of the mask.
// The mask is clipped to the box and run-length encoded as idl/fsnav.idl's ObjectDetection.mask_runs.
#include <cstdint>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "fsnav/sim_bridge/rng.hpp"

namespace fsnav::sim_bridge {

struct SimDetection;

struct SegmenterParams {
  double boundary_sd_px = 3.0;
  double boundary_sd_fraction = 0.10;
  double leak_probability = 0.2;
  int leak_max_px = 6;
  int thin_part_px = 5;
  double thin_miss_probability = 0.5;
};

inline constexpr size_t kMaxMaskRuns = 4096;  // the IDL bound of ObjectDetection.mask_runs

// Reads the `segmenter` section; throws ConfigError naming key, value and what is allowed.
SegmenterParams load_segmenter_params(const Config& section);

// Row-major inside flags of a width x height box as mask runs (outside, inside, ...; only the
// first run may be 0; they sum to width × height).
std::vector<uint32_t> encode_mask_runs(const std::vector<uint8_t>& inside, int width, int height);

// The pixel value (object index, or kPixel*) whose pixels a detection's mask follows: its
// object, its stair ramp, or for a false positive whatever most of its box shows.
int32_t mask_target(const Frame& frame, const SimDetection& detection);

class Segmenter {
 public:
  explicit Segmenter(SegmenterParams params) : params_(params) {}

  // The mask of `detection` (inclusive box) in `frame`, as mask runs over the box; empty when
  // the encoding would exceed kMaxMaskRuns (the detection then goes out without a mask).
  // Draws, in this order: thin-part miss, leak, leak depth, top and bottom edge, then two per
  // run of each row, top to bottom; so a replay of the same frames draws the same numbers.
  std::vector<uint32_t> segment(const Frame& frame, const SimDetection& detection, Rng& rng) const;
  const SegmenterParams& params() const { return params_; }

 private:
  SegmenterParams params_;
};

}  // namespace fsnav::sim_bridge
