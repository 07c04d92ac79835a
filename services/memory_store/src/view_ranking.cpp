#include "fsnav/memory_store/view_ranking.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::memory_store {

ViewScore score_view(const Pose2& view, double hfov_rad, double query_x, double query_y,
                     const RetrievalSettings& settings) {
  ViewScore out;
  out.distance_m = distance(view.x, view.y, query_x, query_y);
  const double bearing = std::atan2(query_y - view.y, query_x - view.x);
  out.bearing_offset_rad = wrap_angle(bearing - view.yaw);
  out.score = std::cos(out.bearing_offset_rad) - settings.lambda_per_m * out.distance_m;
  const bool in_band = out.distance_m >= settings.min_distance_m && out.distance_m <= settings.max_distance_m;
  out.admitted = in_band && std::abs(out.bearing_offset_rad) <= 0.5 * hfov_rad;
  return out;
}

std::vector<RankedView> rank_views(const std::vector<KeyframeId>& candidates, const KeyframeStore& store, int floor,
                                   double query_x, double query_y, const RetrievalSettings& settings, size_t limit,
                                   const SeesPoint& sees) {
  std::vector<KeyframeId> unique = candidates;  // footprints and instance supports overlap
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  std::vector<RankedView> ranked;
  for (KeyframeId id : unique) {
    const KeyframeRecord* k = store.find(id);
    if (!k || k->floor != floor) continue;  // evicted, or a view of another floor
    const ViewScore s = score_view(k->pose, k->hfov_rad, query_x, query_y, settings);
    // The gate first: the ray cast costs more than the score.
    if (s.admitted && (!sees || sees(*k))) ranked.push_back(RankedView{id, s.score});
  }
  std::sort(ranked.begin(), ranked.end(), [](const RankedView& a, const RankedView& b) {
    return a.score != b.score ? a.score > b.score : a.id < b.id;
  });
  if (ranked.size() > limit) ranked.resize(limit);
  return ranked;
}

}  // namespace fsnav::memory_store
