// sim_bridge as a real process on its own DDS domain (45): an episode driven over DDS by a
// scripted action list, with the oracle, stale actions ignored, the result carrying the
// last action's counters, and a replay from the same seed that is bit-identical, also when
// a step is answered so late that the sim re-sends it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "sim_fixtures.hpp"

using namespace std::chrono_literals;
using namespace fsnav;
using fsnav::sim_bridge::testing::TempDir;

namespace {

constexpr int kDomain = 45;

struct Client {
  explicit Client(dds::Participant& p)
      : specs(p, topics::kEpisodeSpec),
        actions(p, topics::kAction),
        observations(p, topics::kObservation),
        frames(p, topics::kPerception),
        results(p, topics::kEpisodeResult),
        oracle(p, topics::kOracleQuery, topics::kOracleReply, "test-oracle") {}
  dds::Writer<fsnav_msg_EpisodeSpec> specs;
  dds::Writer<fsnav_msg_Action> actions;
  dds::Reader<fsnav_msg_Observation> observations;
  dds::Reader<fsnav_msg_PerceptionFrame> frames;
  dds::Reader<fsnav_msg_EpisodeResult> results;
  dds::Requester<fsnav_msg_OracleQuery, fsnav_msg_OracleReply> oracle;
};

// FNV-1a over the bytes that must replay identically.
uint64_t digest(uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

using sim_bridge::testing::wait_step;

// The detections' bytes (scores and boxes carry the perception noise).
uint64_t digest_detections(uint64_t h, const fsnav_msg_PerceptionFrame& f) {
  for (const auto& d : dds::items(f.detections)) {
    h = digest(h, &d.score, sizeof(d.score));
    h = digest(h, &d.box, sizeof(d.box));
  }
  return digest(h, &f.image_text_score, sizeof(f.image_text_score));
}

struct RunResult {
  uint64_t hash = 1469598103934665603ull;
  std::optional<dds::Sample<fsnav_msg_EpisodeResult>> result;
  std::string goal_floor_answer;
  bool foreign_oracle_ok = true;
};

RunResult drive(Client& c, const sim_bridge::testing::WrittenBuilding& w, const std::string& id,
                const std::vector<fsnav_msg_ActionKind>& script, const std::string& run_id = "run-1",
                std::optional<size_t> late_step = std::nullopt) {
  RunResult run;
  const episodes::Episode& e = w.episode;
  auto spec = sim_bridge::testing::scripted_spec(w, id, run_id);
  c.specs.write(spec);
  for (size_t k = 0; k < script.size(); ++k) {
    auto obs = wait_step(c.observations, id, static_cast<int>(k));
    if (!obs) {
      ADD_FAILURE() << "no observation for step " << k;
      return run;
    }
    auto frame = wait_step(c.frames, id, static_cast<int>(k));
    if (!frame) {
      ADD_FAILURE() << "no perception frame for step " << k;
      return run;
    }
    run.hash = digest_detections(run.hash, **frame);
    const auto& o = **obs;
    run.hash = digest(run.hash, &o.pose, sizeof(o.pose));
    run.hash = digest(run.hash, &o.collisions, sizeof(o.collisions));
    run.hash = digest(run.hash, o.depth_mm._buffer, o.depth_mm._length * sizeof(uint16_t));
    run.hash = digest(run.hash, o.rgb._buffer, o.rgb._length);
    if (k == 2) {
      dds::Sample<fsnav_msg_OracleQuery> q;
      dds::assign(q->episode_id, id);
      q->kind = fsnav_msg_ORACLE_GOAL_FLOOR;
      dds::assign(q->category, e.goal_category);
      auto reply = c.oracle.call(*q, 5000ms);
      if (reply) run.goal_floor_answer = (*reply)->answer_json;
      dds::assign(q->episode_id, "someone-else");
      auto foreign = c.oracle.call(*q, 5000ms);
      run.foreign_oracle_ok = !foreign || (*foreign)->ok;
      // A stale action (an old step) must be ignored, not applied.
      dds::Sample<fsnav_msg_Action> stale;
      dds::assign(stale->episode_id, id);
      stale->step = 0;
      stale->kind = fsnav_msg_ACTION_STOP;
      c.actions.write(stale);
    }
    // Past republish_s (0.5 s) twice: the sim re-sends the step, as when a deliberation runs long.
    if (late_step == k) std::this_thread::sleep_for(1200ms);
    dds::Sample<fsnav_msg_Action> a;
    dds::assign(a->episode_id, id);
    a->step = static_cast<int32_t>(k);
    a->kind = script[k];
    a->stop_reason = script[k] == fsnav_msg_ACTION_STOP ? fsnav_msg_STOP_NO_FRONTIER : fsnav_msg_STOP_NONE;
    a->counters.calls = static_cast<uint32_t>(k);
    a->counters.think_s = 0.5 * k;
    c.actions.write(a);
  }
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (!run.result && std::chrono::steady_clock::now() < until) {
    c.results.wait(50ms);
    for (auto& r : c.results.take_all())
      if (id == r.data->episode_id && run_id == r.data->run_id) run.result = std::move(r.data);
  }
  return run;
}

TEST(SimService, ScriptedEpisodeOverDdsReplaysBitIdentically) {
  TempDir dir("service");
  const auto w =
      sim_bridge::testing::write_generated_building(dir, "svc", {"chair", "bed", "sofa", "plant", "toilet", "tv_monitor"});
  sim_bridge::testing::write_small_sim_config(dir, "every_step");  // a small camera so the test stays fast

  Process sim_process(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/sim_bridge",
                                  {"--domain", std::to_string(kDomain), "--config-dir", dir.str(), "--log-level", "warn"}});
  dds::Participant participant(kDomain, "sim-test");
  Client client(participant);
  ASSERT_TRUE(client.specs.wait_for_readers(1, 15s));
  ASSERT_TRUE(client.actions.wait_for_readers(1, 15s));
  ASSERT_TRUE(client.observations.wait_for_writers(1, 15s));
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (!client.oracle.replier_present() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);

  std::vector<fsnav_msg_ActionKind> script;
  for (int i = 0; i < 6; ++i) script.push_back(fsnav_msg_ACTION_MOVE_FORWARD);
  for (auto k : {fsnav_msg_ACTION_TURN_LEFT, fsnav_msg_ACTION_LOOK_DOWN, fsnav_msg_ACTION_MOVE_FORWARD,
                 fsnav_msg_ACTION_TURN_RIGHT, fsnav_msg_ACTION_MOVE_FORWARD, fsnav_msg_ACTION_LOOK_UP})
    script.push_back(k);
  script.push_back(fsnav_msg_ACTION_STOP);

  const RunResult first = drive(client, w, "svc:first", script);
  ASSERT_TRUE(first.result);
  const auto& r = **first.result;
  EXPECT_EQ(r.steps, static_cast<int>(script.size()));
  EXPECT_EQ(std::string(r.run_id), "run-1");
  EXPECT_EQ(std::string(r.arm), "scripted");
  EXPECT_EQ(r.counters.calls, script.size() - 1);  // copied from the last action
  EXPECT_NEAR(r.geodesic_m, w.episode.geodesic_m, 1e-3);
  EXPECT_NE(r.failure_class, fsnav_msg_FAILURE_NONE);  // a STOP for no frontier is never a success here
  const auto goal_floor = nlohmann::json::parse(first.goal_floor_answer);
  EXPECT_EQ(goal_floor["robot_floor"], 0);
  EXPECT_FALSE(first.foreign_oracle_ok);

  const RunResult second = drive(client, w, "svc:second", script);
  ASSERT_TRUE(second.result);
  EXPECT_EQ(first.hash, second.hash);
  EXPECT_EQ((**second.result).path_length_m, r.path_length_m);

  // A later run (another evaluation on the same stack) may replay an episode id: it runs again.
  const RunResult rerun = drive(client, w, "svc:first", script, "run-2");
  ASSERT_TRUE(rerun.result) << "the sim must not refuse an episode id of an earlier run";
  EXPECT_EQ(std::string((**rerun.result).run_id), "run-2");
  EXPECT_EQ(first.hash, rerun.hash);

  // A step answered late is re-sent as it was: the episode's random stream (perception noise)
  // must not depend on how often wall time ran out.
  const RunResult late = drive(client, w, "svc:late", script, "run-1", 3);
  ASSERT_TRUE(late.result);
  EXPECT_EQ(first.hash, late.hash) << "a re-sent step changed the episode";
  EXPECT_EQ(sim_process.stop(), 0);
}

}  // namespace
