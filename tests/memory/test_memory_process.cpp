// The memory_store process over DDS (own domains 81 and 82): episode spec, keyframe and observation
// writes, every reply kind through the request/reply pair, a malformed write that must not
// land, a query that overtook the writes of its step, and a clean stop on SIGTERM.
#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <limits>
#include <thread>

#include "support/shipped_config.hpp"
#include "support/temp_dir.hpp"
#include "dds_builders.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/process.hpp"

namespace {

using namespace std::chrono_literals;
using namespace fsnav;
using namespace fsnav::memory_store::fixtures;
using Requester = dds::Requester<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply>;

// One domain per test: CTest runs the tests of this file side by side under -j.
constexpr int kDomain = 81;
constexpr int kPatientDomain = 82;
const std::string kEpisode = "process-ep";

Process start_memory_store(int domain, const std::string& config_dir) {
  ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/memory_store";
  spec.args = {"--domain", std::to_string(domain), "--config-dir", config_dir, "--log-level", "warn"};
  return Process(spec);
}

// The shipped config with a query's wait for the writes of its step raised to 5 s, so a
// loaded machine cannot make the writes arrive after the wait is over.
std::string patient_config_dir() {
  static const fsnav::testing::TempDir dir("memory-patient-config");
  fsnav::testing::copy_shipped_config(dir.path());
  if (!fsnav::testing::replace_first(dir.file("memory_store.yaml"), "wait_for_writes_s: [0-9.]+",
                                     "wait_for_writes_s: 5.0")) {
    throw std::runtime_error("memory_store.yaml has no retrieval.wait_for_writes_s");
  }
  return dir.str();
}

template <class F>
bool eventually(F condition, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

class MemoryProcess : public ::testing::Test {
 protected:
  explicit MemoryProcess(int domain = kDomain,
                         const std::string& config_dir = std::string(FSNAV_SOURCE_DIR) + "/config")
      : store(start_memory_store(domain, config_dir)), participant(domain, "memory-test-client") {}

  std::optional<dds::Sample<fsnav_msg_MemoryReply>> ask(fsnav_msg_MemoryQueryKind kind, int floor, double x, double y,
                                                         uint32_t keyframe = 0) {
    auto query = query_sample(kEpisode, kind, floor, x, y, keyframe);
    auto reply = requester.call(*query, 10000ms);
    if (!reply) return std::nullopt;
    return std::move(*reply);
  }

  Process store;
  dds::Participant participant;
  dds::Writer<fsnav_msg_EpisodeSpec> episodes{participant, topics::kEpisodeSpec};
  dds::Writer<fsnav_msg_Keyframe> keyframes{participant, topics::kKeyframe};
  dds::Writer<fsnav_msg_SemanticObservation> observations{participant, topics::kMemoryObservation};
  Requester requester{participant, topics::kMemoryQuery, topics::kMemoryReply, "memory-test"};
};

TEST_F(MemoryProcess, AnswersEveryQueryKindOverDdsAndRejectsMalformedWrites) {
  ASSERT_TRUE(eventually([&] { return requester.replier_present(); }, 10000ms)) << "memory_store never appeared";
  ASSERT_TRUE(keyframes.wait_for_readers(1, 5000ms));
  ASSERT_TRUE(observations.wait_for_readers(1, 5000ms));
  episodes.write(episode_sample(kEpisode));

  // Two views from (0.5, 5.x) facing +x over a kitchen with a sink; then a NaN pose, then a good view.
  for (uint32_t id : {1u, 2u}) {
    keyframes.write(keyframe_sample(kEpisode, id, 0, 0.5, 5.0 + 0.1 * id, 0.0));
    auto o = observation_sample(kEpisode, id, 0, 2.0, 4.0, 6.0, 6.0, "kitchen");
    set_objects(*o, {{"sink", 4.0, 5.0, 0.9, 0.8f}});
    observations.write(o);
  }
  keyframes.write(keyframe_sample(kEpisode, 3, 0, std::numeric_limits<double>::quiet_NaN(), 5.0, 0.0));
  keyframes.write(keyframe_sample(kEpisode, 4, 0, 0.5, 4.5, 0.0));

  std::optional<dds::Sample<fsnav_msg_MemoryReply>> retrieved;
  ASSERT_TRUE(eventually(
      [&] {
        retrieved = ask(fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1);
        // Keyframes and observations travel on separate topics: wait until both have landed.
        return retrieved && (*retrieved)->status == fsnav_msg_STATUS_OK && (*retrieved)->instances._length == 1 &&
               (*retrieved)->keyframes._length >= 2;
      },
      10000ms));
  const auto& r = **retrieved;
  EXPECT_EQ(r.rung, fsnav_msg_RUNG_EXACT_FOOTPRINT);
  EXPECT_STREQ(r.room_estimate, "kitchen");
  ASSERT_GE(r.keyframes._length, 2u);
  EXPECT_EQ(r.keyframes._buffer[0].keyframe_id, 1u);
  EXPECT_STREQ(r.requester, "memory-test");

  // Keyframe 4 was written after the malformed 3 on the same writer: once 4 is there, 3 was handled.
  ASSERT_TRUE(eventually(
      [&] {
        auto v = ask(fsnav_msg_MEMORY_RECALL_VIEW, 0, 0, 0, 4);
        return v && (*v)->status == fsnav_msg_STATUS_OK;
      },
      10000ms));
  const auto rejected = ask(fsnav_msg_MEMORY_RECALL_VIEW, 0, 0, 0, 3);
  ASSERT_TRUE(rejected);
  EXPECT_EQ((*rejected)->status, fsnav_msg_STATUS_EMPTY);

  const auto view = ask(fsnav_msg_MEMORY_RECALL_VIEW, 0, 0, 0, 1);
  ASSERT_TRUE(view);
  EXPECT_EQ(std::vector<uint8_t>((*view)->jpeg._buffer, (*view)->jpeg._buffer + (*view)->jpeg._length), thumbnail());

  const auto montage = ask(fsnav_msg_MEMORY_MONTAGE, 0, 0, 0);
  ASSERT_TRUE(montage);
  EXPECT_EQ((*montage)->status, fsnav_msg_STATUS_OK);
  EXPECT_EQ((*montage)->keyframes._length, 3u);

  const auto unseen = ask(fsnav_msg_MEMORY_RETRIEVE, 3, 4.1, 5.1);
  ASSERT_TRUE(unseen);
  EXPECT_EQ((*unseen)->status, fsnav_msg_STATUS_EMPTY);
  EXPECT_EQ((*unseen)->rung, fsnav_msg_RUNG_EMPTY);

  // A new episode empties the memory.
  episodes.write(episode_sample("process-ep-2"));
  ASSERT_TRUE(eventually(
      [&] {
        auto q = query_sample("process-ep-2", fsnav_msg_MEMORY_FLOOR_SUMMARY, -1);
        auto s = requester.call(*q, 3000ms);
        return s && (*s)->status == fsnav_msg_STATUS_EMPTY;
      },
      10000ms));

  EXPECT_EQ(store.stop(5000ms), 0) << "memory_store exits cleanly on SIGTERM";
}

class PatientMemoryProcess : public MemoryProcess {
 protected:
  PatientMemoryProcess() : MemoryProcess(kPatientDomain, patient_config_dir()) {}
};

// The base writes a step's keyframe and observation before its trigger, but the deliberator's
// query travels on another topic and may overtake them: it is answered once they have landed.
TEST_F(PatientMemoryProcess, AQuerySentBeforeTheWritesOfItsStepIsAnsweredWithThem) {
  ASSERT_TRUE(eventually([&] { return requester.replier_present(); }, 10000ms)) << "memory_store never appeared";
  ASSERT_TRUE(keyframes.wait_for_readers(1, 5000ms));
  ASSERT_TRUE(observations.wait_for_readers(1, 5000ms));
  episodes.write(episode_sample(kEpisode));

  auto query = query_sample(kEpisode, fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1);
  query->step = 1;
  auto pending = std::async(std::launch::async, [&] { return requester.call(*query, 10000ms); });
  std::this_thread::sleep_for(300ms);
  keyframes.write(keyframe_sample(kEpisode, 1, 0, 0.5, 5.1, 0.0));
  observations.write(observation_sample(kEpisode, 1, 0, 2.0, 4.0, 6.0, 6.0, "kitchen"));

  auto reply = pending.get();
  ASSERT_TRUE(reply) << "no answer";
  EXPECT_EQ((*reply)->status, fsnav_msg_STATUS_OK) << (*reply)->message;
  EXPECT_STREQ((*reply)->room_estimate, "kitchen");
  ASSERT_EQ((*reply)->keyframes._length, 1u);
  EXPECT_EQ((*reply)->keyframes._buffer[0].keyframe_id, 1u);
}

}  // namespace
