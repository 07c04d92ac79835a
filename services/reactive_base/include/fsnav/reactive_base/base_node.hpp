#pragma once
// reactive_base's DDS adapter. For each step k of the running episode it pairs Observation k
// with PerceptionFrame k (StepPairing), runs perceive(), publishes memory writes and
// triggers, consults the gate and the deliberator when they are present (never in
// reactive_only; slow_layer_waits.hpp), runs decide() and writes Action k. At episode end
// (STOP, a new episode, or shutdown) it writes the episode log for fsnav-map when an episode
// log directory is given.
#include <memory>
#include <optional>
#include <string>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/episode_recorder.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"
#include "fsnav/reactive_base/step_pairing.hpp"

namespace fsnav::reactive_base {

class BaseNode {
 public:
  // `episode_log_dir`: where episode logs go (prepare_episode_log_dir); empty: no logs.
  BaseNode(dds::Participant& participant, ReactiveConfig config, std::string episode_log_dir);
  ~BaseNode();
  BaseNode(const BaseNode&) = delete;
  BaseNode& operator=(const BaseNode&) = delete;

  // Waits up to 50 ms for an observation, a perception frame, a spec or the clock, then handles
  // specs, the clock and every step that is ready.
  void tick();

  // The running episode's log, if it has not been written yet.
  void finish() { write_episode_log("shutdown"); }

 private:
  struct Io;  // the DDS readers, writers and requesters
  void take_specs();
  void run_step(const fsnav_msg_Observation& obs, const fsnav_msg_PerceptionFrame& frame);
  void write_episode_log(const std::string& end);
  void publish_memory(const PerceptionOutput& out);
  void ask_gate(ReactiveBase& base, long step, const std::vector<GateCandidate>& candidates);
  void deliberate(ReactiveBase& base, const TriggerEvent& t);

  ReactiveConfig config_;
  std::string episode_log_dir_;  // empty: no episode logs
  std::unique_ptr<Io> io_;

  std::string episode_id_;
  std::string run_id_;
  bool slow_layer_ = false;
  std::optional<bool> fast_sim_;  // the sim's clock says fast mode (else real time); unknown before its first sample
  std::unique_ptr<ReactiveBase> episode_;
  std::optional<EpisodeRecorder> recorder_;  // while the running episode's log is unwritten
  StepPairing steps_;
};

}  // namespace fsnav::reactive_base
