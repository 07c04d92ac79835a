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

TEST(SimFrameRequests, TheCurrentStepsImageIsSentOnRequestAndNothingElse) {
  TempDir dir("frames");
  const auto w = sim_bridge::testing::write_generated_building(dir, "frames", {"chair", "bed", "sofa", "plant", "toilet"});
  sim_bridge::testing::write_small_sim_config(dir, "on_request");

  Process sim(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/sim_bridge",
                          {"--domain", std::to_string(kDomain), "--config-dir", dir.str(), "--log-level", "warn"}});
  dds::Participant participant(kDomain, "frames-test");
  Client c(participant);
  ASSERT_TRUE(c.specs.wait_for_readers(1, 15s));
  ASSERT_TRUE(c.observations.wait_for_writers(1, 15s));
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (!c.images.replier_present() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(c.images.replier_present());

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
  EXPECT_EQ(sim.stop(), 0);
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
