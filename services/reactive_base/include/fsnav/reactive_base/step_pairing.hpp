#pragma once
// The lock-step bookkeeping of the base's DDS adapter (BaseNode), without DDS entities:
// Observation k is paired with PerceptionFrame k of the running episode, and a step that was
// answered already is never run again.
//
// The sim re-sends a step it got no action for within republish_s: the action was lost, or
// the step took longer (a deliberation). Running that step again would advance the base's
// state twice for one step; the recorded answer is sent again instead (the sim ignores it if
// the first one arrived).
#include <map>
#include <optional>
#include <string>

#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/topics.hpp"

namespace fsnav::reactive_base {

class StepPairing {
 public:
  struct Step {
    dds::Sample<fsnav_msg_Observation> observation;
    dds::Sample<fsnav_msg_PerceptionFrame> frame;
  };

  // A new episode: whatever was held or answered for the previous one is dropped.
  void start(const std::string& episode_id);

  // Holds an observation of the running episode until the frame of its step arrives. One of a
  // step already answered is not held: for the step answered last, the recorded action is
  // returned, to be sent again; an older step, another episode or no episode yet: nullptr.
  const fsnav_msg_Action* add_observation(dds::Sample<fsnav_msg_Observation> observation);
  // Holds a frame of the running episode for a step not answered yet; drops any other.
  void add_frame(dds::Sample<fsnav_msg_PerceptionFrame> frame);

  // The earliest held observation with the frame of its step, released with the frames
  // before it. nullopt while its frame is missing; frames of earlier steps, which will never
  // be used, are dropped then.
  std::optional<Step> next_ready();

  // Records the action that answered its step (`action->step`).
  void answered(dds::Sample<fsnav_msg_Action> action);
  bool is_answered(long step) const { return last_answered_ && step <= (*last_answered_)->step; }

  size_t held_observations() const { return observations_.size(); }
  size_t held_frames() const { return frames_.size(); }

 private:
  bool of_running_episode(const char* episode_id) const { return started_ && episode_id_ == episode_id; }

  bool started_ = false;
  std::string episode_id_;
  std::map<long, dds::Sample<fsnav_msg_Observation>> observations_;
  std::map<long, dds::Sample<fsnav_msg_PerceptionFrame>> frames_;
  std::optional<dds::Sample<fsnav_msg_Action>> last_answered_;  // of the running episode
};

}  // namespace fsnav::reactive_base
