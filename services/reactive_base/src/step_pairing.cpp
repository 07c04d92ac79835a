#include "fsnav/reactive_base/step_pairing.hpp"

#include <iterator>
#include <utility>

namespace fsnav::reactive_base {

void StepPairing::start(const std::string& episode_id) {
  started_ = true;
  episode_id_ = episode_id;
  observations_.clear();
  frames_.clear();
  last_answered_.reset();
}

const fsnav_msg_Action* StepPairing::add_observation(dds::Sample<fsnav_msg_Observation> observation) {
  if (!of_running_episode(observation->episode_id)) return nullptr;
  const long step = observation->step;
  if (is_answered(step)) return step == (*last_answered_)->step ? last_answered_->get() : nullptr;
  observations_.emplace(step, std::move(observation));
  return nullptr;
}

void StepPairing::add_frame(dds::Sample<fsnav_msg_PerceptionFrame> frame) {
  if (!of_running_episode(frame->episode_id) || is_answered(frame->step)) return;
  const long step = frame->step;
  frames_.emplace(step, std::move(frame));
}

std::optional<StepPairing::Step> StepPairing::next_ready() {
  if (observations_.empty()) return std::nullopt;
  const auto observation = observations_.begin();
  const auto frame = frames_.find(observation->first);
  if (frame == frames_.end()) {
    frames_.erase(frames_.begin(), frames_.lower_bound(observation->first));
    return std::nullopt;
  }
  Step step{std::move(observation->second), std::move(frame->second)};
  frames_.erase(frames_.begin(), std::next(frame));
  observations_.erase(observation);
  return step;
}

void StepPairing::answered(dds::Sample<fsnav_msg_Action> action) { last_answered_ = std::move(action); }

}  // namespace fsnav::reactive_base
