// The base's step bookkeeping without DDS: Observation k runs with PerceptionFrame k of the
// running episode only, in step order; a re-sent step is answered again, never run again.
#include <gtest/gtest.h>

#include <string>

#include "fsnav/reactive_base/step_pairing.hpp"

namespace fsnav::reactive_base {
namespace {

dds::Sample<fsnav_msg_Observation> observation(const std::string& episode, long step) {
  dds::Sample<fsnav_msg_Observation> s;
  dds::assign(s->episode_id, episode);
  s->step = step;
  return s;
}

dds::Sample<fsnav_msg_PerceptionFrame> frame(const std::string& episode, long step) {
  dds::Sample<fsnav_msg_PerceptionFrame> s;
  dds::assign(s->episode_id, episode);
  s->step = step;
  return s;
}

dds::Sample<fsnav_msg_Action> action(const std::string& episode, long step) {
  dds::Sample<fsnav_msg_Action> s;
  dds::assign(s->episode_id, episode);
  s->step = step;
  return s;
}

// Runs the ready step as BaseNode does: takes it and records its answer.
long run_next(StepPairing& steps, const std::string& episode) {
  auto ready = steps.next_ready();
  if (!ready) return -1;
  EXPECT_EQ(ready->observation->step, ready->frame->step);
  const long step = ready->observation->step;
  steps.answered(action(episode, step));
  return step;
}

TEST(StepPairing, NothingIsHeldBeforeAnEpisode) {
  StepPairing steps;
  EXPECT_EQ(steps.add_observation(observation("ep", 0)), nullptr);
  steps.add_frame(frame("ep", 0));
  EXPECT_EQ(steps.held_observations(), 0u);
  EXPECT_EQ(steps.held_frames(), 0u);
  EXPECT_FALSE(steps.next_ready());
}

TEST(StepPairing, AStepRunsWhenBothHalvesAreIn) {
  StepPairing steps;
  steps.start("ep");
  steps.add_observation(observation("ep", 0));
  EXPECT_FALSE(steps.next_ready());
  EXPECT_EQ(steps.held_observations(), 1u);
  steps.add_frame(frame("ep", 0));
  EXPECT_EQ(run_next(steps, "ep"), 0);
  EXPECT_EQ(steps.held_observations(), 0u);
  EXPECT_EQ(steps.held_frames(), 0u);
}

TEST(StepPairing, AFrameMayComeFirst) {
  StepPairing steps;
  steps.start("ep");
  steps.add_frame(frame("ep", 0));
  EXPECT_FALSE(steps.next_ready());
  steps.add_observation(observation("ep", 0));
  EXPECT_EQ(run_next(steps, "ep"), 0);
}

TEST(StepPairing, OtherEpisodesAreDropped) {
  StepPairing steps;
  steps.start("ep");
  steps.add_observation(observation("other", 0));
  steps.add_frame(frame("other", 0));
  EXPECT_EQ(steps.held_observations(), 0u);
  EXPECT_EQ(steps.held_frames(), 0u);
}

TEST(StepPairing, StepsRunInOrderAndWaitForTheEarliest) {
  StepPairing steps;
  steps.start("ep");
  steps.add_observation(observation("ep", 1));
  steps.add_observation(observation("ep", 0));
  steps.add_frame(frame("ep", 1));
  // Step 1 is complete, but step 0 is earlier and its frame is missing.
  EXPECT_FALSE(steps.next_ready());
  steps.add_frame(frame("ep", 0));
  EXPECT_EQ(run_next(steps, "ep"), 0);
  EXPECT_EQ(run_next(steps, "ep"), 1);
  EXPECT_FALSE(steps.next_ready());
}

TEST(StepPairing, FramesBeforeTheEarliestObservationAreDropped) {
  StepPairing steps;
  steps.start("ep");
  steps.add_frame(frame("ep", 2));
  steps.add_frame(frame("ep", 3));
  steps.add_frame(frame("ep", 5));
  steps.add_observation(observation("ep", 4));
  EXPECT_FALSE(steps.next_ready());
  EXPECT_EQ(steps.held_frames(), 1u);  // step 5's, which a later observation may use
}

TEST(StepPairing, TheStepAnsweredLastIsAnsweredAgainNotRunAgain) {
  StepPairing steps;
  steps.start("ep");
  steps.add_observation(observation("ep", 0));
  steps.add_frame(frame("ep", 0));
  ASSERT_EQ(run_next(steps, "ep"), 0);
  const fsnav_msg_Action* again = steps.add_observation(observation("ep", 0));
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->step, 0);
  EXPECT_EQ(std::string(again->episode_id), "ep");
  steps.add_frame(frame("ep", 0));
  EXPECT_EQ(steps.held_observations(), 0u);
  EXPECT_EQ(steps.held_frames(), 0u);
  EXPECT_TRUE(steps.is_answered(0));
  EXPECT_FALSE(steps.is_answered(1));
}

TEST(StepPairing, AnOlderAnsweredStepIsDroppedUnanswered) {
  StepPairing steps;
  steps.start("ep");
  for (long k = 0; k < 2; ++k) {
    steps.add_observation(observation("ep", k));
    steps.add_frame(frame("ep", k));
    ASSERT_EQ(run_next(steps, "ep"), k);
  }
  EXPECT_EQ(steps.add_observation(observation("ep", 0)), nullptr);
  EXPECT_EQ(steps.held_observations(), 0u);
}

TEST(StepPairing, ANewEpisodeForgetsTheOldOne) {
  StepPairing steps;
  steps.start("ep");
  steps.add_observation(observation("ep", 0));
  steps.add_frame(frame("ep", 0));
  ASSERT_EQ(run_next(steps, "ep"), 0);
  steps.add_observation(observation("ep", 1));
  steps.start("next");
  EXPECT_EQ(steps.held_observations(), 0u);
  EXPECT_FALSE(steps.is_answered(0));
  // The same step number of the new episode runs.
  steps.add_observation(observation("next", 0));
  steps.add_frame(frame("next", 0));
  EXPECT_EQ(run_next(steps, "next"), 0);
}

}  // namespace
}  // namespace fsnav::reactive_base
