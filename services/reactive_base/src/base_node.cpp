#include "fsnav/reactive_base/base_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/reactive_base/rgb_source.hpp"
#include "fsnav/reactive_base/slow_layer_waits.hpp"
#include "messages.hpp"

namespace fsnav::reactive_base {

using Clock = std::chrono::steady_clock;

namespace {

// A step's image from the sim, asked for while the step is current (the observation said
// IMAGE_ON_REQUEST): the sim holds the step's render until the action comes.
class SimFrames final : public RgbSource {
 public:
  SimFrames(dds::Participant& participant, std::chrono::milliseconds timeout)
      : requester_(participant, topics::kFrameRequest, topics::kFrameReply, "reactive_base"), timeout_(timeout) {}

  void set_episode(const std::string& episode_id) { episode_id_ = episode_id; }

  Expected<RgbEncoding, std::string> fetch(long step, std::vector<uint8_t>& bytes) override {
    dds::Sample<fsnav_msg_FrameRequest> request;
    dds::assign(request->episode_id, episode_id_);
    request->step = static_cast<int32_t>(step);
    auto reply = requester_.call(*request, timeout_);
    if (!reply) return unexpected(std::string("frame request: ") + dds::to_string(reply.error()));
    const fsnav_msg_FrameReply& r = **reply;
    if (r.error[0] != '\0') return unexpected(std::string("frame request: ") + r.error);
    bytes.assign(r.rgb._buffer, r.rgb._buffer + r.rgb._length);
    return to_rgb_encoding(r.rgb_encoding);
  }

 private:
  dds::Requester<fsnav_msg_FrameRequest, fsnav_msg_FrameReply> requester_;
  std::chrono::milliseconds timeout_;
  std::string episode_id_;
};

}  // namespace

struct BaseNode::Io {
  Io(dds::Participant& participant, const ServiceConfig& service)
      : specs(participant, topics::kEpisodeSpec),
        observations(participant, topics::kObservation),
        frames(participant, topics::kPerception),
        actions(participant, topics::kAction),
        keyframes(participant, topics::kKeyframe),
        semantics(participant, topics::kMemoryObservation),
        traces(participant, topics::kStepTrace),
        clock(participant, topics::kClock),
        gate(participant, topics::kGateRequest, topics::kGateReply, "reactive_base"),
        deliberator(participant, topics::kTrigger, topics::kCommand, "reactive_base"),
        images(participant, std::chrono::milliseconds(service.frame_timeout_ms)),
        wakeup(participant) {
    // tick() takes from every reader in its own order; the waitset only ends its sleep, on the
    // perception frame too, which may come after its observation.
    for (dds_entity_t reader : {observations.handle(), frames.handle(), specs.handle(), clock.handle()})
      wakeup.attach(reader, [] {});
  }

  dds::Reader<fsnav_msg_EpisodeSpec> specs;
  dds::Reader<fsnav_msg_Observation> observations;
  dds::Reader<fsnav_msg_PerceptionFrame> frames;
  dds::Writer<fsnav_msg_Action> actions;
  dds::Writer<fsnav_msg_Keyframe> keyframes;
  dds::Writer<fsnav_msg_SemanticObservation> semantics;
  dds::Writer<fsnav_msg_StepTrace> traces;
  dds::Reader<fsnav_msg_Clock> clock;
  dds::Requester<fsnav_msg_GateRequest, fsnav_msg_GateReply> gate;
  dds::Requester<fsnav_msg_Trigger, fsnav_msg_Command> deliberator;
  SimFrames images;  // the steps' images the observations left out
  dds::WaitSet wakeup;
};

BaseNode::BaseNode(dds::Participant& participant, ReactiveConfig config, std::string episode_log_dir)
    : config_(std::move(config)),
      episode_log_dir_(std::move(episode_log_dir)),
      io_(std::make_unique<Io>(participant, config_.service)) {}

BaseNode::~BaseNode() = default;

void BaseNode::tick() {
  io_->wakeup.dispatch(std::chrono::milliseconds(50));
  take_specs();
  for (auto& c : io_->clock.take_all()) fast_sim_ = !c.data->real_time;
  if (!fast_sim_.has_value()) {
    // The slow layer's time limits depend on the sim's mode, and the Clock is a topic of its
    // own that may match after the observations do: no step runs before it is known. The
    // sim publishes it with each step and each re-send, so the wait is one re-send at most.
    if (!io_->observations.take_all().empty()) spdlog::debug("a step before the sim's clock: waiting for the clock");
    return;
  }
  for (auto& o : io_->observations.take_all()) {
    const long step = o.data->step;
    if (const fsnav_msg_Action* answer = steps_.add_observation(std::move(o.data))) {
      spdlog::debug("step {}: received again, action repeated", step);
      io_->actions.write(*answer);
    }
  }
  for (auto& f : io_->frames.take_all()) steps_.add_frame(std::move(f.data));
  while (auto step = steps_.next_ready()) run_step(*step->observation, *step->frame);
}

void BaseNode::take_specs() {
  for (auto& s : io_->specs.take_all()) {
    const fsnav_msg_EpisodeSpec& spec = *s.data;
    // The same episode again (durability); a later run of the same episode id is a new one.
    if (episode_ && episode_id_ == spec.episode_id && run_id_ == spec.run_id) continue;
    write_episode_log("new_episode");
    episode_id_ = spec.episode_id;
    io_->images.set_episode(episode_id_);
    run_id_ = spec.run_id;
    slow_layer_ = spec.ablation.slow_layer;
    episode_ = std::make_unique<ReactiveBase>(config_, to_context(spec));
    if (!episode_log_dir_.empty()) {
      recorder_.emplace(EpisodeLogHeader{spec.episode_id, spec.arm, spec.building, spec.goal_category},
                        config_.memory.semantic_block);
    }
    steps_.start(episode_id_);
    spdlog::info("episode {}: goal {}, arm {}, slow layer {}", episode_id_, spec.goal_category, spec.arm,
                 slow_layer_ ? "on" : "off");
  }
}

void BaseNode::run_step(const fsnav_msg_Observation& obs, const fsnav_msg_PerceptionFrame& frame) {
  ReactiveBase& base = *episode_;
  const bool gate_present = slow_layer_ && io_->gate.replier_matched();
  base.set_gate_present(gate_present);
  StepInput input = to_input(obs, frame);
  input.rgb_source = &io_->images;
  const PerceptionOutput out = base.perceive(input);
  if (recorder_) recorder_->record(obs.step, out);
  publish_memory(out);
  if (gate_present) ask_gate(base, obs.step, out.gate_requests);
  for (const TriggerEvent& t : out.triggers) deliberate(base, t);
  const Decision d = base.decide();
  dds::Sample<fsnav_msg_Action> action;
  fill_action(*action, episode_id_, obs.step, d);
  io_->actions.write(action);
  steps_.answered(std::move(action));
  dds::Sample<fsnav_msg_StepTrace> trace;
  fill_trace(*trace, episode_id_, d.trace);
  io_->traces.write(trace);
  if (recorder_) recorder_->record(d);
  if (d.action == ActionKind::Stop) write_episode_log("stop");
}

// Once per episode, after the last action is out: the only costly part of the log.
void BaseNode::write_episode_log(const std::string& end) {
  if (!recorder_ || !episode_) return;
  const auto start = Clock::now();
  const auto written = episode_log::write_episode_log(recorder_->finish(*episode_, end), episode_log_dir_);
  if (written) {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
    spdlog::info("episode {}: log written to {} ({} ms)", episode_id_, *written, ms);
  } else {
    spdlog::error("episode {}: episode log not written: {}", episode_id_, written.error());
  }
  recorder_.reset();
}

void BaseNode::publish_memory(const PerceptionOutput& out) {
  for (const KeyframeWrite& k : out.keyframes) {
    dds::Sample<fsnav_msg_Keyframe> s;
    fill_keyframe(*s, episode_id_, k);
    io_->keyframes.write(s);
  }
  for (const SemanticWrite& w : out.semantics) {
    dds::Sample<fsnav_msg_SemanticObservation> s;
    fill_semantic(*s, episode_id_, w);
    io_->semantics.write(s);
  }
}

// One request at a time: the requester keeps only the reply it waits for.
void BaseNode::ask_gate(ReactiveBase& base, long step, const std::vector<GateCandidate>& candidates) {
  const auto deadline = Clock::now() + gate_wait(config_.service, *fast_sim_);
  for (const GateCandidate& c : candidates) {
    dds::Sample<fsnav_msg_GateRequest> request;
    fill_gate_request(*request, episode_id_, step, c);
    const std::string id = io_->gate.send(*request);
    auto reply = io_->gate.wait_reply(id, deadline);
    if (!reply) {
      spdlog::debug("step {}: gate {} for candidate {}: fail-open", step, dds::to_string(reply.error()),
                    c.candidate_id);
      continue;  // decide() fuses it (fail-open)
    }
    base.resolve_gate(c.candidate_id, to_answer(**reply));
  }
}

// Every trigger is published; the base waits only when a deliberator is there to answer.
void BaseNode::deliberate(ReactiveBase& base, const TriggerEvent& t) {
  dds::Sample<fsnav_msg_Trigger> trigger;
  fill_trigger(*trigger, episode_id_, t);
  const bool present = io_->deliberator.replier_matched();
  const std::string id = io_->deliberator.send(*trigger);
  if (!slow_layer_) return;
  if (!present) {
    base.note_fallback(FallbackCause::NoDeliberator);
    return;
  }
  base.note_deliberating();
  const auto deadline = Clock::now() + command_wait(config_.service, *fast_sim_);
  auto command = io_->deliberator.wait_reply(id, deadline);
  if (!command) {
    spdlog::warn("step {}: deliberator {} on {}; continuing reactively", t.step, dds::to_string(command.error()),
                 to_string(t.kind));
    base.note_fallback(fallback_cause(command.error()));
    return;
  }
  base.apply_command(t.kind, to_command(**command));
}

}  // namespace fsnav::reactive_base
