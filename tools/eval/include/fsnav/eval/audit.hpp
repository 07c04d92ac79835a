#pragma once
// The slow-layer audit (issue 19, item 5): per arm and per deliberative loop, from a run's
// results and the reactive base's episode logs (logs/episodes/*/episode.json): triggers and
// model calls per episode, how each trigger ended, what the model chose against what the
// base would have done on its own (argmax for a frontier choice), and the SR of the
// episodes where the two differ.
#include <map>
#include <string>
#include <vector>

#include "fsnav/episode_log/episode_log.hpp"
#include "fsnav/eval/record.hpp"

namespace fsnav::eval {

// The four loops of the paper's appendix table, in its order.
inline const std::vector<std::string> kAuditLoops{"recovery", "distant_frontier", "rescan", "floor_change"};

// The loop that answers a trigger kind ("contact_stall" → "recovery"); empty when unknown.
std::string loop_of_trigger(const std::string& trigger_kind);

struct LoopAudit {
  std::string loop;
  long episodes_triggered = 0;  // episodes with at least one trigger of this loop
  long triggers = 0;
  long calls = 0;
  long image_calls = 0;
  double think_s = 0;
  long commands = 0;    // triggers the slow layer answered with a command
  long unanswered = 0;  // no slow layer waited (reactive_only)
  std::map<std::string, long> fallbacks;  // by cause
  long differs = 0;     // commands whose choice is not the base's own
  double value_gap = 0;  // frontier choices that differ: Σ (argmax value − chosen value)
  long valued_differs = 0;
  long episodes_differ = 0, successes_differ = 0;  // episodes with a differing command
  long episodes_same = 0, successes_same = 0;      // triggered episodes without one
  long fallback_total() const;
};

struct ArmAudit {
  std::string arm;
  long episodes = 0;  // finished records with an episode log
  long successes = 0;
  long records_without_log = 0;
  std::vector<LoopAudit> loops;  // kAuditLoops order
};

// An episode log's triggers, keyed like the record: arm and the benchmark's episode id.
struct EpisodeTriggers {
  std::string arm;
  std::string episode_id;  // without the "<arm>/" prefix the stack ran it under
  std::vector<episode_log::LoggedTrigger> triggers;
};

// Arms in the order their records first appear. Records that did not finish are left out;
// a finished record with no log is counted in records_without_log only.
std::vector<ArmAudit> audit_slow_layer(const std::vector<EpisodeRecord>& records,
                                       const std::vector<EpisodeTriggers>& logs);

// One Markdown table per arm.
std::string format_audit(const std::vector<ArmAudit>& arms);

// Reads every episode log under `episodes_dir`; a log that cannot be read is named in
// `problems` and skipped.
std::vector<EpisodeTriggers> read_episode_triggers(const std::string& episodes_dir, std::vector<std::string>& problems);

}  // namespace fsnav::eval
