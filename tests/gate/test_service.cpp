// The verification_gate process answering over DDS with the proxy absent: it fails open.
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

constexpr int kDomain = 121;

TEST(GateService, AnswersFailOpenWhenTheProxyIsAbsent) {
  const fsnav::testing::TempDir dir("gate-service");
  const fs::path config = dir.path();
  // Port 1 on loopback: nothing listens, every call fails at once.
  std::ofstream(config / "verification_gate.yaml")
      << "proxy_address: 127.0.0.1:1\ncall_timeout_s: 2\ncap_per_episode: 5\nreject_min_confidence: 0.6\n"
         "prompt: 'Is it a {{category}}?'\n";
  ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/verification_gate";
  spec.args = {"--domain", std::to_string(kDomain), "--config-dir", config.string(), "--log-level", "warn"};
  Process gate(spec);

  dds::Participant participant(kDomain, "test_gate_service");
  dds::Requester<fsnav_msg_GateRequest, fsnav_msg_GateReply> requester(participant, topics::kGateRequest,
                                                                       topics::kGateReply, "reactive_base");
  const auto until = std::chrono::steady_clock::now() + 15s;
  while (!requester.replier_present() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(requester.replier_present()) << "the gate never appeared";

  dds::Sample<fsnav_msg_GateRequest> request;
  dds::assign(request->episode_id, "ep-1");
  request->step = 12;
  request->candidate_id = 77;
  dds::assign(request->detection.category, "sofa");
  const std::vector<uint8_t> crop{0xff, 0xd8, 0xff, 0xd9};
  dds::assign_sequence(request->crop_jpeg, crop);
  auto reply = requester.call(*request, 10s);
  ASSERT_TRUE(reply) << dds::to_string(reply.error());
  EXPECT_EQ((*reply)->verdict, fsnav_msg_GATE_ACCEPT_FAIL_OPEN);
  EXPECT_EQ((*reply)->candidate_id, 77u);
  EXPECT_STREQ((*reply)->episode_id, "ep-1");
  EXPECT_NE(std::string((*reply)->reason).find("outage"), std::string::npos) << (*reply)->reason;

  EXPECT_EQ(gate.stop(), 0);
}

}  // namespace
