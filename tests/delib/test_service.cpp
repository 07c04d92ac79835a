// The deliberator process over DDS with neither memory nor proxy present: a trigger still
// gets a command, COMMAND_NONE with the cause, so the base falls back at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "support/temp_dir.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using namespace fsnav;

namespace {

constexpr int kDomain = 122;

TEST(DeliberatorService, AnswersWithTheFallbackCauseWhenMemoryAndProxyAreAbsent) {
  const fsnav::testing::TempDir dir("delib-service");
  const fs::path config = dir.path();
  const std::string source = FSNAV_SOURCE_DIR;
  std::ofstream(config / "deliberator.yaml")
      << "proxy_address: 127.0.0.1:1\nskills_dir: " << source << "/skills\nknowledge_graph: " << source
      << "/config/knowledge_graph.yaml\nreload_check_s: 1\ncall_timeout_s: 2\nmemory_timeout_s: 0.2\n"
         "retrigger_min_steps: 15\n"
         "recovery: {same_stall_steps: 60, same_stall_radius_m: 1.0, forward_steps: 4, turn_deg: 30, "
         "disable_radius_m: 1.0}\n"
         "frontier: {max_candidates: 4, validity_steps: 80, one_shot_max_images: 4, retrieve_items: 8, "
         "objects_per_candidate: 5, text_commit_needs_view: true}\n"
         "rescan: {per_floor: 2, montage_tiles: 8, validity_steps: 100}\n";
  ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/deliberator";
  spec.args = {"--domain", std::to_string(kDomain), "--config-dir", config.string(), "--log-level", "warn"};
  Process deliberator(spec);

  dds::Participant participant(kDomain, "test_delib_service");
  dds::Requester<fsnav_msg_Trigger, fsnav_msg_Command> requester(participant, topics::kTrigger, topics::kCommand,
                                                                 "reactive_base");
  const auto until = std::chrono::steady_clock::now() + 15s;
  while (!requester.replier_present() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(requester.replier_present()) << "the deliberator never appeared";

  // Floor stall with two floors known from the base: the memory is optional there, so the
  // loop reaches the (absent) proxy.
  dds::Sample<fsnav_msg_Trigger> floor_stall;
  dds::assign(floor_stall->episode_id, "ep-1");
  floor_stall->step = 100;
  floor_stall->kind = fsnav_msg_TRIGGER_FLOOR_STALL;
  const std::vector<fsnav_msg_FloorInfo> floors{{0, 40.0f, 0, true, false}, {1, 10.0f, 3, false, true}};
  dds::assign_sequence(floor_stall->floors, floors);
  auto command = requester.call(*floor_stall, 10s);
  ASSERT_TRUE(command) << dds::to_string(command.error());
  EXPECT_EQ((*command)->kind, fsnav_msg_COMMAND_NONE);
  EXPECT_EQ((*command)->fallback, fsnav_msg_FALLBACK_OUTAGE) << (*command)->rationale;
  EXPECT_EQ((*command)->step, 100);

  // A distant frontier needs the memory first: without it the cause is the empty memory.
  dds::Sample<fsnav_msg_Trigger> frontier;
  dds::assign(frontier->episode_id, "ep-1");
  frontier->step = 120;
  frontier->kind = fsnav_msg_TRIGGER_DISTANT_FRONTIER;
  const fsnav_msg_FrontierInfo f{1, 5.0, 0.0, 0.4f, 5.0f, 0};
  dds::assign_sequence(frontier->frontiers, &f, 1);
  command = requester.call(*frontier, 10s);
  ASSERT_TRUE(command) << dds::to_string(command.error());
  EXPECT_EQ((*command)->fallback, fsnav_msg_FALLBACK_EMPTY_MEMORY) << (*command)->rationale;
  EXPECT_EQ((*command)->calls, 0u);

  EXPECT_EQ(deliberator.stop(), 0);
}

}  // namespace
