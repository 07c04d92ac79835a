// fsnav-spy bridge as a real process on its own DDS domain (53) and loopback port: the
// Foxglove WebSocket handshake (subprotocol foxglove.websocket.v1 or nothing), serverInfo and
// an advertisement of every fsnav topic with its omgidl schema, CDR message data to a
// subscriber, errors answered with status messages, and a client that stops reading losing
// messages while the stack's writers never wait for it.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/loopback_port.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/common/wait.hpp"
#include "support/config_copy.hpp"
#include "support/temp_dir.hpp"
#include "ws_test_client.hpp"

namespace {

using fsnav::testing::read_text;

using namespace std::chrono_literals;
using nlohmann::json;
using fsnav_test::WsClient;

constexpr int kDomain = 53;
constexpr const char* kSubprotocol = "foxglove.websocket.v1";

// The bridge, started and listening (its log says where) or the test fails.
class Bridge {
 public:
  explicit Bridge(const fsnav::testing::TempDir& tmp, double queue_mb = 32)
      : port_(fsnav::free_loopback_port()), log_(tmp.file("bridge.log")), process_(start(queue_mb)) {
    listening_ = fsnav::wait_until([&] { return read_text(log_).find("ws://127.0.0.1:") != std::string::npos; }, 20000ms);
  }
  int port() const { return port_; }
  bool listening() const { return listening_; }
  std::string log() const { return read_text(log_); }
  fsnav::Process& process() { return process_; }

 private:
  fsnav::Process start(double queue_mb) {
    fsnav::ProcessSpec spec;
    spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav-spy";
    spec.args = {"--domain", std::to_string(kDomain), "bridge", "--port", std::to_string(port_), "--queue-mb",
                 std::to_string(queue_mb)};
    spec.stdout_file = spec.stderr_file = log_;
    return fsnav::Process(spec);
  }
  int port_;
  std::string log_;
  fsnav::Process process_;
  bool listening_ = false;
};

// The next text frame as JSON (binary frames before it are skipped).
json next_json(WsClient& client) {
  for (;;) {
    auto frame = client.next(10000ms);
    if (!frame) return json();
    if (frame->opcode == 1) return json::parse(frame->payload);
  }
}

// Connects, reads serverInfo and the advertisement; returns the channel id of `topic`.
uint32_t connect_and_find(WsClient& client, int port, const std::string& topic, json* advertised = nullptr) {
  const std::string head = client.connect(port, kSubprotocol);
  EXPECT_NE(head.find("101"), std::string::npos) << head;
  EXPECT_NE(head.find(std::string("Sec-WebSocket-Protocol: ") + kSubprotocol), std::string::npos) << head;
  const json info = next_json(client);
  EXPECT_EQ(info.value("op", ""), "serverInfo") << info;
  const json advertise = next_json(client);
  EXPECT_EQ(advertise.value("op", ""), "advertise") << advertise;
  if (advertised) *advertised = advertise;
  for (const auto& channel : advertise["channels"])
    if (channel["topic"] == topic) return channel["id"].get<uint32_t>();
  ADD_FAILURE() << topic << " not advertised";
  return 0;
}

uint64_t le(const std::string& bytes, size_t at, int width) {
  uint64_t v = 0;
  for (int i = 0; i < width; ++i) v |= uint64_t(static_cast<uint8_t>(bytes[at + i])) << (8 * i);
  return v;
}

// Publishes clocks until `client` gets a binary frame (the bridge's reader matches our writer
// at some point; until then samples are not seen). Returns that frame's payload.
std::string first_message(WsClient& client, fsnav::dds::Writer<fsnav_msg_Clock>& clocks, double sim_time_s) {
  fsnav::dds::Sample<fsnav_msg_Clock> clock;
  clock->sim_time_s = sim_time_s;
  clock->real_time = true;
  for (int attempt = 0; attempt < 200; ++attempt) {
    clocks.write(clock);
    while (auto frame = client.next(100ms))
      if (frame->opcode == 2) return frame->payload;
  }
  return "";
}

TEST(FoxgloveBridge, HandshakeWithoutTheSubprotocolIsRefused) {
  const fsnav::testing::TempDir tmp;
  Bridge bridge(tmp);
  ASSERT_TRUE(bridge.listening()) << bridge.log();
  WsClient client;
  const std::string head = client.connect(bridge.port(), "");
  EXPECT_EQ(head.rfind("HTTP/1.1 400", 0), 0u) << head;
  EXPECT_NE(client.rest(2000ms).find(kSubprotocol), std::string::npos);
}

TEST(FoxgloveBridge, AdvertisesEveryTopicWithItsSchemaAndSendsCdr) {
  const fsnav::testing::TempDir tmp;
  fsnav::dds::Participant source(kDomain, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_Clock> clocks(source, fsnav::topics::kClock);
  Bridge bridge(tmp);
  ASSERT_TRUE(bridge.listening()) << bridge.log();

  WsClient client;
  json advertised;
  const uint32_t channel = connect_and_find(client, bridge.port(), "fsnav/sim/clock", &advertised);
  EXPECT_EQ(advertised["channels"].size(), 19u);
  const std::string idl = read_text(std::string(FSNAV_SOURCE_DIR) + "/idl/fsnav.idl");
  for (const auto& c : advertised["channels"]) {
    EXPECT_EQ(c["encoding"], "cdr") << c["topic"];
    EXPECT_EQ(c["schemaEncoding"], "omgidl") << c["topic"];
    EXPECT_EQ(c["schema"], idl) << c["topic"];
    if (c["id"] == channel) {
      EXPECT_EQ(c["schemaName"], "fsnav::msg::Clock");
    }
  }

  ASSERT_TRUE(client.send_text(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 7}, {"channelId", channel}}}}}.dump()));
  const std::string payload = first_message(client, clocks, 42.25);
  ASSERT_GE(payload.size(), 13u + 4 + 9);
  EXPECT_EQ(payload[0], 0x01);          // Message Data
  EXPECT_EQ(le(payload, 1, 4), 7u);     // our subscription id
  const auto now_ns = static_cast<uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  EXPECT_LT(now_ns - le(payload, 5, 8), uint64_t(60e9));  // received just now
  EXPECT_EQ(payload.substr(13, 2), std::string("\x00\x01", 2));  // XCDR1, little-endian (then the padding options)
  double sim_time_s = 0;
  std::memcpy(&sim_time_s, payload.data() + 17, 8);
  EXPECT_EQ(sim_time_s, 42.25);
  EXPECT_EQ(payload[25], 1);  // real_time

  ASSERT_TRUE(client.send_text(R"({"op":"subscribeParameterUpdates","parameterNames":[]})"));
  const json status = next_json(client);
  EXPECT_EQ(status.value("op", ""), "status");
  EXPECT_NE(status.value("message", "").find("not supported"), std::string::npos) << status;
  ASSERT_TRUE(client.send_text("not json"));
  EXPECT_EQ(next_json(client).value("level", -1), 2);
  EXPECT_EQ(bridge.process().stop(), 0);
}

TEST(FoxgloveBridge, SlowClientLosesMessagesTheStackNeverWaits) {
  const fsnav::testing::TempDir tmp;
  fsnav::dds::Participant source(kDomain, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_Observation> observations(source, fsnav::topics::kObservation);
  fsnav::dds::Writer<fsnav_msg_Clock> clocks(source, fsnav::topics::kClock);
  Bridge bridge(tmp, 2);
  ASSERT_TRUE(bridge.listening()) << bridge.log();
  ASSERT_TRUE(observations.wait_for_readers(1, 20000ms));

  WsClient slow;
  const uint32_t channel = connect_and_find(slow, bridge.port(), "fsnav/sensors/observation");
  slow.small_receive_buffer();
  ASSERT_TRUE(slow.send_text(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel}}}}}.dump()));
  // It never reads again. 40 MB of observations go to a 2 MB queue and a small socket.
  fsnav::dds::Sample<fsnav_msg_Observation> observation;
  fsnav::dds::assign_sequence(observation->rgb, std::vector<uint8_t>(1 << 20, 0x33));
  ASSERT_TRUE(fsnav::wait_until(
      [&] {
        observations.write(observation);
        return bridge.log().find("reads too slowly") != std::string::npos;
      },
      60000ms, 20ms))
      << bridge.log();
  // The bridge's reader acknowledged everything: the writer holds nothing back for it.
  EXPECT_EQ(dds_wait_for_acks(observations.handle(), DDS_SECS(20)), DDS_RETCODE_OK);

  WsClient fresh;  // and the bridge still serves others
  const uint32_t clock_channel = connect_and_find(fresh, bridge.port(), "fsnav/sim/clock");
  ASSERT_TRUE(fresh.send_text(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 2}, {"channelId", clock_channel}}}}}.dump()));
  EXPECT_FALSE(first_message(fresh, clocks, 1.5).empty());
  EXPECT_EQ(bridge.process().stop(), 0);
}

}  // namespace
