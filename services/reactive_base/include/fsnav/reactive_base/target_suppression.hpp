#pragma once
// Places the base keeps away from for a while, per floor: a frontier it stalled on or could not
// reach (until a step), a region the deliberator disabled (for the episode). A suppressed
// frontier is not offered to the arbiter or the slow layer.
#include <Eigen/Core>

#include <climits>
#include <vector>

namespace fsnav::reactive_base {

class TargetSuppression {
 public:
  // Until this step a suppression lasts for the whole episode (DisableRegion).
  static constexpr long kForever = LONG_MAX;

  // Whether `p` on `floor` lies in a suppression still in force at `step`.
  bool suppressed(const Eigen::Vector2d& p, int floor, long step) const;
  // Keeps away from within `radius_m` of `p` on `floor` until `until_step`; drops the expired.
  void suppress(const Eigen::Vector2d& p, double radius_m, long until_step, int floor, long step);
  // Lifts the suppressions on `floor` that reach within `margin_m` of `target`: a target the
  // slow layer sent the robot to should regenerate frontiers when it gets there.
  void lift_near(const Eigen::Vector2d& target, int floor, double margin_m);
  // Lifts the temporary suppressions in force on `floor` (not the disabled regions); true when
  // there were any: the base's own recovery when nothing is left to explore.
  bool lift_temporary(int floor, long step);

 private:
  struct Suppression {
    Eigen::Vector2d centre;
    double radius_m;
    long until_step;  // kForever: until the episode ends
    int floor;
  };
  std::vector<Suppression> suppressions_;
};

}  // namespace fsnav::reactive_base
