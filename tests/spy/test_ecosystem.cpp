// fsnav's recordings and live bridge as the robotics ecosystem's own libraries see them (label
// `ecosystem`; DDS domains 54 and 55). npm installs them into cache/npm (scripts/setup npm):
// @mcap/core reads a recording made by the real fsnav-spy with every CRC checked, Foxglove's
// OMG IDL parser and CDR decoder decode its clock, step traces, results and an observation from
// the schemas in the file, equal to what was published; Foxglove's WebSocket protocol client
// subscribes to fsnav/sim/clock through fsnav-spy bridge and decodes it. Skipped, saying why,
// only when npm cannot install those packages.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/loopback_port.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/common/wait.hpp"
#include "common/msg_visit.hpp"
#include "support/config_copy.hpp"
#include "support/npm_tools.hpp"
#include "support/temp_dir.hpp"
#include "fsnav/spy/sample_json.hpp"

namespace {

using fsnav::testing::read_text;

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = FSNAV_SOURCE_DIR;
const fs::path kNpmPrefix = fsnav::testing::npm_prefix();
const fs::path kScripts = kSource / "tests" / "spy" / "ecosystem";

class Ecosystem : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new std::string(fsnav::testing::npm_tools_problem(
        {"@mcap/core", "@mcap/support", "@foxglove/omgidl-parser", "@foxglove/omgidl-serialization", "@foxglove/ws-protocol"}));
  }
  static void TearDownTestSuite() { delete problem_; }
  void SetUp() override {
    if (!problem_->empty()) GTEST_SKIP() << "npm could not install the ecosystem's readers: " << *problem_;
  }
  static std::string* problem_;
};
std::string* Ecosystem::problem_ = nullptr;

fsnav::Process start(const std::string& program, const std::vector<std::string>& args, const std::string& log) {
  fsnav::ProcessSpec spec;
  spec.program = program;
  spec.args = args;
  spec.stdout_file = spec.stderr_file = log;
  return fsnav::Process(spec);
}

fsnav::Process spy(const std::vector<std::string>& args, const std::string& log) {
  return start(std::string(FSNAV_BIN_DIR) + "/fsnav-spy", args, log);
}

template <class T>
void expect_acked(const fsnav::dds::Writer<T>& writer) {
  EXPECT_EQ(dds_wait_for_acks(writer.handle(), DDS_SECS(20)), DDS_RETCODE_OK) << writer.topic_name();
}

// Writes `sample` and waits until the recorder has it: a Sensor topic's writer keeps only its
// newest samples, so one written before the last was acknowledged could be replaced.
template <class T>
void publish(fsnav::dds::Writer<T>& writer, const fsnav::dds::Sample<T>& sample, json& expected) {
  writer.write(sample);
  expect_acked(writer);
  expected[writer.topic_name()].push_back(fsnav::spy::to_full_json(*sample));
}

// Publishes `n` filled samples of T (steps 100, 101, ...).
template <class T>
void publish_filled(fsnav::dds::Writer<T>& writer, int n, json& expected) {
  for (int i = 0; i < n; ++i) {
    fsnav::dds::Sample<T> sample;
    fsnav_test::fill(*sample);
    sample->step = 100 + i;
    publish(writer, sample, expected);
  }
}

TEST_F(Ecosystem, McapRecordingIsReadAndDecodedByTheMcapAndFoxgloveLibraries) {
  constexpr int kDomain = 54;
  fsnav::dds::Participant source(kDomain, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_Clock> clocks(source, fsnav::topics::kClock);
  fsnav::dds::Writer<fsnav_msg_StepTrace> steps(source, fsnav::topics::kStepTrace);
  fsnav::dds::Writer<fsnav_msg_EpisodeResult> results(source, fsnav::topics::kEpisodeResult);
  fsnav::dds::Writer<fsnav_msg_Observation> observations(source, fsnav::topics::kObservation);

  const fsnav::testing::TempDir tmp;
  const std::string recording = tmp.file("run.mcap");
  fsnav::Process recorder = spy({"--domain", std::to_string(kDomain), "record", "--out", recording, "--topic",
                                 "fsnav/sim/clock", "--topic", "fsnav/trace/step", "--topic", "fsnav/episode/result",
                                 "--topic", "fsnav/sensors/observation"},
                                tmp.file("record.log"));
  ASSERT_TRUE(clocks.wait_for_readers(1, 20000ms));
  ASSERT_TRUE(steps.wait_for_readers(1, 20000ms));
  ASSERT_TRUE(results.wait_for_readers(1, 20000ms));
  ASSERT_TRUE(observations.wait_for_readers(1, 20000ms));

  json expected = json::object();
  for (double t : {1.5, 2.5, 3.5}) {
    fsnav::dds::Sample<fsnav_msg_Clock> clock;
    clock->sim_time_s = t;
    clock->real_time = false;
    publish(clocks, clock, expected);
  }
  publish_filled(steps, 3, expected);
  publish_filled(results, 1, expected);
  fsnav::dds::Sample<fsnav_msg_Observation> observation;
  fsnav_test::fill(*observation);
  std::vector<uint8_t> rgb(200000);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>(i * 31);
  fsnav::dds::assign_sequence(observation->rgb, rgb);
  publish(observations, observation, expected);
  ASSERT_EQ(recorder.stop(), 0) << read_text(tmp.file("record.log"));

  std::ofstream(tmp.file("expected.json")) << expected.dump();
  const std::string log = tmp.file("check_mcap.log");
  fsnav::Process check = start(fsnav::testing::find_program("node"),
                               {(kScripts / "check_mcap.mjs").string(), kNpmPrefix.string(), recording, tmp.file("expected.json")},
                               log);
  EXPECT_EQ(check.wait(60000ms).value_or(-1), 0) << read_text(log);
  std::cout << read_text(log);
}

TEST_F(Ecosystem, BridgeClockIsDecodedByTheFoxgloveWebSocketClient) {
  constexpr int kDomain = 55;
  fsnav::dds::Participant source(kDomain, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_Clock> clocks(source, fsnav::topics::kClock);
  const fsnav::testing::TempDir tmp;
  const int port = fsnav::free_loopback_port();
  const std::string bridge_log = tmp.file("bridge.log");
  fsnav::Process bridge = spy({"--domain", std::to_string(kDomain), "bridge", "--port", std::to_string(port)}, bridge_log);
  ASSERT_TRUE(fsnav::wait_until([&] { return read_text(bridge_log).find("ws://") != std::string::npos; }, 20000ms))
      << read_text(bridge_log);

  const std::string log = tmp.file("check_bridge.log");
  fsnav::Process client = start(fsnav::testing::find_program("node"),
                                {"--experimental-websocket", (kScripts / "check_bridge.mjs").string(), kNpmPrefix.string(),
                                 "ws://127.0.0.1:" + std::to_string(port), "fsnav/sim/clock"},
                                log);
  // The client exits once it decoded a clock; until then the clock ticks as the sim's would.
  fsnav::dds::Sample<fsnav_msg_Clock> clock;
  clock->sim_time_s = 42.25;
  clock->real_time = true;
  std::optional<int> status;
  for (int tick = 0; tick < 800 && !status; ++tick) {
    clocks.write(clock);
    status = client.wait(50ms);
  }
  EXPECT_EQ(status.value_or(-1), 0) << read_text(log) << read_text(bridge_log);
  EXPECT_NE(read_text(log).find("\"sim_time_s\":42.25"), std::string::npos) << read_text(log);
  EXPECT_EQ(bridge.stop(), 0);
}

}  // namespace
