// TargetSuppression: frontiers and regions the base keeps away from.
#include "fsnav/reactive_base/target_suppression.hpp"

#include <algorithm>

namespace fsnav::reactive_base {

bool TargetSuppression::suppressed(const Eigen::Vector2d& p, int floor, long step) const {
  return std::any_of(suppressions_.begin(), suppressions_.end(), [&](const Suppression& s) {
    return s.floor == floor && s.until_step > step && (s.centre - p).norm() <= s.radius_m;
  });
}

void TargetSuppression::suppress(const Eigen::Vector2d& p, double radius_m, long until_step, int floor, long step) {
  std::erase_if(suppressions_, [&](const Suppression& s) { return s.until_step <= step; });
  suppressions_.push_back(Suppression{p, radius_m, until_step, floor});
}

void TargetSuppression::lift_near(const Eigen::Vector2d& target, int floor, double margin_m) {
  std::erase_if(suppressions_, [&](const Suppression& s) {
    return s.floor == floor && (s.centre - target).norm() <= s.radius_m + margin_m;
  });
}

bool TargetSuppression::lift_temporary(int floor, long step) {
  return std::erase_if(suppressions_, [&](const Suppression& s) {
           return s.floor == floor && s.until_step != kForever && s.until_step > step;
         }) > 0;
}

}  // namespace fsnav::reactive_base
