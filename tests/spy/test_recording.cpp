// fsnav-spy record / replay / info: every IDL type survives the JSON writer and reader field
// by field; each kind of malformed input is named (line and field path) and skipped; the
// real binaries record samples on one domain and replay them, equal, on another (as JSON
// lines on domains 37 -> 38, as MCAP on 51 -> 52).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/common/wait.hpp"
#include "support/config_copy.hpp"
#include "support/temp_dir.hpp"
#include "common/msg_visit.hpp"
#include "fsnav/spy/recorder.hpp"
#include "fsnav/spy/sample_json.hpp"
#include "fsnav/spy/sample_reader.hpp"

namespace {

using fsnav::testing::read_text;

using namespace std::chrono_literals;
using fsnav::spy::SampleError;
using nlohmann::json;

// The type of every topic of common/topics.hpp, from FSNAV_FOR_EACH_TOPIC (a new topic is
// covered without touching this file). The leading void absorbs the macro's first comma.
template <class Tuple>
struct TypesAfterFirst;
template <class First, class... Rest>
struct TypesAfterFirst<std::tuple<First, Rest...>> {
  using type = ::testing::Types<Rest...>;
};
#define FSNAV_TOPIC_TYPE(spec) , std::remove_cv_t<decltype(fsnav::topics::spec)>::value_type
using TopicTypes = TypesAfterFirst<std::tuple<void FSNAV_FOR_EACH_TOPIC(FSNAV_TOPIC_TYPE)>>::type;
#undef FSNAV_TOPIC_TYPE

template <class T>
class JsonRoundTrip : public ::testing::Test {};
TYPED_TEST_SUITE(JsonRoundTrip, TopicTypes);

// Through text, as a recording holds it.
template <class T>
void read_back(const fsnav::dds::Sample<T>& sent, fsnav::dds::Sample<T>& received) {
  const json parsed = json::parse(fsnav::spy::to_full_json(*sent).dump());
  fsnav::spy::from_json(parsed, *received);
}

TYPED_TEST(JsonRoundTrip, EveryFieldSurvivesWriterAndReader) {
  fsnav::dds::Sample<TypeParam> sent, received;
  fsnav_test::fill(*sent);
  read_back(sent, received);
  fsnav_test::expect_equal(*sent, *received);
}

TEST(JsonRoundTrip, EveryTopicHasACodecOfItsType) {
  const auto codecs = fsnav::spy::topic_codecs();
  EXPECT_EQ(codecs.size(), 19u);
  const auto* result = fsnav::spy::find_codec(codecs, "fsnav/episode/result");
  ASSERT_NE(result, nullptr);
  EXPECT_EQ(result->type(), "fsnav::msg::EpisodeResult");
  EXPECT_EQ(fsnav::spy::find_codec(codecs, "fsnav/no/such"), nullptr);
}

TEST(JsonRoundTrip, PayloadsAreWrittenInFull) {
  fsnav::dds::Sample<fsnav_msg_Observation> sent, received;
  fsnav_test::fill(*sent);
  std::vector<uint8_t> rgb(1000);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>(i * 7);
  fsnav::dds::assign_sequence(sent->rgb, rgb);
  fsnav::dds::assign_sequence(sent->depth_mm, std::vector<uint16_t>(640, 1500));
  const json written = fsnav::spy::to_full_json(*sent);
  EXPECT_TRUE(written["rgb"].is_string());  // base64
  EXPECT_EQ(written["depth_mm"].size(), 640u);
  read_back(sent, received);
  fsnav_test::expect_equal(*sent, *received);
}

TEST(JsonRoundTrip, NonFiniteNumbersSurvive) {
  fsnav::dds::Sample<fsnav_msg_Command> sent, received;
  fsnav_test::fill(*sent);
  sent->target_x = std::nan("");
  sent->heading_rad = -INFINITY;
  sent->think_s = INFINITY;
  read_back(sent, received);
  EXPECT_TRUE(std::isnan(received->target_x));
  EXPECT_EQ(received->heading_rad, -INFINITY);
  EXPECT_EQ(received->think_s, INFINITY);
}

// The JSON of a filled sample of type T, for breaking one field at a time.
template <class T>
json filled_json() {
  fsnav::dds::Sample<T> sample;
  fsnav_test::fill(*sample);
  return fsnav::spy::to_full_json(*sample);
}

// The message of the SampleError reading `value` as a T throws ("" when none).
template <class T>
std::string read_error(const json& value) {
  fsnav::dds::Sample<T> sample;
  try {
    fsnav::spy::from_json(value, *sample);
  } catch (const SampleError& e) {
    return e.what();
  }
  return "";
}

TEST(SampleReader, MissingFieldIsNamed) {
  auto value = filled_json<fsnav_msg_Observation>();
  value["pose"].erase("yaw");
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "pose.yaw: missing");
}

TEST(SampleReader, MistypedFieldIsNamed) {
  auto value = filled_json<fsnav_msg_Observation>();
  value["step"] = "seven";
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "step: expected an integer, got string");
  value = filled_json<fsnav_msg_Observation>();
  value["step"] = 1.5;
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "step: expected an integer, got number");
  value = filled_json<fsnav_msg_Observation>();
  value["camera"]["fx"] = true;
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value).rfind("camera.fx: expected a number", 0), 0u);
  value = filled_json<fsnav_msg_Observation>();
  value["pose"] = json::array();
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "pose: expected an object, got array");
}

TEST(SampleReader, IntegerOutOfItsTypesRangeIsNamed) {
  auto value = filled_json<fsnav_msg_Observation>();
  value["camera"]["width"] = 70000;  // unsigned short
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "camera.width: 70000 is out of range [0, 65535]");
  value = filled_json<fsnav_msg_Observation>();
  value["collisions"] = -1;  // unsigned long
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "collisions: -1 is out of range [0, 4294967295]");
  value = filled_json<fsnav_msg_Observation>();
  value["camera"]["fx"] = 1e300;  // float
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "camera.fx: 1e+300 is out of range for a 32-bit float");
}

TEST(SampleReader, EnumOutsideTheIdlRangeIsNamed) {
  auto value = filled_json<fsnav_msg_Action>();
  value["kind"] = 6;  // ActionKind has six values
  EXPECT_EQ(read_error<fsnav_msg_Action>(value), "kind: enum value 6 is out of range [0, 5]");
  value["kind"] = 5;
  EXPECT_EQ(read_error<fsnav_msg_Action>(value), "");
  value["kind"] = -1;
  EXPECT_EQ(read_error<fsnav_msg_Action>(value), "kind: enum value -1 is out of range [0, 5]");
  auto command = filled_json<fsnav_msg_Command>();
  command["macro"][1] = 9;  // an element of a sequence of enums
  EXPECT_EQ(read_error<fsnav_msg_Command>(command), "macro[1]: enum value 9 is out of range [0, 5]");
}

TEST(SampleReader, StringLongerThanItsBoundIsNamed) {
  auto value = filled_json<fsnav_msg_PerceptionFrame>();
  value["episode_id"] = std::string(63, 'e');
  EXPECT_EQ(read_error<fsnav_msg_PerceptionFrame>(value), "");
  value["episode_id"] = std::string(64, 'e');
  EXPECT_EQ(read_error<fsnav_msg_PerceptionFrame>(value),
            "episode_id: string of 64 characters exceeds the bound of 63");
  value = filled_json<fsnav_msg_PerceptionFrame>();
  value["detections"][2]["category"] = std::string(40, 'c');
  EXPECT_EQ(read_error<fsnav_msg_PerceptionFrame>(value),
            "detections[2].category: string of 40 characters exceeds the bound of 31");
}

TEST(SampleReader, SequenceLongerThanItsBoundIsNamed) {
  auto value = filled_json<fsnav_msg_PerceptionFrame>();
  const json detection = value["detections"][0];
  value["detections"] = json::array();
  for (int i = 0; i < 64; ++i) value["detections"].push_back(detection);
  EXPECT_EQ(read_error<fsnav_msg_PerceptionFrame>(value), "");
  value["detections"].push_back(detection);
  EXPECT_EQ(read_error<fsnav_msg_PerceptionFrame>(value), "detections: 65 elements exceed the bound of 64");
  auto summary = filled_json<fsnav_msg_MemoryReply>();  // a bounded sequence of bounded strings, nested
  summary["floors"][0]["rooms_seen"] = json::array();
  for (int i = 0; i < 17; ++i) summary["floors"][0]["rooms_seen"].push_back("kitchen");
  EXPECT_EQ(read_error<fsnav_msg_MemoryReply>(summary), "floors[0].rooms_seen: 17 elements exceed the bound of 16");
}

TEST(SampleReader, BadBase64IsNamed) {
  auto value = filled_json<fsnav_msg_Observation>();
  value["rgb"] = "not*base64";
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "rgb: not base64");
  value["rgb"] = json::array({1, 2, 3});
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "rgb: expected a string, got array");
}

TEST(SampleReader, UnknownFieldIsNamed) {
  auto value = filled_json<fsnav_msg_Observation>();
  value["pose"]["roll"] = 0.1;
  EXPECT_EQ(read_error<fsnav_msg_Observation>(value), "pose.roll: is not a field of this type");
}

// ---------------------------------------------------------------- the file

const char* kHeader =
    R"({"format":"fsnav-recording/1","domain":3,"started_utc":"2024-01-01T00:00:00.000Z",)"
    R"("topics":[{"name":"fsnav/sim/clock","type":"fsnav::msg::Clock"}]})";

std::string clock_line(double t, double sim_time_s) {
  return fsnav::spy::sample_line(t, "fsnav/sim/clock", {{"sim_time_s", sim_time_s}, {"real_time", false}});
}

struct ReadBack {
  std::vector<double> sim_times;
  size_t malformed = 0;
  bool torn = false;
  std::string problems;
};

ReadBack read_recording(const std::string& text) {
  std::istringstream in(text);
  std::ostringstream problems;
  const auto codecs = fsnav::spy::topic_codecs();
  fsnav::spy::RecordingReader reader(in, codecs, {}, problems);
  ReadBack out;
  while (auto recorded = reader.next()) {
    out.sim_times.push_back(recorded->t);
  }
  out.malformed = reader.malformed();
  out.torn = reader.torn_tail();
  out.problems = problems.str();
  return out;
}

TEST(RecordingFile, EachMalformedLineIsNamedCountedAndSkipped) {
  const std::string text = std::string(kHeader) + "\n" +                                  // line 1
                           clock_line(0.5, 1) + "\n" +                                    // 2
                           "{\"t\": 0.6, \"topic\": \"fsnav/sim/clock\", \"sample\": \n" +  // 3: bad JSON
                           R"({"t":0.7,"topic":"fsnav/no/such","sample":{}})" "\n" +       // 4: unknown topic
                           R"({"topic":"fsnav/sim/clock","sample":{}})" "\n" +             // 5: no t
                           R"({"t":0.8,"topic":"fsnav/sim/clock","sample":{"sim_time_s":1}})" "\n" +  // 6
                           R"({"t":0.9,"topic":"fsnav/sim/clock"})" "\n" +                 // 7: no sample
                           "[1,2]\n" +                                                     // 8: not an object
                           clock_line(1.0, 2) + "\n";                                      // 9
  const auto read = read_recording(text);
  EXPECT_EQ(read.sim_times, (std::vector<double>{0.5, 1.0}));  // the good lines around the bad ones
  EXPECT_EQ(read.malformed, 6u);
  EXPECT_FALSE(read.torn);
  EXPECT_NE(read.problems.find("line 3: not valid JSON"), std::string::npos) << read.problems;
  EXPECT_NE(read.problems.find("line 4: unknown topic 'fsnav/no/such'"), std::string::npos) << read.problems;
  EXPECT_NE(read.problems.find("line 5: field 't' is missing"), std::string::npos) << read.problems;
  EXPECT_NE(read.problems.find("line 6: fsnav/sim/clock: real_time: missing"), std::string::npos) << read.problems;
  EXPECT_NE(read.problems.find("line 7: field 'sample' is missing"), std::string::npos) << read.problems;
  EXPECT_NE(read.problems.find("line 8: not a JSON object"), std::string::npos) << read.problems;
}

TEST(RecordingFile, TornLastLineIsToleratedNotCounted) {
  const std::string whole = clock_line(1.0, 2);
  const std::string text = std::string(kHeader) + "\n" + clock_line(0.5, 1) + "\n" + whole.substr(0, whole.size() / 2);
  const auto read = read_recording(text);
  EXPECT_EQ(read.sim_times, (std::vector<double>{0.5}));
  EXPECT_EQ(read.malformed, 0u);
  EXPECT_TRUE(read.torn);
}

TEST(RecordingFile, BadHeaderRefusesTheFile) {
  const auto codecs = fsnav::spy::topic_codecs();
  std::ostringstream problems;
  for (const std::string text : {"", "not json\n", R"({"format":"other/1"})", R"({"format":"fsnav-recording/1"})"}) {
    std::istringstream in(text);
    EXPECT_THROW(fsnav::spy::RecordingReader(in, codecs, {}, problems), fsnav::spy::RecordingError) << text;
  }
}

// A header that names no field it lacks would leave the reader guessing what to fix.
TEST(RecordingFile, BadHeaderNamesTheField) {
  const auto codecs = fsnav::spy::topic_codecs();
  const std::string good_start = R"({"format":"fsnav-recording/1","domain":3,"started_utc":"2026-01-01T00:00:00Z",)";
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"format":"other/1"})", "line 1: field 'format' must be \"fsnav-recording/1\", got \"other/1\""},
      {R"({"format":"fsnav-recording/1"})", "line 1: field 'domain' is missing"},
      {R"({"format":"fsnav-recording/1","domain":"3"})", "line 1: field 'domain' must be an integer"},
      {good_start + R"("topics":{}})", "line 1: field 'topics' must be an array"},
      {good_start + R"("topics":[{"name":"fsnav/sim/clock"}]})", "line 1: field 'topics[0].type' is missing"},
  };
  for (const auto& [header, problem] : cases) {
    std::istringstream in(header + "\n");
    std::ostringstream problems;
    try {
      fsnav::spy::RecordingReader reader(in, codecs, {}, problems);
      ADD_FAILURE() << "accepted " << header;
    } catch (const fsnav::spy::RecordingError& e) {
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
}

TEST(RecordingFile, InfoCountsSamplesDurationAndMalformedLines) {
  std::istringstream in(std::string(kHeader) + "\n" + clock_line(0.5, 1) + "\n" + "garbage\n" +
                        clock_line(2.5, 2) + "\n");
  std::ostringstream problems;
  const auto info = fsnav::spy::inspect(in, problems);
  EXPECT_EQ(info.header.domain, 3);
  EXPECT_EQ(info.samples.at("fsnav/sim/clock"), 2u);
  EXPECT_DOUBLE_EQ(info.duration_s, 2.5);
  EXPECT_EQ(info.malformed, 1u);
}

// ---------------------------------------------------------------- the binaries

size_t line_count(const std::string& path) {
  std::ifstream in(path);
  size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

fsnav::Process spy(const std::vector<std::string>& args, const std::string& out_file) {
  fsnav::ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav-spy";
  spec.args = args;
  spec.stdout_file = spec.stderr_file = out_file;
  return fsnav::Process(spec);
}

template <class T>
std::vector<fsnav::dds::Sample<T>> filled_samples(int n) {
  std::vector<fsnav::dds::Sample<T>> samples(n);
  for (int i = 0; i < n; ++i) {
    fsnav_test::fill(*samples[i]);
    samples[i]->step = 100 + i;
    fsnav::dds::assign(samples[i]->episode_id, "ep-" + std::to_string(i));
  }
  return samples;
}

// Takes from `reader` until `n` samples came (or a generous timeout).
template <class T>
std::vector<fsnav::dds::Received<T>> receive(fsnav::dds::Reader<T>& reader, size_t n) {
  std::vector<fsnav::dds::Received<T>> received;
  fsnav::wait_until(
      [&] {
        for (auto& r : reader.take_all()) received.push_back(std::move(r));
        return received.size() >= n;
      },
      20000ms);
  return received;
}

// Each received sample equals the original of the same step.
template <class T>
void expect_replayed(std::vector<fsnav::dds::Sample<T>>& originals, std::vector<fsnav::dds::Received<T>>& received) {
  ASSERT_EQ(received.size(), originals.size());
  for (auto& r : received) {
    const size_t i = static_cast<size_t>(r.data->step - 100);
    ASSERT_LT(i, originals.size());
    fsnav_test::expect_equal(*originals[i], *r.data);
  }
}

TEST(RecordReplay, RecordedOnOneDomainReplayedEqualOnAnother) {
  // The test's participants exist before the recorder and the replayer start.
  fsnav::dds::Participant source(37, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_EpisodeSpec> specs_out(source, fsnav::topics::kEpisodeSpec);
  fsnav::dds::Writer<fsnav_msg_Command> commands_out(source, fsnav::topics::kCommand);
  fsnav::dds::Writer<fsnav_msg_GateRequest> gate_out(source, fsnav::topics::kGateRequest);
  fsnav::dds::Participant sink(38, "test");
  fsnav::dds::Reader<fsnav_msg_EpisodeSpec> specs_in(sink, fsnav::topics::kEpisodeSpec);
  fsnav::dds::Reader<fsnav_msg_Command> commands_in(sink, fsnav::topics::kCommand);
  fsnav::dds::Reader<fsnav_msg_GateRequest> gate_in(sink, fsnav::topics::kGateRequest);

  auto specs = filled_samples<fsnav_msg_EpisodeSpec>(2);
  auto commands = filled_samples<fsnav_msg_Command>(3);
  auto gate_requests = filled_samples<fsnav_msg_GateRequest>(2);
  // Transient-local: the recorder gets these from history whenever it matches.
  for (auto& s : specs) specs_out.write(s);
  for (auto& c : commands) commands_out.write(c);

  const fsnav::testing::TempDir tmp;
  const std::string recording = tmp.file("run.jsonl");
  const std::string recorder_log = tmp.file("record.log");
  fsnav::Process recorder = spy({"--domain", "37", "record", "--out", recording, "--topic", "fsnav/episode/spec",
                                 "--topic", "fsnav/delib/command", "--topic", "fsnav/gate/request"},
                                recorder_log);
  // Once the history is in the file the recorder has matched our writers; then the volatile ones.
  ASSERT_TRUE(fsnav::wait_until([&] { return line_count(recording) >= 1 + 5; }, 20000ms)) << "history not recorded";
  ASSERT_TRUE(gate_out.wait_for_readers(1, 10000ms));
  for (auto& g : gate_requests) gate_out.write(g);
  ASSERT_TRUE(fsnav::wait_until([&] { return line_count(recording) >= 1 + 7; }, 20000ms)) << "requests not recorded";
  EXPECT_EQ(recorder.stop(), 0);
  std::ifstream log(recorder_log);
  const std::string summary((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("fsnav/gate/request 2"), std::string::npos) << summary;

  const std::string replay_log = tmp.file("replay.log");
  // The sink's readers exist already: the replayer starts once it matched them, within --wait.
  fsnav::Process replayer = spy({"--domain", "38", "replay", recording, "--rate", "0", "--wait", "15"}, replay_log);
  auto specs_back = receive(specs_in, 2);
  auto commands_back = receive(commands_in, 3);
  auto gate_back = receive(gate_in, 2);
  EXPECT_EQ(replayer.wait(30000ms).value_or(-1), 0);
  expect_replayed(specs, specs_back);
  expect_replayed(commands, commands_back);
  expect_replayed(gate_requests, gate_back);
}

// Waits until every reliable reader of `writer` has acknowledged what it wrote: the recorder
// holds the samples then, and takes them before it stops.
template <class Writer>
void expect_acked(const Writer& writer) {
  EXPECT_EQ(dds_wait_for_acks(writer.handle(), DDS_SECS(20)), DDS_RETCODE_OK) << writer.topic_name();
}

// The same run as an MCAP file: the samples' serialized bytes, replayed as they are.
TEST(RecordReplay, McapRecordedOnOneDomainReplayedEqualOnAnother) {
  fsnav::dds::Participant source(51, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_EpisodeSpec> specs_out(source, fsnav::topics::kEpisodeSpec);
  fsnav::dds::Writer<fsnav_msg_Observation> observations_out(source, fsnav::topics::kObservation);
  fsnav::dds::Writer<fsnav_msg_GateRequest> gate_out(source, fsnav::topics::kGateRequest);
  fsnav::dds::Participant sink(52, "test");
  fsnav::dds::Reader<fsnav_msg_EpisodeSpec> specs_in(sink, fsnav::topics::kEpisodeSpec);
  fsnav::dds::Reader<fsnav_msg_Observation> observations_in(sink, fsnav::topics::kObservation);
  fsnav::dds::Reader<fsnav_msg_GateRequest> gate_in(sink, fsnav::topics::kGateRequest);

  auto specs = filled_samples<fsnav_msg_EpisodeSpec>(2);
  auto observations = filled_samples<fsnav_msg_Observation>(2);
  for (auto& o : observations) fsnav::dds::assign_sequence(o->rgb, std::vector<uint8_t>(300000, 0x5a));  // fragmented
  auto gate_requests = filled_samples<fsnav_msg_GateRequest>(2);
  for (auto& s : specs) specs_out.write(s);  // transient-local: the recorder gets them from history

  const fsnav::testing::TempDir tmp;
  const std::string recording = tmp.file("run.mcap");
  const std::string recorder_log = tmp.file("record.log");
  fsnav::Process recorder = spy({"--domain", "51", "record", "--out", recording, "--topic", "fsnav/episode/spec",
                                 "--topic", "fsnav/sensors/observation", "--topic", "fsnav/gate/request"},
                                recorder_log);
  ASSERT_TRUE(observations_out.wait_for_readers(1, 20000ms));
  ASSERT_TRUE(gate_out.wait_for_readers(1, 20000ms));
  ASSERT_TRUE(specs_out.wait_for_readers(1, 20000ms));
  for (auto& o : observations) {  // a Sensor writer keeps only its newest two: one at a time
    observations_out.write(o);
    expect_acked(observations_out);
  }
  for (auto& g : gate_requests) gate_out.write(g);
  expect_acked(specs_out);
  expect_acked(observations_out);
  expect_acked(gate_out);
  EXPECT_EQ(recorder.stop(), 0);
  const std::string summary = read_text(recorder_log);
  EXPECT_NE(summary.find("fsnav/gate/request 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("fsnav/sensors/observation 2"), std::string::npos) << summary;

  const std::string info_log = tmp.file("info.log");
  EXPECT_EQ(spy({"info", recording}, info_log).wait(20000ms).value_or(-1), 0);
  const std::string info = read_text(info_log);
  EXPECT_NE(info.find("fsnav/episode/spec 2  [fsnav::msg::EpisodeSpec]"), std::string::npos) << info;
  EXPECT_NE(info.find("damaged chunks: 0"), std::string::npos) << info;

  const std::string replay_log = tmp.file("replay.log");
  fsnav::Process replayer = spy({"--domain", "52", "replay", recording, "--rate", "0", "--wait", "15"}, replay_log);
  auto specs_back = receive(specs_in, 2);
  auto observations_back = receive(observations_in, 2);
  auto gate_back = receive(gate_in, 2);
  EXPECT_EQ(replayer.wait(30000ms).value_or(-1), 0) << read_text(replay_log);
  expect_replayed(specs, specs_back);
  expect_replayed(observations, observations_back);
  expect_replayed(gate_requests, gate_back);
}

TEST(RecordReplay, UnknownExtensionIsRefused) {
  const fsnav::testing::TempDir tmp;
  const std::string log = tmp.file("extension.log");
  fsnav::Process recorder = spy({"--domain", "39", "record", "--out", tmp.file("run.bag"), "--duration", "1"}, log);
  EXPECT_EQ(recorder.wait(20000ms).value_or(-1), 1);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("run.bag")));
  EXPECT_NE(read_text(log).find(".mcap or .jsonl"), std::string::npos) << read_text(log);
}

TEST(RecordReplay, UnknownTopicIsRefused) {
  const fsnav::testing::TempDir tmp;
  const std::string log = tmp.file("unknown.log");
  fsnav::Process recorder = spy({"--domain", "39", "record", "--out", tmp.file("unused.jsonl"), "--topic",
                                 "fsnav/no/such", "--duration", "1"},
                                log);
  EXPECT_EQ(recorder.wait(20000ms).value_or(-1), 1);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("unused.jsonl")));
}

}  // namespace
