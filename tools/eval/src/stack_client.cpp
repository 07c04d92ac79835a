#include "fsnav/eval/stack_client.hpp"

#include <cstring>
#include <limits>
#include <numeric>
#include <thread>

#include "fsnav/common/fallback_causes.hpp"

namespace fsnav::eval {

namespace {

fsnav_msg_FrontierChoice to_idl(FrontierChoice choice) {
  switch (choice) {
    case FrontierChoice::Argmax: return fsnav_msg_FRONTIER_ARGMAX;
    case FrontierChoice::DeliberateAll: return fsnav_msg_FRONTIER_DELIBERATE_ALL;
    case FrontierChoice::DeliberateFar: break;
  }
  return fsnav_msg_FRONTIER_DELIBERATE_FAR;
}

FailureClass from_idl(fsnav_msg_FailureClass failure) {
  switch (failure) {
    case fsnav_msg_FAILURE_FALSE_POSITIVE: return FailureClass::FalsePositive;
    case fsnav_msg_FAILURE_FALSE_NEGATIVE: return FailureClass::FalseNegative;
    case fsnav_msg_FAILURE_NO_FRONTIER: return FailureClass::NoFrontier;
    case fsnav_msg_FAILURE_STEP_OUT: return FailureClass::StepOut;
    case fsnav_msg_FAILURE_NEAR_MISS: return FailureClass::NearMiss;
    case fsnav_msg_FAILURE_NONE: break;
  }
  return FailureClass::None;
}

std::string rule_name(fsnav_msg_SuccessRule rule) {
  switch (rule) {
    case fsnav_msg_SUCCESS_HABITAT_VIEW_POINT: return kRuleViewPoint;
    case fsnav_msg_SUCCESS_SEMEXP_FOOTPRINT: return kRuleFootprint;
  }
  return "rule " + std::to_string(static_cast<int>(rule));
}

// The sim's -1 marks "no goal box on the end floor".
EndState end_state_from(const fsnav_msg_EpisodeResult& result) {
  EndState end;
  end.dts_m = result.dts_m;
  end.pose = {result.end_pose.x, result.end_pose.y, result.end_pose.yaw};
  end.floor = result.end_floor;
  end.goal_distance_m = result.goal_distance_m < 0 ? std::numeric_limits<double>::infinity() : result.goal_distance_m;
  return end;
}

}  // namespace

void fill_spec(const EpisodeRequest& request, fsnav_msg_EpisodeSpec& spec) {
  const EpisodeEntry& e = *request.episode;
  dds::assign(spec.episode_id, request.stack_episode_id);
  spec.step = 0;
  dds::assign(spec.run_id, request.run_id);
  dds::assign(spec.arm, request.arm->name);
  dds::assign(spec.building, e.building_path);
  dds::assign(spec.goal_category, e.goal_category);
  spec.floor = e.floor;
  spec.start = fsnav_msg_OdomPose{e.x, e.y, 0.0, e.yaw};
  spec.max_steps = request.max_steps;
  spec.seed = request.seed;
  const Ablation& a = request.arm->ablation;
  spec.ablation.frontier_choice = to_idl(a.frontier_choice);
  spec.ablation.evidence = a.evidence == EvidenceMode::OneShot ? fsnav_msg_EVIDENCE_ONE_SHOT : fsnav_msg_EVIDENCE_ADAPTIVE;
  spec.ablation.semantic_grid = a.semantic_grid;
  spec.ablation.rescan = a.rescan;
  spec.ablation.slow_layer = a.slow_layer;
  spec.ablation.occlusion_check = a.occlusion_check;
  spec.success_rule = e.success_rule == kRuleFootprint ? fsnav_msg_SUCCESS_SEMEXP_FOOTPRINT
                                                       : fsnav_msg_SUCCESS_HABITAT_VIEW_POINT;
}

EpisodeOutcome outcome_from(const fsnav_msg_EpisodeResult& result) {
  EpisodeOutcome o;
  o.success = result.success;
  o.spl = result.spl;
  o.steps = result.steps;
  o.path_length_m = result.path_length_m;
  o.geodesic_m = result.geodesic_m;
  o.failure = from_idl(result.failure_class);
  o.end = end_state_from(result);
  o.success_rule = rule_name(result.success_rule);
  const auto& c = result.counters;
  o.counters = RecordCounters{static_cast<long>(c.calls),          static_cast<long>(c.image_calls),
                        c.think_s,                           static_cast<long>(c.gate_calls),
                        static_cast<long>(c.gate_vetoes),    static_cast<long>(c.gate_fail_open),
                        static_cast<long>(c.floor_calls),    static_cast<long>(c.rescans_fired),
                        static_cast<long>(c.rescans_yielding), static_cast<long>(c.triggers),
                        static_cast<long>(c.fallbacks)};
  o.counters.recalled_views = static_cast<long>(result.recalls.views);
  o.counters.recalled_views_in_sight = static_cast<long>(result.recalls.views_in_sight);
  const msg::FallbackTally causes = msg::to_tally(c.fallback_causes);
  for (size_t cause = 1; cause < causes.size(); ++cause)
    if (causes[cause] > 0) o.counters.fallback_causes[msg::kFallbackCauseNames[cause]] = static_cast<long>(causes[cause]);
  // A result the stack contradicts itself on is a stack error, not an outcome to average.
  if (result.geodesic_m < 0)  // the sim's mark for an episode it could not start
    o.error = "the sim could not start the episode (its log says why)";
  else if (o.success != (o.failure == FailureClass::None))
    o.error = "result says success=" + std::string(o.success ? "true" : "false") + " with failure class " +
              to_string(o.failure);
  else if (!(o.spl >= 0 && o.spl <= 1))
    o.error = "result has SPL " + std::to_string(o.spl) + " outside [0, 1]";
  else if (o.steps < 0)
    o.error = "result has negative steps";
  else if (!is_success_rule(o.success_rule))
    o.error = "result has success_rule " + o.success_rule + ", not a SuccessRule";
  else if (!(o.end.dts_m >= 0) || (o.success && o.end.dts_m != 0))
    o.error = "result has distance to success " + std::to_string(o.end.dts_m) + " m with success=" +
              (o.success ? "true" : "false") + " (the sim lost track of the robot's cell)";
  else if (result.end_floor < 0)
    o.error = "result has end floor " + std::to_string(result.end_floor);
  else if (const auto sum = std::accumulate(causes.begin(), causes.end(), uint64_t{0}); sum != c.fallbacks)
    o.error = "result's fallback causes sum to " + std::to_string(sum) + " but it counts " + std::to_string(c.fallbacks) +
              " fallbacks";
  return o;
}

StackClient::StackClient(const dds::Participant& participant, StackClientOptions options)
    : options_(std::move(options)),
      spec_writer_(participant, topics::kEpisodeSpec),
      result_reader_(participant, topics::kEpisodeResult) {}

bool StackClient::wait_for_stack(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (spec_writer_.matched_readers() == 0 || result_reader_.matched_writers() == 0) {
    if (std::chrono::steady_clock::now() >= until || options_.stop()) return false;
    options_.idle();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

EpisodeOutcome StackClient::execute(const EpisodeRequest& request) {
  dds::Sample<fsnav_msg_EpisodeSpec> spec;
  fill_spec(request, *spec);
  spec_writer_.write(spec);
  const auto deadline = std::chrono::steady_clock::now() + options_.episode_timeout;
  EpisodeOutcome outcome;
  bool answered = false;
  while (!answered) {
    if (options_.stop()) {
      outcome.interrupted = true;
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      outcome.error = "timeout: no episode/result within " +
                      std::to_string(options_.episode_timeout.count() / 1000.0).substr(0, 6) + " s";
      break;
    }
    options_.idle();
    if (!result_reader_.wait(options_.poll)) continue;
    for (const auto& received : result_reader_.take_all()) {
      const auto& result = *received.data;
      // Results of other runs (a shared stack, transient-local replays) are not ours.
      if (std::strcmp(result.episode_id, request.stack_episode_id.c_str()) != 0 ||
          std::strcmp(result.run_id, request.run_id.c_str()) != 0)
        continue;
      outcome = outcome_from(result);
      // A sim that scores by another rule than the set declares (an older sim ignores the
      // field) would mix rules in one table.
      if (outcome.error.empty() && outcome.success_rule != request.episode->success_rule)
        outcome.error = "the sim scored by " + outcome.success_rule + " but the episode set declares " +
                        request.episode->success_rule;
      answered = true;
    }
  }
  // The episode is over for us: drop its spec so that a restarted service does not get it
  // replayed as transient-local state.
  dds_unregister_instance(spec_writer_.handle(), spec.get());
  return outcome;
}

}  // namespace fsnav::eval
