// The verification gate on scripted model replies: accept, reject, doubtful rejections,
// fail-open on every failure, its own cap, malformed requests.
#include <gtest/gtest.h>

#include "delib/slow_fakes.hpp"
#include "fsnav/verification_gate/verification_gate.hpp"

using namespace fsnav;
using fsnav::testing::json_reply;
using fsnav::testing::prose_reply;
using fsnav::testing::refusal;
using fsnav::testing::ScriptedModel;

namespace {

verification_gate::GateSettings settings(int cap = 10) {
  verification_gate::GateSettings s;
  s.cap_per_episode = cap;
  s.reject_min_confidence = 0.6;
  s.prompt = "Is the object a {{category}}?";
  return s;
}

dds::Sample<fsnav_msg_GateRequest> request(const char* category = "tv_monitor") {
  dds::Sample<fsnav_msg_GateRequest> r;
  dds::assign(r->episode_id, "ep-9");
  r->step = 33;
  r->candidate_id = 4;
  dds::assign(r->detection.category, category);
  r->detection.score = 0.7f;
  const std::vector<uint8_t> crop{0xff, 0xd8, 0xff, 0xd9};
  dds::assign_sequence(r->crop_jpeg, crop);
  r->x = 2.5;
  r->y = -1.0;
  r->floor = 1;
  return r;
}

class Gate : public ::testing::Test {
 protected:
  void SetUp() override { gate_.start_episode({"ep-9", "run/full/ep-9"}); }
  ScriptedModel model_;
  verification_gate::VerificationGate gate_{settings(), model_};
};

TEST_F(Gate, AcceptsAConfirmedTargetAndAsksWithCropAndPosition) {
  model_.replies.push_back(json_reply(R"({"is_target":true,"confidence":0.9})"));
  EXPECT_EQ(gate_.decide(*request()).verdict, fsnav_msg_GATE_ACCEPT);
  const auto& r = model_.requests.at(0);
  EXPECT_EQ(r.purpose(), vlm::PURPOSE_GATE);
  EXPECT_EQ(r.task(), vlm::TASK_VERIFY);
  EXPECT_EQ(r.run_id(), "run/full/ep-9");
  EXPECT_TRUE(r.parts(0).has_image());
  EXPECT_EQ(r.parts(1).text(), "Is the object a tv monitor?");
  EXPECT_EQ(r.context().goal_category(), "tv_monitor");
  ASSERT_EQ(r.context().candidates_size(), 1);
  EXPECT_DOUBLE_EQ(r.context().candidates(0).x(), 2.5);
  EXPECT_EQ(r.context().candidates(0).floor(), 1);
  EXPECT_EQ(gate_.counters().accepts, 1u);
}

TEST_F(Gate, RejectsAConfidentNo) {
  model_.replies.push_back(json_reply(R"({"is_target":false,"confidence":0.85})"));
  const auto d = gate_.decide(*request());
  EXPECT_EQ(d.verdict, fsnav_msg_GATE_REJECT);
  EXPECT_NE(d.reason.find("not a tv monitor"), std::string::npos);
  EXPECT_EQ(gate_.counters().rejects, 1u);
  EXPECT_DOUBLE_EQ(gate_.counters().veto_rate(), 1.0);
}

TEST_F(Gate, ADoubtfulNoDoesNotVeto) {
  model_.replies.push_back(json_reply(R"({"is_target":false,"confidence":0.55})"));
  EXPECT_EQ(gate_.decide(*request()).verdict, fsnav_msg_GATE_ACCEPT);
}

TEST_F(Gate, FailsOpenOnRefusalOutageAndUnparsableReply) {
  model_.replies.push_back(refusal(vlm::REFUSAL_PURPOSE_CAP));
  model_.replies.push_back(refusal(vlm::REFUSAL_BACKEND_ERROR));
  model_.replies.push_back(prose_reply("Looks like a television to me."));
  model_.replies.push_back(json_reply(R"({"is_target":"yes"})"));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(gate_.decide(*request()).verdict, fsnav_msg_GATE_ACCEPT_FAIL_OPEN) << i;
  EXPECT_EQ(gate_.counters().fail_open, 4u);
  EXPECT_EQ(gate_.counters().calls, 3u);  // the capped call was never admitted
  EXPECT_DOUBLE_EQ(gate_.counters().veto_rate(), 0.0);
}

TEST_F(Gate, MalformedRequestsFailOpenWithoutACall) {
  auto no_crop = request();
  dds::assign_sequence(no_crop->crop_jpeg, std::vector<uint8_t>{});
  EXPECT_NE(gate_.decide(*no_crop).reason.find("no crop"), std::string::npos);
  EXPECT_NE(gate_.decide(*request("")).reason.find("no category"), std::string::npos);
  EXPECT_TRUE(model_.requests.empty());
  EXPECT_EQ(gate_.counters().bad_input, 2u);
}

TEST(GateCap, OwnCapFailsOpenAndResetsPerEpisode) {
  ScriptedModel model;
  verification_gate::VerificationGate gate(settings(2), model);
  gate.start_episode({"ep-9", "k1"});
  for (int i = 0; i < 3; ++i) model.replies.push_back(json_reply(R"({"is_target":false,"confidence":0.9})"));
  EXPECT_EQ(gate.decide(*request()).verdict, fsnav_msg_GATE_REJECT);
  EXPECT_EQ(gate.decide(*request()).verdict, fsnav_msg_GATE_REJECT);
  EXPECT_EQ(gate.decide(*request()).verdict, fsnav_msg_GATE_ACCEPT_FAIL_OPEN);
  EXPECT_EQ(gate.counters().over_cap, 1u);
  EXPECT_NEAR(gate.counters().veto_rate(), 2.0 / 3.0, 1e-9);
  gate.start_episode({"ep-9", "k2"});  // the same episode id under another run (arm)
  EXPECT_EQ(gate.counters().requests, 0u);
  EXPECT_EQ(gate.decide(*request()).verdict, fsnav_msg_GATE_REJECT);
}

TEST(GateRunKey, ARequestAheadOfItsSpecIsChargedToItsOwnEpisode) {
  ScriptedModel model;
  verification_gate::VerificationGate gate(settings(), model);
  gate.start_episode({"ep-8", "run/full/ep-8"});
  for (int i = 0; i < 2; ++i) model.replies.push_back(json_reply(R"({"is_target":true,"confidence":0.9})"));
  EXPECT_EQ(gate.decide(*request()).verdict, fsnav_msg_GATE_ACCEPT);  // ep-9's request, ep-9's spec not seen yet
  ASSERT_EQ(model.requests.size(), 1u);
  EXPECT_EQ(model.requests[0].run_id(), "ep-9") << "never the previous episode's run";
  EXPECT_EQ(gate.episode().episode_id, "ep-9");
  gate.follow({"ep-9", "run/full/ep-9"});  // the spec arrives
  EXPECT_EQ(gate.decide(*request()).verdict, fsnav_msg_GATE_ACCEPT);
  EXPECT_EQ(model.requests[1].run_id(), "run/full/ep-9");
  EXPECT_EQ(gate.counters().requests, 2u) << "the episode's counts are kept";
  gate.follow({"ep-9", "run/full/ep-9"});  // the same spec again (durability): nothing changes
  EXPECT_EQ(gate.counters().requests, 2u);
  gate.follow({"ep-9", "run2/full/ep-9"});  // the same episode in a later run starts afresh
  EXPECT_EQ(gate.counters().requests, 0u);
  EXPECT_EQ(gate.episode().run_key, "run2/full/ep-9");
}

TEST(GateConfig, ShippedFileLoadsAndBadValuesStop) {
  const std::string path = std::string(FSNAV_SOURCE_DIR) + "/config/verification_gate.yaml";
  const auto s = verification_gate::load_gate_settings(Config::load(path));
  EXPECT_EQ(s.cap_per_episode, 40);
  EXPECT_THROW(verification_gate::load_gate_settings(Config::parse("proxy_address: x\ncall_timeout_s: 1\ncap_per_episode: 5\n"
                                                      "reject_min_confidence: 1.5\nprompt: 'a {{category}}'",
                                                      "g.yaml")),
               ConfigError);
  EXPECT_THROW(verification_gate::load_gate_settings(Config::parse("proxy_address: x\ncall_timeout_s: 1\ncap_per_episode: 5\n"
                                                      "reject_min_confidence: 0.5\nprompt: 'no placeholder'",
                                                      "g.yaml")),
               ConfigError);
}

}  // namespace
