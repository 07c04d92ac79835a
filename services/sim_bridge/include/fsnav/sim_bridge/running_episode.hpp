#pragma once
// One episode in the sim: the agent, its goal field (view points and geodesic distances,
// computed once), rendering and perception per step, and scoring by the episode's success
// rule (habitat's view points or SemExp's footprint) with the failure class taken from the
// termination state.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/sim_bridge/motion.hpp"
#include "fsnav/sim_bridge/navigation.hpp"
#include "fsnav/sim_bridge/perception.hpp"
#include "fsnav/sim_bridge/renderer.hpp"

namespace fsnav::sim_bridge {

// Same order as the IDL's StopReason, FailureClass and SuccessRule.
enum class StopReason { None, GoalReached, NoFrontier };
enum class Failure { None, FalsePositive, FalseNegative, NoFrontier, StepOut, NearMiss };
const char* to_string(Failure failure);

// How a STOP is judged (fsnav/episodes/episodes.hpp: kRuleViewPoint, kRuleFootprint):
//   HabitatViewPoint  within view_point_tolerance_m of geodesic of a view point (a navigable
//                     cell within success_distance_m of a goal box that sees an exposed cell);
//   SemexpFootprint   on a cell of footprint_region: a navigable cell whose centre is within
//                     success_distance_m of a goal box, no line of sight needed (SemExp's FMM
//                     distance to the dilated footprint is 0).
enum class SuccessRule { HabitatViewPoint, SemexpFootprint };
const char* to_string(SuccessRule rule);
std::optional<SuccessRule> success_rule_from_string(const std::string& text);

struct EpisodeSetup {
  std::string episode_id;
  std::string goal_category;
  int floor = 0;
  double x = 0, y = 0, yaw = 0;
  int max_steps = 500;
  uint64_t seed = 0;
  SuccessRule success_rule = SuccessRule::HabitatViewPoint;
};

struct ScoringParams {
  double success_distance_m = 1.0;    // view points lie within this of the object
  double view_point_tolerance_m = 0.1;  // STOP this close (geodesic) to a view point succeeds
  double detection_range_m = 5.0;     // a goal seen this close and missed is a false negative
  // A failed goal STOP within this multiple of success_distance_m (Euclidean, to a goal box
  // on the robot's floor) is a near miss, not a false positive.
  double near_miss_factor = 2.0;
};

struct EpisodeScore {
  bool success = false;
  double spl = 0;
  int steps = 0;
  double path_length_m = 0;
  double geodesic_m = 0;
  Failure failure = Failure::None;
  // Distance to success (SemExp, PONI, L3MVN): 0 on success, otherwise the geodesic from
  // the end position to the rule's success region.
  double dts_m = 0;
  double end_x = 0, end_y = 0, end_yaw = 0;
  int end_floor = 0;
  // Euclidean, from the end position to the nearest goal box on end_floor; infinite when
  // that floor holds none.
  double goal_distance_m = 0;
};

// The failure class of a finished episode (DESIGN.md §6): a STOP that is not a success and
// not for lack of frontiers claimed the goal: a near miss when it ended `near_goal` (within
// the near-miss distance of a goal box), else a false positive; otherwise a goal seen within
// detection range is a false negative; otherwise a STOP for lack of frontiers is no-frontier;
// otherwise the step cap ended it (step-out).
Failure classify_failure(bool success, bool stopped, StopReason reason, bool goal_seen_in_range, bool near_goal);

double spl(bool success, double geodesic_m, double path_length_m);

struct StepView {
  Frame frame;
  PerceptionOutput perception;
};

class Episode {
 public:
  // Fails with a message when the start is not navigable or no goal instance can be reached.
  static Expected<std::unique_ptr<Episode>, std::string> start(const building::Building& building, const Renderer& renderer,
                                                               const Perception& perception, EpisodeSetup setup,
                                                               ScoringParams scoring = {});

  // Renders and perceives the current step (call once per step, before apply()). Perception
  // reads no colour, so with ColourPass::Deferred the image waits for step_rgb().
  const StepView& observe(ColourPass colour_pass = ColourPass::Now);
  // The current step's colour image, shaded now if observe() deferred it; the reason when it
  // cannot be (the renderer, shared by the building's episodes, rendered another frame since).
  Expected<const Image*, std::string> step_rgb();
  StepOutcome apply(Action action, StopReason reason = StopReason::None);

  bool finished() const { return finished_; }
  int step() const { return steps_; }
  const AgentState& agent() const { return agent_; }
  const EpisodeSetup& setup() const { return setup_; }
  const GoalField& goal() const { return goal_; }
  const building::Building& building() const { return building_; }
  double geodesic_m() const { return geodesic_m_; }
  bool goal_seen_in_range() const { return goal_seen_; }
  EpisodeScore score() const;
  // Cells the robot has seen (any frame) or stood on, per floor position.
  const std::vector<std::vector<uint8_t>>& explored() const { return explored_; }
  bool at_view_point() const;
  // Whether the robot stands in the success region of the episode's rule.
  bool in_success_region() const;
  // Geodesic distance to the rule's success region: the view points' field or the footprint's.
  const DistanceField& success_field() const;
  // Euclidean distance from the robot to the nearest goal box on its floor; infinite if none.
  double goal_box_distance_m() const;

 private:
  Episode(const building::Building& building, const Renderer& renderer, const Perception& perception, EpisodeSetup setup,
          ScoringParams scoring);
  void mark_explored(int floor, const Cell& cell);

  const building::Building& building_;
  const Renderer& renderer_;
  const Perception& perception_;
  EpisodeSetup setup_;
  ScoringParams scoring_;
  Motion motion_;
  Rng rng_;
  Rng mask_rng_;  // the segmenter's own stream (seeded from the episode's seed)
  AgentState agent_;
  GoalField goal_;
  DistanceField footprint_field_;  // SemexpFootprint only
  double geodesic_m_ = 0;
  int steps_ = 0;
  bool finished_ = false;
  bool stopped_ = false;
  StopReason stop_reason_ = StopReason::None;
  bool goal_seen_ = false;
  StepView view_;
  std::vector<std::vector<uint8_t>> explored_;
};

}  // namespace fsnav::sim_bridge
