#include "fsnav/sim_bridge/running_episode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fsnav/episodes/episodes.hpp"

namespace fsnav::sim_bridge {
namespace {
// Separates the segmenter's random stream from the episode's (any odd constant would do).
constexpr uint64_t kSegmenterStream = 0x6d61736b5f726e67ull;  // "mask_rng"
}  // namespace

const char* to_string(Failure failure) {
  switch (failure) {
    case Failure::None: return "none";
    case Failure::FalsePositive: return "false_positive";
    case Failure::FalseNegative: return "false_negative";
    case Failure::NoFrontier: return "no_frontier";
    case Failure::StepOut: return "step_out";
    case Failure::NearMiss: return "near_miss";
  }
  return "unknown";
}

const char* to_string(SuccessRule rule) {
  return rule == SuccessRule::SemexpFootprint ? episodes::kRuleFootprint : episodes::kRuleViewPoint;
}

std::optional<SuccessRule> success_rule_from_string(const std::string& text) {
  if (text == to_string(SuccessRule::HabitatViewPoint)) return SuccessRule::HabitatViewPoint;
  if (text == to_string(SuccessRule::SemexpFootprint)) return SuccessRule::SemexpFootprint;
  return std::nullopt;
}

Failure classify_failure(bool success, bool stopped, StopReason reason, bool goal_seen_in_range, bool near_goal) {
  if (success) return Failure::None;
  if (stopped && reason != StopReason::NoFrontier) return near_goal ? Failure::NearMiss : Failure::FalsePositive;
  if (goal_seen_in_range) return Failure::FalseNegative;
  if (stopped) return Failure::NoFrontier;
  return Failure::StepOut;
}

double spl(bool success, double geodesic_m, double path_length_m) {
  if (!success) return 0.0;
  return geodesic_m / std::max({geodesic_m, path_length_m, 1e-9});
}

Episode::Episode(const building::Building& building, const Renderer& renderer, const Perception& perception, EpisodeSetup setup,
                 ScoringParams scoring)
    : building_(building),
      renderer_(renderer),
      perception_(perception),
      setup_(std::move(setup)),
      scoring_(scoring),
      motion_(building),
      rng_(setup_.seed),
      mask_rng_(setup_.seed ^ kSegmenterStream) {
  for (const auto& f : building.floors) explored_.emplace_back(f.navigable.cells.size(), 0);
}

Expected<std::unique_ptr<Episode>, std::string> Episode::start(const building::Building& building, const Renderer& renderer,
                                                               const Perception& perception, EpisodeSetup setup,
                                                               ScoringParams scoring) {
  const std::string id = setup.episode_id;
  std::unique_ptr<Episode> e(new Episode(building, renderer, perception, std::move(setup), scoring));
  const EpisodeSetup& s = e->setup_;
  if (!building.floor(s.floor)) return unexpected("episode " + id + ": floor " + std::to_string(s.floor) + " does not exist in " + building.name);
  if (!e->motion_.place(e->agent_, s.floor, s.x, s.y, s.yaw))
    return unexpected("episode " + id + ": start (" + std::to_string(s.x) + ", " + std::to_string(s.y) + ") on floor " +
                      std::to_string(s.floor) + " is not navigable in " + building.name);
  if (s.max_steps < 1) return unexpected("episode " + id + ": max_steps must be >= 1, got " + std::to_string(s.max_steps));
  e->goal_ = goal_field(building, s.goal_category, scoring.success_distance_m);
  if (e->goal_.instances_with_view_points.empty())
    return unexpected("episode " + id + ": " + building.name + " has no instance of '" + s.goal_category + "' with a view point");
  if (s.success_rule == SuccessRule::SemexpFootprint)
    e->footprint_field_ = geodesic_field(building, footprint_region(building, s.goal_category, scoring.success_distance_m));
  e->geodesic_m_ = e->success_field().at_world(e->agent_.floor, e->agent_.x, e->agent_.y);
  if (!std::isfinite(e->geodesic_m_))
    return unexpected("episode " + id + ": no path from the start to the " + to_string(s.success_rule) +
                      " success region of '" + s.goal_category + "'");
  return e;
}

void Episode::mark_explored(int floor, const Cell& cell) {
  for (size_t p = 0; p < building_.floors.size(); ++p) {
    const building::Floor& f = building_.floors[p];
    if (f.index == floor && f.navigable.inside(cell.row, cell.col))
      explored_[p][static_cast<size_t>(cell.row) * f.cols() + cell.col] = 1;
  }
}

const StepView& Episode::observe(ColourPass colour_pass) {
  renderer_.render(agent_, view_.frame, colour_pass);
  view_.perception = perception_.run(view_.frame, building_, agent_, setup_.goal_category, rng_, mask_rng_);
  for (const Cell& c : view_.frame.seen_cells) mark_explored(agent_.floor, c);
  mark_explored(agent_.floor, building_.floor(agent_.floor)->grid.world_to_cell(agent_.x, agent_.y));
  if (!goal_seen_) {
    for (const auto& v : view_.perception.visible) {
      const auto& o = building_.objects[static_cast<size_t>(v.object)];
      if (o.category == setup_.goal_category && v.median_depth_m <= scoring_.detection_range_m &&
          v.pixels >= perception_.params().detector.min_pixels)
        goal_seen_ = true;
    }
  }
  return view_;
}

Expected<const Image*, std::string> Episode::step_rgb() {
  if (view_.frame.colour_pending())
    if (const auto failed = renderer_.colour(view_.frame)) return unexpected("step " + std::to_string(steps_) + "'s image: " + *failed);
  return &view_.frame.rgb;
}

StepOutcome Episode::apply(Action action, StopReason reason) {
  if (finished_) return {};
  ++steps_;
  StepOutcome outcome;
  if (action == Action::Stop) {
    stopped_ = true;
    stop_reason_ = reason;
    finished_ = true;
  } else {
    outcome = motion_.apply(agent_, action);
  }
  if (steps_ >= setup_.max_steps) finished_ = true;
  return outcome;
}

bool Episode::at_view_point() const {
  return goal_.distance.at_world(agent_.floor, agent_.x, agent_.y) <= scoring_.view_point_tolerance_m + 1e-6;
}

const DistanceField& Episode::success_field() const {
  return setup_.success_rule == SuccessRule::SemexpFootprint ? footprint_field_ : goal_.distance;
}

bool Episode::in_success_region() const {
  if (setup_.success_rule == SuccessRule::HabitatViewPoint) return at_view_point();
  // SemExp: the FMM distance to the dilated footprint is 0, i.e. the robot's cell is in it.
  return footprint_field_.at_world(agent_.floor, agent_.x, agent_.y) <= 1e-6;
}

double Episode::goal_box_distance_m() const {
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i : building_.instances_of(setup_.goal_category)) {
    const building::ObjectBox& o = building_.objects[i];
    if (o.floor == agent_.floor) nearest = std::min(nearest, o.distance_to(agent_.x, agent_.y));
  }
  return nearest;
}

EpisodeScore Episode::score() const {
  EpisodeScore s;
  s.success = stopped_ && in_success_region();
  s.steps = steps_;
  s.path_length_m = agent_.path_length_m;
  s.geodesic_m = geodesic_m_;
  s.spl = spl(s.success, geodesic_m_, agent_.path_length_m);
  s.end_x = agent_.x, s.end_y = agent_.y, s.end_yaw = agent_.yaw, s.end_floor = agent_.floor;
  s.goal_distance_m = goal_box_distance_m();
  s.dts_m = s.success ? 0.0 : success_field().at_world(agent_.floor, agent_.x, agent_.y);
  const bool near_goal = s.goal_distance_m <= scoring_.near_miss_factor * scoring_.success_distance_m;
  s.failure = finished_ ? classify_failure(s.success, stopped_, stop_reason_, goal_seen_, near_goal) : Failure::None;
  return s;
}

}  // namespace fsnav::sim_bridge
