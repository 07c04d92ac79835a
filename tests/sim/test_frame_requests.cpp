// sim_bridge as a real process on its own DDS domain (47) with `rgb_delivery: on_request`: the
// observations leave the colour image out (IMAGE_ON_REQUEST), and a FrameRequest for the current
// step gets it, the same bytes every time it is asked, as every_step would have sent them.
// A request for another step or another episode gets an empty image and why. And the setting is
// validated at start.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/service.hpp"
#include "sim_fixtures.hpp"

using namespace std::chrono_literals;
using namespace fsnav;
using fsnav::sim_bridge::testing::TempDir;

namespace {

constexpr int kDomain = 47;

std::string sim_yaml(const std::string& delivery) { return sim_bridge::testing::small_sim_config(delivery, "/tmp"); }

struct Client {
  explicit Client(dds::Participant& p)
      : specs(p, topics::kEpisodeSpec),
        actions(p, topics::kAction),
        observations(p, topics::kObservation),
        images(p, topics::kFrameRequest, topics::kFrameReply, "test-base") {}
  dds::Writer<fsnav_msg_EpisodeSpec> specs;
  dds::Writer<fsnav_msg_Action> actions;
  dds::Reader<fsnav_msg_Observation> observations;
  dds::Requester<fsnav_msg_FrameRequest, fsnav_msg_FrameReply> images;

  std::optional<dds::Sample<fsnav_msg_Observation>> observation(const std::string& id, int step) {
    return sim_bridge::testing::wait_step(observations, id, step);
  }

  dds::Sample<fsnav_msg_FrameReply> image(const std::string& id, int step) {
    dds::Sample<fsnav_msg_FrameRequest> request;
    dds::assign(request->episode_id, id);
    request->step = step;
    auto reply = images.call(*request, 10000ms);
    EXPECT_TRUE(reply) << dds::to_string(reply.error());
    return reply ? std::move(*reply) : dds::Sample<fsnav_msg_FrameReply>();
  }

  void act(const std::string& id, int step, fsnav_msg_ActionKind kind) {
    dds::Sample<fsnav_msg_Action> a;
    dds::assign(a->episode_id, id);
    a->step = step;
    a->kind = kind;
    actions.write(a);
  }
};

std::vector<uint8_t> bytes_of(const fsnav_msg_FrameReply& r) { return {r.rgb._buffer, r.rgb._buffer + r.rgb._length}; }
std::vector<uint8_t> bytes_of(const fsnav_msg_Observation& o) { return {o.rgb._buffer, o.rgb._buffer + o.rgb._length}; }

// The sim as a process with `rgb_delivery` and a client that has matched all it serves.
struct RunningSim {
  RunningSim(const TempDir& dir, const std::string& rgb_delivery)
      : sim(start(dir, rgb_delivery)), participant(kDomain, "frames-test"), client(participant) {}
  static Process start(const TempDir& dir, const std::string& rgb_delivery) {
    sim_bridge::testing::write_small_sim_config(dir, rgb_delivery);
    return Process(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/sim_bridge",
                               {"--domain", std::to_string(kDomain), "--config-dir", dir.str(), "--log-level", "warn"}});
  }
  bool ready() {
    if (!client.specs.wait_for_readers(1, 15s) || !client.observations.wait_for_writers(1, 15s)) return false;
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (!client.images.replier_present() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
    return client.images.replier_present();
  }
  Process sim;
  dds::Participant participant;
  Client client;
};

TEST(SimFrameRequests, TheCurrentStepsImageIsSentOnRequestAndNothingElse) {
  TempDir dir("frames");
  const auto w = sim_bridge::testing::write_generated_building(dir, "frames", {"chair", "bed", "sofa", "plant", "toilet"});
  RunningSim running(dir, "on_request");
  ASSERT_TRUE(running.ready());
  Client& c = running.client;

  const std::string id = "frames:0";
  auto spec = sim_bridge::testing::scripted_spec(w, id, "run-1");
  c.specs.write(spec);

  auto first = c.observation(id, 0);
  ASSERT_TRUE(first);
  EXPECT_EQ((**first).rgb_encoding, fsnav_msg_IMAGE_ON_REQUEST);
  EXPECT_EQ((**first).rgb._length, 0u) << "the observation leaves the image out";
  EXPECT_EQ((**first).depth_mm._length, 160u * 120u) << "and carries the depth as ever";

  const auto step0 = c.image(id, 0);
  EXPECT_STREQ(step0->error, "");
  EXPECT_EQ(step0->rgb_encoding, fsnav_msg_IMAGE_JPEG);
  auto decoded = decode_image(bytes_of(*step0));
  ASSERT_TRUE(decoded) << decoded.error();
  EXPECT_EQ(decoded->width, 160);
  EXPECT_EQ(decoded->height, 120);
  EXPECT_EQ(bytes_of(*c.image(id, 0)), bytes_of(*step0)) << "asked again: the same frame, the same bytes";

  const auto ahead = c.image(id, 1);
  EXPECT_EQ(ahead->rgb._length, 0u);
  EXPECT_NE(std::string(ahead->error).find("step 1 is not current"), std::string::npos) << ahead->error;
  const auto other = c.image("someone-else", 0);
  EXPECT_EQ(other->rgb._length, 0u);
  EXPECT_NE(std::string(other->error).find("is not current"), std::string::npos) << other->error;

  c.act(id, 0, fsnav_msg_ACTION_TURN_LEFT);
  ASSERT_TRUE(c.observation(id, 1));
  const auto step1 = c.image(id, 1);
  EXPECT_STREQ(step1->error, "");
  EXPECT_NE(bytes_of(*step1), bytes_of(*step0)) << "turned: another view";
  const auto past = c.image(id, 0);
  EXPECT_EQ(past->rgb._length, 0u) << "a step gone by is not kept";
  EXPECT_EQ(running.sim.stop(), 0);
}

// The sim shades a step's colour only when its image is asked for (ColourPass::Deferred): the
// bytes sent are those every_step puts in the observation, for steps after ones never asked.
TEST(SimFrameRequests, AnImageOnRequestIsTheImageEveryStepSends) {
  TempDir dir("frames-same");
  const auto w = sim_bridge::testing::write_generated_building(dir, "frames", {"chair", "bed", "sofa", "plant", "toilet"});
  const fsnav_msg_ActionKind script[] = {fsnav_msg_ACTION_TURN_LEFT, fsnav_msg_ACTION_MOVE_FORWARD, fsnav_msg_ACTION_LOOK_DOWN,
                                         fsnav_msg_ACTION_TURN_RIGHT, fsnav_msg_ACTION_MOVE_FORWARD};
  const std::string id = "frames:same";
  std::vector<std::vector<uint8_t>> every_step;
  {
    RunningSim running(dir, "every_step");
    ASSERT_TRUE(running.ready());
    running.client.specs.write(sim_bridge::testing::scripted_spec(w, id, "run-every"));
    for (int step = 0; step <= 5; ++step) {
      auto o = running.client.observation(id, step);
      ASSERT_TRUE(o) << "step " << step;
      ASSERT_EQ((**o).rgb_encoding, fsnav_msg_IMAGE_JPEG);
      every_step.push_back(bytes_of(**o));
      if (step < 5) running.client.act(id, step, script[step]);
    }
    EXPECT_EQ(running.sim.stop(), 0);
  }
  RunningSim running(dir, "on_request");
  ASSERT_TRUE(running.ready());
  running.client.specs.write(sim_bridge::testing::scripted_spec(w, id, "run-asked"));
  for (int step = 0; step <= 5; ++step) {
    ASSERT_TRUE(running.client.observation(id, step)) << "step " << step;
    if (step != 1 && step != 3) {  // 1 and 3 are never asked for
      const auto reply = running.client.image(id, step);
      EXPECT_STREQ(reply->error, "");
      EXPECT_EQ(bytes_of(*reply), every_step[static_cast<size_t>(step)]) << "step " << step;
    }
    if (step < 5) running.client.act(id, step, script[step]);
  }
  EXPECT_EQ(running.sim.stop(), 0);
}

TEST(SimFrameRequests, TheDeliveryIsValidatedAtStart) {
  const Config bad = Config::parse(sim_yaml("sometimes"), "sim_bridge.yaml");
  try {
    sim_bridge::load_sim_settings(bad);
    FAIL() << "accepted rgb_delivery: sometimes";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rgb_delivery"), std::string::npos) << what;
    EXPECT_NE(what.find("sometimes"), std::string::npos) << what;
    EXPECT_NE(what.find("on_request"), std::string::npos) << what;
  }
  EXPECT_TRUE(sim_bridge::load_sim_settings(Config::parse(sim_yaml("on_request"), "s.yaml")).rgb_on_request);
  EXPECT_FALSE(sim_bridge::load_sim_settings(Config::parse(sim_yaml("every_step"), "s.yaml")).rgb_on_request);
}

}  // namespace
