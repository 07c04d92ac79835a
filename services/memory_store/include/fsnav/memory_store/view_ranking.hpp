#pragma once
// Ranking of candidate keyframes toward a query point (paper "Retrieval interface"):
// s(k) = cos(Δβ_k) − λ·d_k, admitted only when |Δβ_k| ≤ HFOV/2 and d_k is inside the
// distance band. Δβ_k is the offset between keyframe k's heading and the bearing from k to
// the query point; d_k the distance from k to the query point.
#include <functional>
#include <vector>

#include "fsnav/memory_store/keyframe_store.hpp"
#include "fsnav/memory_store/memory_config.hpp"

namespace fsnav::memory_store {

struct ViewScore {
  bool admitted = false;
  double bearing_offset_rad = 0;  // Δβ
  double distance_m = 0;          // d
  double score = 0;               // s(k), meaningful when admitted
};

ViewScore score_view(const Pose2& view, double hfov_rad, double query_x, double query_y,
                     const RetrievalSettings& settings);

struct RankedView {
  KeyframeId id = kNoKeyframe;
  double score = 0;
};

// Whether a keyframe's camera sees the query point (the occlusion check); empty: every one does.
using SeesPoint = std::function<bool(const KeyframeRecord&)>;

// Admitted candidates (ids not in the store are skipped) that `sees` lets through, best first,
// at most `limit`. Ties are broken by id so the order is deterministic.
std::vector<RankedView> rank_views(const std::vector<KeyframeId>& candidates, const KeyframeStore& store, int floor,
                                   double query_x, double query_y, const RetrievalSettings& settings, size_t limit,
                                   const SeesPoint& sees = {});

}  // namespace fsnav::memory_store
