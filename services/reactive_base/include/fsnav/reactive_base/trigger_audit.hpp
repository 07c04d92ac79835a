#pragma once
// The audit's record of the episode's triggers (written into the episode log's `triggers`,
// read by `fsnav-eval audit`): per trigger the base's own answer, how the slow layer resolved
// it, and the command's answer in the same words ("frontier 12", "heading +60", "floor 1",
// "no target"), so the two compare as strings.
#include <optional>
#include <string>
#include <vector>

#include "fsnav/reactive_base/frontiers.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// A heading in the audit's words: relative to the robot's `yaw`, in whole turns of 30°.
std::string heading_words(double world_heading, double yaw);
// The command's answer into `outcome`: a frontier of `frontiers` by its id when the command's
// target is one's waypoint, else the target, a heading, a floor.
void describe_command(TriggerOutcome& outcome, const DeliberatorCommand& command,
                      const std::vector<Frontier>& frontiers, double yaw);

class TriggerAudit {
 public:
  TriggerOutcome& add(TriggerOutcome outcome);
  // The first trigger of `step` not resolved yet (of `kind`, when given): the slow layer
  // answers a step's triggers one after the other, in the order they were raised.
  TriggerOutcome* unresolved(long step, std::optional<TriggerKind> kind);
  const std::vector<TriggerOutcome>& outcomes() const { return outcomes_; }

 private:
  std::vector<TriggerOutcome> outcomes_;
};

}  // namespace fsnav::reactive_base
