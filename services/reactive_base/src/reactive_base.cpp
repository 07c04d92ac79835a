// ReactiveBase, perception half: maps, detections, frontiers, memory writes and triggers.
#include "fsnav/reactive/reactive_base.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <climits>
#include <set>

#include "fsnav/common/image.hpp"
#include "fsnav/reactive/detection.hpp"

namespace fsnav::reactive {
namespace {

// A stair landmark whose points rise above this height leads up.
constexpr double kStairUpHeight = 0.2;
// An instance's voxel counts as hidden when the depth at its pixel is this much in front of
// it: a voxel's mean sits within a voxel (0.2 m) of the surface the camera sees.
constexpr double kOcclusionToleranceM = 0.3;
// A blocked forward move that leaves the robot within this of where it was is a standstill.
constexpr double kStandstillM = 0.01;

bool finite_pose(const Pose3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.yaw);
}

std::optional<Image> decode_rgb(const StepInput& input, std::vector<std::string>& errors) {
  if (input.rgb.empty()) return std::nullopt;
  if (input.rgb_encoding == RgbEncoding::Rgb8) {
    const size_t expected = static_cast<size_t>(input.camera.width) * input.camera.height * 3;
    if (input.rgb.size() != expected) {
      errors.push_back("rgb8 image has " + std::to_string(input.rgb.size()) + " bytes, expected " +
                       std::to_string(expected));
      return std::nullopt;
    }
    Image image = make_image(input.camera.width, input.camera.height, 3);
    std::copy(input.rgb.begin(), input.rgb.end(), image.pixels.begin());
    return image;
  }
  auto decoded = decode_image(input.rgb.data(), input.rgb.size());
  if (!decoded) {
    errors.push_back("rgb jpeg: " + decoded.error());
    return std::nullopt;
  }
  return std::move(decoded.value());
}

}  // namespace

ReactiveBase::ReactiveBase(const ReactiveConfig& config, EpisodeContext episode)
    : config_(config),
      episode_(std::move(episode)),
      planner_(config.planner),
      contact_(config.triggers),
      displacement_(config.triggers),
      retrigger_(config.triggers.min_retrigger_steps),
      ledger_(config.gate),
      planes_(config.floors) {}

const FloorState* ReactiveBase::floor(int index) const {
  auto it = floors_.find(index);
  return it == floors_.end() ? nullptr : it->second.get();
}

Decision ReactiveBase::step(const StepInput& input) {
  perceive(input);
  return decide();
}

PerceptionOutput ReactiveBase::perceive(const StepInput& input) {
  PerceptionOutput out;
  step_ = input.step;
  raised_.clear();
  answered_.clear();
  deliberated_ = false;
  const double previous_yaw = pose_.yaw;
  const Eigen::Vector2d previous_position = position();
  const int previous_floor = floor_index_;
  if (finite_pose(input.pose)) {
    pose_ = input.pose;
    have_pose_ = true;
  } else {
    out.input_errors.push_back("pose is not finite; keeping the last pose and skipping the map update");
  }
  if (!have_pose_) return out;
  switch_floor_if_needed();

  std::vector<VisibleCell> visible;
  std::vector<ObjectSighting> context;
  const std::string view_error = validate_view(input.camera, input.depth_mm.size());
  // On a stair, off its floor's plane by more than the obstacle band's lower edge, the view
  // would map the floor itself as obstacle (or the floor it is heading for): not mapped.
  const bool on_plane = std::abs(planes_.height_above_plane(pose_.z)) <= config_.map.obstacle_min_height_m;
  if (!view_error.empty()) {
    out.input_errors.push_back(view_error + "; map update skipped");
  } else if (finite_pose(input.pose) && on_plane) {
    hfov_rad_ = input.camera.hfov_rad;
    max_depth_m_ = input.camera.max_depth_m;
    map_view(input, out, visible);
    handle_detections(input, out, context);
  }
  if (floor_index_ == previous_floor) map_collision(input, previous_yaw, previous_position);
  here().occupancy.mark_footprint(pose_.x, pose_.y, config_.map.agent_radius_m);
  update_frontiers();
  if (view_error.empty() && on_plane) write_memory(input, visible, context, out);
  detect_triggers(input, out);
  for (const std::string& e : out.input_errors) spdlog::warn("step {}: {}", step_, e);
  return out;
}

void ReactiveBase::switch_floor_if_needed() {
  // The floor is the plane of the pose's z (FloorPlanes), never the simulator's index.
  const int plane = planes_.update(pose_, last_action_ == ActionKind::MoveForward);
  if (!floors_.empty() && plane == floor_index_) {
    if (planes_.level()) last_level_position_ = position();
    return;
  }
  const bool arrived_by_stairs = stairs_.phase != StairPhase::Idle;
  const int left = floor_index_;
  const bool first = floors_.empty();
  floor_index_ = plane;
  if (!floors_.count(floor_index_)) {
    floors_[floor_index_] = make_floor(floor_index_, pose_.x, pose_.y, config_);
    spdlog::info("floor {}: new maps at ({:.2f}, {:.2f}, z {:.2f})", floor_index_, pose_.x, pose_.y, pose_.z);
  } else {
    here().scan_remaining = config_.behaviour.scan_turns;
    spdlog::info("floor {}: back on a known floor", floor_index_);
  }
  if (!first) record_passages(left, floor_index_);
  last_level_position_ = position();
  if (arrived_by_stairs) stairs_ = StairRun{};
  frontier_target_.reset();
  path_.reset();
  macro_.clear();
}

void ReactiveBase::record_passages(int from_floor, int to_floor) {
  const Eigen::Vector2d d = position() - last_level_position_;
  if (d.norm() < 1e-6) return;  // carried, not walked: no stair to name
  const double heading = std::atan2(d.y(), d.x());
  const auto add = [&](FloorState& f, const Eigen::Vector2d& at, int to, double onto) {
    const bool known = std::any_of(f.passages.begin(), f.passages.end(), [&](const StairLandmark& p) {
      return p.to_floor == to && (p.position - at).norm() <= config_.stairs.merge_radius_m;
    });
    if (!known) f.passages.push_back(StairLandmark{at, to > f.index, false, to, onto, std::nullopt});
  };
  add(*floors_.at(from_floor), last_level_position_, to_floor, heading);
  add(here(), position(), from_floor, wrap_angle(heading + M_PI));
  spdlog::info("step {}: floor {} -> {} by the stair from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f})", step_, from_floor,
               to_floor, last_level_position_.x(), last_level_position_.y(), pose_.x, pose_.y);
}

void ReactiveBase::map_view(const StepInput& input, PerceptionOutput&, std::vector<VisibleCell>& visible) {
  FloorState& f = here();
  const ViewScan scan = scan_depth(input.camera, input.depth_mm, pose_, config_.map);
  visible = visible_cells(scan, f.occupancy.transform(), f.occupancy.rows(), f.occupancy.cols());
  f.occupancy.integrate(scan, visible);
  float score = input.image_text_score;
  if (std::isfinite(score)) {
    f.values.integrate(visible, input.camera.hfov_rad, std::clamp(score, 0.0f, 1.0f));
  }
}

void ReactiveBase::map_collision(const StepInput& input, double attempted_yaw, const Eigen::Vector2d& from) {
  const bool collided = last_collisions_ && input.collisions > *last_collisions_;
  last_collisions_ = input.collisions;
  // On a ramp the robot collides with what it climbs.
  last_forward_blocked_ = collided && last_action_ == ActionKind::MoveForward;
  if (!config_.map.mark_collisions || !last_forward_blocked_ || stairs_.phase == StairPhase::Climb) {
    blocked_in_place_ = 0;
    return;
  }
  blocked_in_place_ = (position() - from).norm() < kStandstillM ? blocked_in_place_ + 1 : 0;
  // Whatever stopped the centre is within one radius of where it was heading. A short segment
  // across the heading, one radius and one cell ahead, closes that heading to the planner (whose
  // inflation is only a cost); narrower than a door's clearance, so a door stays open. Blocked
  // again where it stands, the robot hit something beside that segment: the segment widens
  // with each such collision, up to the robot's diameter. A path that skirts a narrow mark
  // bends less than the turn threshold, so the robot drove into the same spot for hundreds
  // of steps (gibson-train Forkland:13 under full: 280 steps, one position).
  OccupancyMap& map = here().occupancy;
  const double res = map.transform().resolution;
  const int repeats = std::max(0, blocked_in_place_ - 1);
  const double half_width =
      std::min(config_.map.collision_mark_half_width_m * (1 + repeats), config_.map.agent_radius_m + res);
  const Eigen::Vector2d ahead(std::cos(attempted_yaw), std::sin(attempted_yaw)), across(-ahead.y(), ahead.x());
  const Eigen::Vector2d centre = position() + (config_.map.agent_radius_m + res) * ahead;
  bool marked = false;
  for (double lateral = -half_width; lateral <= half_width + 1e-9; lateral += res / 2) {
    const Eigen::Vector2d p = centre + lateral * across;
    const Cell c = map.transform().world_to_cell(p.x(), p.y());
    if (!map.contains(c) || map.state(c) == CellState::Obstacle) continue;
    map.mark_obstacle(c);
    marked = true;
  }
  if (!marked) return;
  ++mapped_collisions_;
  path_.reset();
}

void ReactiveBase::handle_detections(const StepInput& input, PerceptionOutput& out,
                                     std::vector<ObjectSighting>& context) {
  std::optional<Image> rgb;
  bool rgb_tried = false;
  int requests = 0;
  const auto& stair_categories = config_.stairs.categories;
  // A stair that leads down lies below the floor: its points are not dropped as floor.
  ObjectConfig stair_objects = config_.objects;
  stair_objects.min_point_height_m = -INFINITY;
  here().goals.count_views([&](const Eigen::Vector3d& p) {
    return in_clear_view(input.camera, pose_, input.depth_mm, p, config_.objects.evidence_range_m,
                         kOcclusionToleranceM);
  });
  for (const DetectionInput& d : input.detections) {
    const std::string problem = validate_detection(d, input.camera);
    if (!problem.empty()) {
      out.input_errors.push_back(problem + "; detection skipped");
      continue;
    }
    if (d.score < config_.objects.min_score) continue;
    const bool stair = std::find(stair_categories.begin(), stair_categories.end(), d.category) != stair_categories.end();
    const auto points = detection_points(d, input.camera, pose_, input.depth_mm, stair ? stair_objects : config_.objects);
    if (points.empty()) continue;  // no depth inside the mask (or box): nothing to place
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : points) centroid += p;
    centroid /= static_cast<double>(points.size());
    const ObjectSighting sighting{d.category, centroid.x(), centroid.y(), centroid.z(), d.score};
    if (stair) {
      here().stairs_seen.add_detection(points, d.score, position());
      continue;
    }
    context.push_back(sighting);
    if (d.category != episode_.goal_category) continue;
    if (!gate_present_) {
      here().goals.add_detection(points, d.score);  // VLFM: fuse every detection
      ++ungated_fusions_;
      continue;
    }
    gate_goal_detection(input, d, points, centroid, out, rgb, rgb_tried, requests);
  }
}

void ReactiveBase::gate_goal_detection(const StepInput& input, const DetectionInput& d,
                                       const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centroid,
                                       PerceptionOutput& out, std::optional<Image>& rgb, bool& rgb_tried,
                                       int& requests) {
  const GateEvidence evidence = gate_evidence(points, d.box, input.camera, position());
  const LedgerDecision decision = ledger_.rule(floor_index_, evidence);
  switch (decision.ruling) {
    case GateRuling::Fuse:
      here().goals.add_detection(points, d.score);
      ++verdicts_reused_;
      return;
    case GateRuling::Drop: ++verdicts_reused_; return;
    case GateRuling::Wait: return;  // its verdict is due this step; later frames show it again
    case GateRuling::Ask: break;
  }
  if (requests >= config_.gate.max_requests_per_step) return;  // proposed again by a later frame
  if (!rgb_tried) {
    rgb = decode_rgb(input, out.input_errors);
    rgb_tried = true;
  }
  GateCandidate candidate;
  candidate.candidate_id = next_candidate_++;
  candidate.detection = d;
  candidate.x = centroid.x();
  candidate.y = centroid.y();
  candidate.z = centroid.z();
  candidate.floor = floor_index_;
  const size_t stride = std::max<size_t>(1, (points.size() + kGatePointsMax - 1) / kGatePointsMax);
  for (size_t i = 0; i < points.size(); i += stride) {
    candidate.points.push_back(InstancePoint{static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                                             static_cast<float>(points[i].z())});
  }
  if (rgb) {
    const int m = config_.gate.crop_margin_px;
    candidate.crop_jpeg = encode_jpeg(crop(*rgb, std::max(0, d.box.x0 - m), std::max(0, d.box.y0 - m),
                                           std::min(rgb->width, d.box.x1 + m), std::min(rgb->height, d.box.y1 + m)));
  }
  ledger_.asked(decision, candidate.candidate_id, floor_index_, points, evidence);
  spdlog::debug("step {}: gate asked about candidate {} ({}) at ({:.2f}, {:.2f})", step_, candidate.candidate_id,
                decision.why, candidate.x, candidate.y);
  pending_[candidate.candidate_id] = PendingCandidate{points, d.score, floor_index_};
  ++counters_.gate_calls;
  ++requests;
  out.gate_requests.push_back(std::move(candidate));
}

void ReactiveBase::resolve_gate(uint32_t candidate_id, GateOutcome outcome) {
  auto it = pending_.find(candidate_id);
  if (it == pending_.end()) return;  // a late or duplicate verdict
  ledger_.settle(candidate_id, outcome);
  if (outcome == GateOutcome::Rejected) {
    ++counters_.gate_vetoes;
  } else {
    if (outcome == GateOutcome::FailOpen) ++counters_.gate_fail_open;
    if (auto f = floors_.find(it->second.floor); f != floors_.end()) {
      f->second->goals.add_detection(it->second.points, it->second.score);
    }
  }
  pending_.erase(it);
}

void ReactiveBase::update_frontiers() {
  FloorState& f = here();
  f.frontiers = extract_frontiers(f.occupancy, config_.frontiers.min_size_cells);
  // Before the floor counts as explored, slivers in the inflation band count too (a doorway
  // seen at a grazing angle): without them the base stopped right after its opening scan in
  // rooms whose exit it had seen only that way (gibson-train: 10 of 400 reactive_only episodes).
  if (f.frontiers.empty())
    f.frontiers = extract_frontiers(f.occupancy, config_.frontiers.min_size_cells, FrontierCells::IncludingInflation);
  f.tracker.track(f.frontiers, keyframe_id_);
  for (Frontier& fr : f.frontiers) {
    fr.value = f.values.mean_around(fr.waypoint.x(), fr.waypoint.y(), config_.frontiers.value_radius_m);
    fr.distance_m = (fr.waypoint - position()).norm();
  }
  std::erase_if(f.frontiers, [&](const Frontier& fr) { return suppressed(fr.waypoint); });
  f.explored_history.push_back(f.occupancy.explored_m2());
  if (static_cast<int>(f.explored_history.size()) > config_.triggers.floor_stall_window) {
    f.explored_history.pop_front();
  }
  if (!f.frontiers.empty()) f.exhausted = false;
}

void ReactiveBase::write_memory(const StepInput& input, const std::vector<VisibleCell>& visible,
                                const std::vector<ObjectSighting>& context, PerceptionOutput& out) {
  const MemoryConfig& m = config_.memory;
  const bool new_keyframe =
      !last_keyframe_pose_ ||
      std::hypot(pose_.x - last_keyframe_pose_->x, pose_.y - last_keyframe_pose_->y) >= m.keyframe_translation_m ||
      std::abs(wrap_angle(pose_.yaw - last_keyframe_pose_->yaw)) >= m.keyframe_rotation_rad;
  if (new_keyframe) {
    std::vector<std::string> errors;
    if (auto rgb = decode_rgb(input, errors)) {
      KeyframeWrite k;
      k.keyframe_id = ++keyframe_id_;
      k.step = step_;
      k.floor = floor_index_;
      k.pose = pose_;
      k.hfov_rad = static_cast<float>(input.camera.hfov_rad);
      k.jpeg = encode_jpeg(resize(*rgb, m.thumbnail_width, m.thumbnail_height));
      k.visible_objects = context;
      last_keyframe_pose_ = pose_;
      out.keyframes.push_back(std::move(k));
    }
    for (auto& e : errors) out.input_errors.push_back(e + "; no keyframe");
  }
  SemanticWrite s;
  s.step = step_;
  s.floor = floor_index_;
  s.pose = pose_;
  s.keyframe_id = keyframe_id_;
  const GridTransform& t = here().occupancy.transform();
  s.grid_origin_x = t.origin_x;
  s.grid_origin_y = t.origin_y;
  s.grid_resolution_m = t.resolution;
  s.room_probabilities = input.room_probabilities;
  // One occupancy cell per covered semantic block: the memory aggregates by ⌊cell/8⌋ anyway.
  std::set<std::pair<int, int>> blocks;
  for (const VisibleCell& v : visible) blocks.emplace(v.cell.row / m.semantic_block, v.cell.col / m.semantic_block);
  for (const auto& [r, c] : blocks) s.footprint.push_back(CellRef{r * m.semantic_block, c * m.semantic_block});
  for (const ObjectSighting& o : context) {
    if (o.category != episode_.goal_category) s.objects.push_back(o);
  }
  out.semantics.push_back(std::move(s));
}

// ---------------------------------------------------------------- triggers

void ReactiveBase::emit(TriggerKind kind, PerceptionOutput& out) {
  retrigger_.record(kind, step_);
  raised_.push_back(kind);
  ++counters_.triggers;
  TriggerEvent e;
  e.kind = kind;
  e.step = step_;
  e.pose = pose_;
  e.floor = floor_index_;
  e.frontiers = frontier_summaries();
  e.floors = floor_summaries();
  e.tried_headings_rad = tried_headings_;
  e.keyframe_id = keyframe_id_;
  TriggerOutcome outcome;
  outcome.kind = kind;
  outcome.step = step_;
  outcome.floor = floor_index_;
  outcome.pose = pose_;
  describe_base_choice(outcome);
  spdlog::info("step {}: trigger {} ({} frontiers, floor {}; the base's own answer: {})", step_, to_string(kind),
               e.frontiers.size(), floor_index_, outcome.base_choice);
  outcomes_.push_back(std::move(outcome));
  out.triggers.push_back(std::move(e));
}

void ReactiveBase::on_stall(TriggerKind kind, PerceptionOutput& out) {
  ++firings_[static_cast<size_t>(kind)];
  const bool recent_tier0 = last_tier0_step_ && step_ - *last_tier0_step_ <= config_.behaviour.escalation_window;
  if (!recent_tier0) {
    // Tier 0: suppress the pursued target and replan; no model call.
    last_tier0_step_ = step_;
    tier0_position_ = position();
    tier0_kind_ = kind;
    ++tier0_recoveries_;
    tried_headings_.clear();
    if (frontier_target_) {
      suppress(frontier_target_->waypoint, config_.behaviour.suppress_radius_m,
               step_ + config_.behaviour.suppress_steps);
    }
    frontier_target_.reset();
    path_.reset();
    spdlog::info("step {}: {} -> tier 0 (target suppressed, replanning)", step_, to_string(kind));
    return;
  }
  escalate(kind, out);
}

// Past tier 0: the slow layer is asked (when present); the base's own recovery otherwise.
void ReactiveBase::escalate(TriggerKind kind, PerceptionOutput& out) {
  last_tier0_step_.reset();
  tried_headings_.push_back(static_cast<float>(pose_.yaw));
  if (retrigger_.allowed(kind, step_)) {
    emit(kind, out);
  } else {
    queue_base_recovery();
  }
}

void ReactiveBase::detect_triggers(const StepInput& input, PerceptionOutput& out) {
  FloorState& f = here();
  const bool suspended = !macro_.empty() || stairs_.phase == StairPhase::Climb;
  if (contact_.update(step_, input.collisions, suspended)) on_stall(TriggerKind::ContactStall, out);
  if (displacement_.update(step_, position(), last_action_ == ActionKind::MoveForward, suspended)) {
    on_stall(TriggerKind::NoDisplacement, out);
  }
  // Tier 0 did not get the robot away within the displacement window: escalate.
  if (last_tier0_step_ && step_ - *last_tier0_step_ >= config_.triggers.displacement_window) {
    if ((position() - tier0_position_).norm() < config_.triggers.displacement_min_m) {
      escalate(tier0_kind_, out);
    } else {
      last_tier0_step_.reset();
    }
  }
  if (!macro_.empty() || stairs_.phase != StairPhase::Idle || f.scan_remaining > 0) return;
  const bool goal_known = !goal_unreachable_ && f.goals.nearest_confirmed(pose_.x, pose_.y) != nullptr;
  if (goal_known || persistent_valid()) return;

  if (!f.frontiers.empty()) {
    // A frontier choice: none followed yet, or the followed one was reached or has gone.
    const bool choosing = followed_frontier() == nullptr;
    double nearest = INFINITY;
    for (const Frontier& fr : f.frontiers) nearest = std::min(nearest, fr.distance_m);
    const bool ask = (episode_.frontier_choice == FrontierChoice::DeliberateAll) ||
                     (episode_.frontier_choice == FrontierChoice::DeliberateFar &&
                      distant_frontier(nearest, config_.triggers.far_distance_m));
    if (choosing && ask && retrigger_.allowed(TriggerKind::DistantFrontier, step_)) {
      ++firings_[static_cast<size_t>(TriggerKind::DistantFrontier)];
      emit(TriggerKind::DistantFrontier, out);
    }
  } else if (episode_.rescan && f.rescans < config_.triggers.rescans_per_floor &&
             retrigger_.allowed(TriggerKind::FrontierExhaustion, step_)) {
    ++firings_[static_cast<size_t>(TriggerKind::FrontierExhaustion)];
    ++f.rescans;
    ++counters_.rescans_fired;
    emit(TriggerKind::FrontierExhaustion, out);
  }

  const std::set<int> known = known_floors();
  const bool unvisited_known = std::any_of(known.begin(), known.end(), [&](int index) { return !floor(index); });
  const FloorStallCause stall = floor_stall_cause(f, config_.triggers, unvisited_known);
  if (stall != FloorStallCause::None && known.size() >= 2 && retrigger_.allowed(TriggerKind::FloorStall, step_)) {
    ++firings_[static_cast<size_t>(TriggerKind::FloorStall)];
    f.last_stall = stall;
    f.explored_history.clear();  // a floor the robot stays on is judged again over a fresh window
    spdlog::info("step {}: floor {} stalls ({})", step_, floor_index_, to_string(stall));
    emit(TriggerKind::FloorStall, out);
  }
}

void ReactiveBase::apply_command(TriggerKind answered, const DeliberatorCommand& command) {
  // The floor decision has its own cap at the proxy: its calls are counted apart.
  if (answered == TriggerKind::FloorStall) {
    counters_.floor_calls += command.calls;
  } else {
    counters_.calls += command.calls;
    counters_.image_calls += command.image_calls;
  }
  counters_.think_s += command.think_s;
  TriggerOutcome* outcome = unresolved_outcome(answered);
  if (outcome) {
    outcome->calls = command.calls;
    outcome->image_calls = command.image_calls;
    outcome->think_s = command.think_s;
  }
  if (command.fallback != FallbackCause::None || command.kind == CommandKind::None) {
    note_fallback(command.fallback);
    return;
  }
  if (outcome) {
    outcome->resolution = TriggerResolution::Command;
    describe_command(*outcome, command);
  }
  answered_.push_back(answered);
  switch (command.kind) {
    case CommandKind::PersistentTarget: {
      const Eigen::Vector2d target(command.target_x, command.target_y);
      persistent_ = PersistentTarget{target, command.target_floor, step_ + std::max<long>(1, command.validity_steps)};
      path_.reset();
      if (answered == TriggerKind::FrontierExhaustion) {
        ++counters_.rescans_yielding;
        exhaustion_answered_ = true;
        // Arriving there should regenerate frontiers: lift suppressions near the goal.
        std::erase_if(suppressions_, [&](const Suppression& s) {
          return s.floor == floor_index_ && (s.centre - target).norm() <= s.radius_m + config_.behaviour.suppress_radius_m;
        });
      }
      break;
    }
    case CommandKind::EscapeMacro: queue_escape(command); break;
    case CommandKind::DisableRegion:
      suppress(Eigen::Vector2d(command.target_x, command.target_y), command.region_radius_m, LONG_MAX);
      frontier_target_.reset();
      path_.reset();
      break;
    case CommandKind::ChangeFloor: start_stairs(command.target_floor); break;
    case CommandKind::None: break;
  }
}

// ---------------------------------------------------------------- the audit's record

TriggerOutcome* ReactiveBase::unresolved_outcome(std::optional<TriggerKind> kind) {
  auto first = outcomes_.end();
  while (first != outcomes_.begin() && std::prev(first)->step == step_) --first;
  for (auto it = first; it != outcomes_.end(); ++it) {
    if (it->resolution == TriggerResolution::Unanswered && (!kind || it->kind == *kind)) return &*it;
  }
  return nullptr;
}

std::string ReactiveBase::heading_words(double world_heading) const {
  // Relative to the robot, in whole turns of 30°: both the base and the model choose among those.
  const double degrees = wrap_angle(world_heading - pose_.yaw) * 180.0 / M_PI;
  long turns = std::lround(degrees / 30.0);
  if (turns == -6) turns = 6;
  return fmt::format("heading {:+d}", static_cast<int>(turns * 30));
}

void ReactiveBase::describe_base_choice(TriggerOutcome& outcome) const {
  switch (outcome.kind) {
    case TriggerKind::DistantFrontier: {
      const auto& frontiers = floors_.at(floor_index_)->frontiers;
      const auto best = best_frontier(frontiers, config_.frontiers.distance_weight_per_m);
      outcome.base_choice = best == frontiers.end() ? "no target" : fmt::format("frontier {}", best->id);
      if (best != frontiers.end()) outcome.base_value = best->value;
      return;
    }
    case TriggerKind::FrontierExhaustion: outcome.base_choice = "no target"; return;
    case TriggerKind::ContactStall:
    case TriggerKind::NoDisplacement: outcome.base_choice = heading_words(base_recovery_heading()); return;
    case TriggerKind::FloorStall: {
      const auto floor = base_floor_choice();
      outcome.base_choice = floor ? fmt::format("floor {}", *floor) : "stay";
      return;
    }
  }
}

void ReactiveBase::describe_command(TriggerOutcome& outcome, const DeliberatorCommand& command) const {
  switch (command.kind) {
    case CommandKind::PersistentTarget: {
      for (const Frontier& f : floors_.at(floor_index_)->frontiers) {
        if (std::abs(f.waypoint.x() - command.target_x) < 1e-6 && std::abs(f.waypoint.y() - command.target_y) < 1e-6) {
          outcome.model_choice = fmt::format("frontier {}", f.id);
          outcome.model_value = f.value;
          return;
        }
      }
      outcome.model_choice = fmt::format("target ({:.2f}, {:.2f})", command.target_x, command.target_y);
      return;
    }
    case CommandKind::EscapeMacro:
      outcome.model_choice = command.macro.empty() ? heading_words(command.heading_rad) : "macro";
      return;
    case CommandKind::DisableRegion: outcome.model_choice = "disable region"; return;
    case CommandKind::ChangeFloor: outcome.model_choice = fmt::format("floor {}", command.target_floor); return;
    case CommandKind::None: return;
  }
}

// ---------------------------------------------------------------- helpers

const Frontier* ReactiveBase::followed_frontier() const {
  if (!frontier_target_) return nullptr;
  for (const Frontier& c : floors_.at(floor_index_)->frontiers) {
    if (c.id != frontier_target_->id) continue;
    return (c.waypoint - position()).norm() <= config_.frontiers.reached_radius_m ? nullptr : &c;
  }
  return nullptr;
}

bool ReactiveBase::suppressed(const Eigen::Vector2d& p) const {
  return std::any_of(suppressions_.begin(), suppressions_.end(), [&](const Suppression& s) {
    return s.floor == floor_index_ && s.until_step > step_ && (s.centre - p).norm() <= s.radius_m;
  });
}

void ReactiveBase::suppress(const Eigen::Vector2d& p, double radius_m, long until_step) {
  std::erase_if(suppressions_, [&](const Suppression& s) { return s.until_step <= step_; });
  suppressions_.push_back(Suppression{p, radius_m, until_step, floor_index_});
}

bool ReactiveBase::persistent_valid() const {
  return persistent_ && persistent_->floor == floor_index_ && persistent_->until_step > step_;
}

bool ReactiveBase::in_view(const ObjectInstance& instance) const {
  const Eigen::Vector2d d = instance.centroid.head<2>() - position();
  const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - pose_.yaw);
  return std::abs(bearing) <= hfov_rad_ / 2 && d.norm() <= max_depth_m_;
}

std::vector<FloorSummary> ReactiveBase::floor_summaries() const {
  std::map<int, FloorSummary> known;
  for (const auto& [index, f] : floors_) {
    known[index] = FloorSummary{index, static_cast<float>(f->occupancy.explored_m2()),
                                static_cast<uint32_t>(f->frontiers.size()), f->exhausted};
  }
  for (const auto& [index, f] : floors_) {
    for (const StairLandmark& s : f->stairs(kStairUpHeight)) {
      if (!known.count(s.to_floor)) known[s.to_floor] = FloorSummary{s.to_floor, 0, 0, false, false};
    }
  }
  // The entry to each other floor from here: the nearest known stair on this floor that leads there.
  for (const StairLandmark& s : floors_.at(floor_index_)->stairs(kStairUpHeight)) {
    FloorSummary& there = known[s.to_floor];
    const double d = (s.position - position()).norm();
    if (!there.has_entry || d < std::hypot(there.entry_x - pose_.x, there.entry_y - pose_.y)) {
      there.has_entry = true;
      there.entry_x = s.position.x();
      there.entry_y = s.position.y();
      there.entry_leads_up = s.to_floor > floor_index_;
    }
  }
  std::vector<FloorSummary> out;
  for (const auto& [index, summary] : known) out.push_back(summary);
  return out;
}

std::vector<FrontierSummary> ReactiveBase::frontier_summaries() const {
  std::vector<FrontierSummary> out;
  for (const Frontier& f : floors_.at(floor_index_)->frontiers) {
    out.push_back(FrontierSummary{f.id, f.waypoint.x(), f.waypoint.y(), static_cast<float>(f.value),
                                  static_cast<float>(f.distance_m), f.discovery_keyframe_id});
  }
  return out;
}

std::set<int> ReactiveBase::known_floors() const {
  std::set<int> known;
  for (const auto& [index, f] : floors_) {
    known.insert(index);
    for (const StairLandmark& s : f->stairs(kStairUpHeight)) known.insert(s.to_floor);
  }
  return known;
}

}  // namespace fsnav::reactive
