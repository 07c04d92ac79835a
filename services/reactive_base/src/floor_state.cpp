// FloorState: the stairs known on a floor, as landmarks a stair run can take.
#include "fsnav/reactive_base/floor_state.hpp"

#include <cmath>

namespace fsnav::reactive_base {

std::vector<StairLandmark> FloorState::stairs() const {
  std::vector<StairLandmark> out = passages;
  for (size_t i = 0; i < stairs_seen.instances().size(); ++i) {
    if (auto landmark = seen_stair(i)) out.push_back(*landmark);
  }
  return out;
}

std::optional<bool> FloorState::leads_up(size_t instance) const {
  const double height = stair_config_.direction_min_height_m;
  bool rises = false, drops = false;
  for (const Eigen::Vector3d& v : stairs_seen.voxel_means(instance)) {
    rises = rises || v.z() > height;
    drops = drops || v.z() < -height;
  }
  // Points both above and below (a stairwell's railing over its treads): the bulk decides.
  if (rises && drops) return stairs_seen.instances()[instance].centroid.z() > 0;
  if (rises || drops) return rises;
  return std::nullopt;  // all at the floor's level: the foot of a flight, or the lip of an opening
}

std::optional<StairLandmark> FloorState::seen_stair(size_t instance) const {
  const std::optional<bool> direction = leads_up(instance);
  if (!direction) return std::nullopt;
  const ObjectInstance& s = stairs_seen.instances()[instance];
  const bool up = *direction;
  StairLandmark landmark{s.centroid.head<2>(), up, false, up ? index + 1 : index - 1, std::nullopt,
                         up ? std::nullopt : s.seen_from};
  // Only a stair up is entered along its fitted axis. A stair down is seen from above as a
  // mix of its treads, the stairwell's walls and the floor below, and a plane through that mix
  // can rise the wrong way (seen in SimFloorChange.AFloorLeftIsReturnedTo…: an entry at the
  // stairwell's closed end); it keeps the approach by where it was seen from.
  if (!up) return landmark;
  const auto axis = fit_stair_axis(stairs_seen.voxel_means(instance), stair_config_.axis);
  if (!axis) return landmark;
  // The ramp's foot is on this floor: the entry is on level floor short of it, heading up.
  landmark.position = axis->edge - stair_config_.foot_clearance_m * axis->rise;
  landmark.heading = std::atan2(axis->rise.y(), axis->rise.x());
  return landmark;
}

}  // namespace fsnav::reactive_base
