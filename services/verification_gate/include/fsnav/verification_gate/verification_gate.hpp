#pragma once
// The verification gate (DESIGN.md §1, §4): per goal candidate, the detection's crop and
// category go to the model (purpose gate, task verify) for accept or reject, under a cap
// of its own. It fails open: a refusal, an outage, an unparsable reply or a spent cap
// accepts the candidate (GATE_ACCEPT_FAIL_OPEN). Counts and veto rate per episode.
#include <cstdint>
#include <string>

#include "fsnav.h"
#include "fsnav/common/config.hpp"
#include "fsnav/slow/ports.hpp"

namespace fsnav::verification_gate {

struct GateSettings {
  std::string proxy_address;
  double call_timeout_s = 20;
  int cap_per_episode = 40;            // calls; the proxy's gate cap is a second, per-run bound
  double reject_min_confidence = 0.6;  // a "not the target" below this confidence does not veto
  std::string prompt;                  // {{category}} is filled in
};
GateSettings load_gate_settings(const Config& config);

struct GateEpisode {
  std::string episode_id;
  std::string run_key;  // slow::proxy_run_key; the episode id until the episode's spec is seen
};

struct GateCounters {
  uint64_t requests = 0;
  uint64_t calls = 0;       // requests that reached the model
  uint64_t accepts = 0;
  uint64_t rejects = 0;     // vetoes
  uint64_t fail_open = 0;
  uint64_t bad_input = 0;   // of the fail-opens: malformed requests
  uint64_t over_cap = 0;    // of the fail-opens: the gate's own cap was spent
  double veto_rate() const { return requests ? static_cast<double>(rejects) / static_cast<double>(requests) : 0.0; }
};

struct GateDecision {
  fsnav_msg_GateVerdict verdict = fsnav_msg_GATE_ACCEPT_FAIL_OPEN;
  std::string reason;
  double confidence = 0;  // the model's, in its answer; 0 when failed open
};

class VerificationGate {
 public:
  VerificationGate(GateSettings settings, slow::ModelPort& model);

  // Logs the finished episode's counts and veto rate, then resets them.
  void start_episode(GateEpisode episode);
  const GateEpisode& episode() const { return episode_; }
  // The episode of the newest spec: a new episode or run starts afresh; the spec of the
  // episode decide() already started under a provisional key (its requests came first)
  // only brings the proper run key, and the counts are kept.
  void follow(GateEpisode episode);
  // True when the spec of `episode_id` has been followed (its run key is known).
  bool follows_spec_of(const std::string& episode_id) const {
    return episode_.episode_id == episode_id && !provisional();
  }

  GateDecision decide(const fsnav_msg_GateRequest& request);
  const GateCounters& counters() const { return counters_; }

 private:
  // decide() started the episode from a request, before its spec: keyed by its id alone.
  bool provisional() const { return episode_.run_key == episode_.episode_id; }
  GateDecision fail_open(std::string reason);
  GateDecision ask_model(const fsnav_msg_GateRequest& request);

  GateSettings settings_;
  slow::ModelPort& model_;
  GateEpisode episode_;
  GateCounters counters_;
};

}  // namespace fsnav::verification_gate
