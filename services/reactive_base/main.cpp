// reactive_base: wires DDS to the fsnav_reactive library. For each step k of the running
// episode it pairs Observation k with PerceptionFrame k, runs perceive(), publishes memory
// writes and triggers, consults the gate and the deliberator when they are present (never
// in reactive_only), runs decide() and writes Action k. At episode end (STOP, a new
// episode, or shutdown) it writes the episode log for fsnav-map when episode_log.dir is set.
#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/reactive/config.hpp"
#include "fsnav/reactive/episode_recorder.hpp"
#include "fsnav/reactive/reactive_base.hpp"
#include "messages.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::reactive;
using Clock = std::chrono::steady_clock;

class BaseNode {
 public:
  BaseNode(ServiceNode& node, ReactiveConfig config, std::string episode_log_dir)
      : config_(std::move(config)),
        episode_log_dir_(std::move(episode_log_dir)),
        specs_(node.participant(), topics::kEpisodeSpec),
        observations_(node.participant(), topics::kObservation),
        frames_(node.participant(), topics::kPerception),
        actions_(node.participant(), topics::kAction),
        keyframes_(node.participant(), topics::kKeyframe),
        semantics_(node.participant(), topics::kMemoryObservation),
        traces_(node.participant(), topics::kStepTrace),
        clock_(node.participant(), topics::kClock),
        gate_(node.participant(), topics::kGateRequest, topics::kGateReply, "reactive_base"),
        deliberator_(node.participant(), topics::kTrigger, topics::kCommand, "reactive_base") {}

  void tick() {
    observations_.wait(std::chrono::milliseconds(50));
    take_specs();
    for (auto& c : clock_.take_all()) fast_sim_ = !c.data->real_time;
    if (!fast_sim_.has_value()) {
      // The slow layer's time limits depend on the sim's mode, and the Clock is a topic of its
      // own that may match after the observations do: no step runs before it is known. The
      // sim publishes it with each step and each re-send, so the wait is one re-send at most.
      if (!observations_.take_all().empty()) spdlog::debug("a step before the sim's clock: waiting for the clock");
      return;
    }
    for (auto& o : observations_.take_all()) {
      if (!episode_ || episode_id_ != o.data->episode_id) continue;
      if (answered(o.data->step)) {
        repeat_answer(o.data->step);
        continue;
      }
      observations_by_step_.emplace(o.data->step, std::move(o.data));
    }
    for (auto& f : frames_.take_all()) {
      if (episode_ && episode_id_ == f.data->episode_id && !answered(f.data->step)) {
        frames_by_step_.emplace(f.data->step, std::move(f.data));
      }
    }
    run_ready_steps();
  }

  // The running episode's log, if it has not been written yet.
  void finish() { write_episode_log("shutdown"); }

 private:
  void take_specs() {
    for (auto& s : specs_.take_all()) {
      const fsnav_msg_EpisodeSpec& spec = *s.data;
      // The same episode again (durability); a later run of the same episode id is a new one.
      if (episode_ && episode_id_ == spec.episode_id && run_id_ == spec.run_id) continue;
      write_episode_log("new_episode");
      episode_id_ = spec.episode_id;
      run_id_ = spec.run_id;
      slow_layer_ = spec.ablation.slow_layer;
      episode_ = std::make_unique<ReactiveBase>(config_, to_context(spec));
      if (!episode_log_dir_.empty()) {
        recorder_.emplace(EpisodeLogHeader{spec.episode_id, spec.arm, spec.building, spec.goal_category},
                          config_.memory.semantic_block);
      }
      observations_by_step_.clear();
      frames_by_step_.clear();
      last_answered_.reset();
      spdlog::info("episode {}: goal {}, arm {}, slow layer {}", episode_id_, spec.goal_category, spec.arm,
                   slow_layer_ ? "on" : "off");
    }
  }

  // The sim re-sends a step it got no action for within republish_s: the action was lost, or
  // the step took longer (a deliberation). Running that step again would advance the base's
  // state twice for one step; the stored answer is sent again instead (the sim ignores it if
  // the first one arrived).
  bool answered(long step) const { return last_answered_ && step <= (*last_answered_)->step; }
  void repeat_answer(long step) {
    if (step != (*last_answered_)->step) return;
    spdlog::debug("step {}: received again, action repeated", step);
    actions_.write(*last_answered_);
  }

  void run_ready_steps() {
    while (!observations_by_step_.empty()) {
      auto obs = observations_by_step_.begin();
      auto frame = frames_by_step_.find(obs->first);
      if (frame == frames_by_step_.end()) {
        // Frames for steps before this observation will never be used.
        frames_by_step_.erase(frames_by_step_.begin(), frames_by_step_.lower_bound(obs->first));
        return;
      }
      run_step(*obs->second, *frame->second);
      frames_by_step_.erase(frames_by_step_.begin(), std::next(frame));
      observations_by_step_.erase(observations_by_step_.begin(), std::next(obs));
    }
  }

  void run_step(const fsnav_msg_Observation& obs, const fsnav_msg_PerceptionFrame& frame) {
    ReactiveBase& base = *episode_;
    const bool gate_present = slow_layer_ && gate_.replier_matched();
    base.set_gate_present(gate_present);
    const PerceptionOutput out = base.perceive(to_input(obs, frame));
    if (recorder_) recorder_->record(obs.step, out);
    publish_memory(out);
    if (gate_present) ask_gate(base, obs.step, out.gate_requests);
    for (const TriggerEvent& t : out.triggers) deliberate(base, t);
    const Decision d = base.decide();
    dds::Sample<fsnav_msg_Action> action;
    fill_action(*action, episode_id_, obs.step, d);
    actions_.write(action);
    last_answered_ = std::move(action);
    dds::Sample<fsnav_msg_StepTrace> trace;
    fill_trace(*trace, episode_id_, d.trace);
    traces_.write(trace);
    if (recorder_) recorder_->record(d);
    if (d.action == ActionKind::Stop) write_episode_log("stop");
  }

  // Once per episode, after the last action is out: the only costly part of the log.
  void write_episode_log(const std::string& end) {
    if (!recorder_ || !episode_) return;
    const auto start = Clock::now();
    const auto written = fsnav::episode_log::write_episode_log(recorder_->finish(*episode_, end), episode_log_dir_);
    if (written) {
      const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
      spdlog::info("episode {}: log written to {} ({} ms)", episode_id_, *written, ms);
    } else {
      spdlog::error("episode {}: episode log not written: {}", episode_id_, written.error());
    }
    recorder_.reset();
  }

  void publish_memory(const PerceptionOutput& out) {
    for (const KeyframeWrite& k : out.keyframes) {
      dds::Sample<fsnav_msg_Keyframe> s;
      fill_keyframe(*s, episode_id_, k);
      keyframes_.write(s);
    }
    for (const SemanticWrite& w : out.semantics) {
      dds::Sample<fsnav_msg_SemanticObservation> s;
      fill_semantic(*s, episode_id_, w);
      semantics_.write(s);
    }
  }

  // One request at a time: the requester keeps only the reply it waits for.
  void ask_gate(ReactiveBase& base, long step, const std::vector<GateCandidate>& candidates) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(*fast_sim_ ? config_.service.gate_timeout_fast_ms
                                                                                : config_.service.gate_timeout_ms);
    for (const GateCandidate& c : candidates) {
      dds::Sample<fsnav_msg_GateRequest> request;
      fill_gate_request(*request, episode_id_, step, c);
      const std::string id = gate_.send(*request);
      auto reply = gate_.wait_reply(id, deadline);
      if (!reply) {
        spdlog::debug("step {}: gate {} for candidate {}: fail-open", step, dds::to_string(reply.error()),
                     c.candidate_id);
        continue;  // decide() fuses it (fail-open)
      }
      base.resolve_gate(c.candidate_id, to_outcome((*reply)->verdict));
    }
  }

  // Every trigger is published; the base waits only when a deliberator is there to answer.
  void deliberate(ReactiveBase& base, const TriggerEvent& t) {
    dds::Sample<fsnav_msg_Trigger> trigger;
    fill_trigger(*trigger, episode_id_, t);
    const bool present = deliberator_.replier_matched();
    const std::string id = deliberator_.send(*trigger);
    if (!slow_layer_) return;
    if (!present) {
      base.note_fallback(FallbackCause::NoDeliberator);
      return;
    }
    base.note_deliberating();
    const auto deadline = Clock::now() + std::chrono::milliseconds(*fast_sim_ ? config_.service.command_timeout_fast_ms
                                                                                : config_.service.command_timeout_ms);
    auto command = deliberator_.wait_reply(id, deadline);
    if (!command) {
      spdlog::warn("step {}: deliberator {} on {}; continuing reactively", t.step, dds::to_string(command.error()),
                   to_string(t.kind));
      base.note_fallback(cause_of(command.error()));
      return;
    }
    base.apply_command(t.kind, to_command(**command));
  }

  static FallbackCause cause_of(dds::RequestError error) {
    switch (error) {
      case dds::RequestError::ReplierLost: return FallbackCause::DeliberatorLost;
      case dds::RequestError::NoReplier: return FallbackCause::NoDeliberator;
      case dds::RequestError::Timeout: break;
    }
    return FallbackCause::Timeout;
  }

  ReactiveConfig config_;
  std::string episode_log_dir_;  // empty: no episode logs
  dds::Reader<fsnav_msg_EpisodeSpec> specs_;
  dds::Reader<fsnav_msg_Observation> observations_;
  dds::Reader<fsnav_msg_PerceptionFrame> frames_;
  dds::Writer<fsnav_msg_Action> actions_;
  dds::Writer<fsnav_msg_Keyframe> keyframes_;
  dds::Writer<fsnav_msg_SemanticObservation> semantics_;
  dds::Writer<fsnav_msg_StepTrace> traces_;
  dds::Reader<fsnav_msg_Clock> clock_;
  dds::Requester<fsnav_msg_GateRequest, fsnav_msg_GateReply> gate_;
  dds::Requester<fsnav_msg_Trigger, fsnav_msg_Command> deliberator_;

  std::string episode_id_;
  std::string run_id_;
  bool slow_layer_ = false;
  std::optional<bool> fast_sim_;  // the sim's clock says fast mode (else real time); unknown before its first sample
  std::unique_ptr<ReactiveBase> episode_;
  std::optional<EpisodeRecorder> recorder_;  // while the running episode's log is unwritten
  std::map<long, dds::Sample<fsnav_msg_Observation>> observations_by_step_;
  std::map<long, dds::Sample<fsnav_msg_PerceptionFrame>> frames_by_step_;
  std::optional<dds::Sample<fsnav_msg_Action>> last_answered_;  // of the running episode
};

// The service's own flag: --episode-log-dir DIR (overrides episode_log.dir; "" turns logs off).
std::optional<std::string> episode_log_flag(const std::vector<std::string>& extra) {
  std::optional<std::string> dir;
  for (size_t i = 0; i < extra.size(); ++i) {
    if (extra[i] == "--episode-log-dir" && i + 1 < extra.size()) {
      dir = extra[++i];
    } else {
      throw std::invalid_argument("unknown argument '" + extra[i] +
                                  "' (reactive_base takes the standard flags and --episode-log-dir DIR)");
    }
  }
  return dir;
}

}  // namespace

int main(int argc, char** argv) {
  return fsnav::run_service("reactive_base", argc, argv, [](fsnav::ServiceNode& node) {
    const fsnav::Config file = fsnav::Config::load(node.config_path("reactive_base.yaml"));
    const auto config = fsnav::reactive::load_reactive_config(file);
    const std::string episode_log_dir = fsnav::reactive::prepare_episode_log_dir(
        file, config.episode_log, episode_log_flag(node.options().extra), node.options().log_dir);
    if (!episode_log_dir.empty()) spdlog::info("episode logs go to {}", episode_log_dir);
    BaseNode base(node, config, episode_log_dir);
    node.run([&] { base.tick(); });
    base.finish();
  });
}
