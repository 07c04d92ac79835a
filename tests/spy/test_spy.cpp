// fsnav-spy sees a running domain without restarting anything: participants with their
// service, topics with types and counts, samples as JSON with images summarised.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "support/temp_dir.hpp"
#include "fsnav/spy/spy.hpp"

namespace {

using namespace std::chrono_literals;

TEST(Spy, ListsParticipantsTopicsAndQos) {
  fsnav::dds::Participant sim(33, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_EpisodeResult> results(sim, fsnav::topics::kEpisodeResult);
  fsnav::dds::Participant spy(33, "fsnav-spy");

  const auto snapshot = fsnav::spy::discover(spy, 1000ms);
  ASSERT_EQ(snapshot.participants.size(), 1u);
  EXPECT_EQ(snapshot.participants[0].service, "sim_bridge");
  EXPECT_EQ(snapshot.participants[0].pid, std::to_string(::getpid()));
  ASSERT_EQ(snapshot.topics.size(), 1u);
  EXPECT_EQ(snapshot.topics[0].name, "fsnav/episode/result");
  EXPECT_EQ(snapshot.topics[0].type, "fsnav::msg::EpisodeResult");
  EXPECT_EQ(snapshot.topics[0].writers, 1);
  EXPECT_EQ(snapshot.topics[0].writer_qos.durability, "transient_local");
  EXPECT_EQ(snapshot.topics[0].writer_qos.history, "keep_last 64");
}

// Another vendor's participant has no fsnav user data and none of Cyclone's process
// properties: the spy names it by vendor (the GUID prefix's first two bytes), name and prefix.
TEST(Spy, NamesAForeignParticipantByVendorNameAndGuidPrefix) {
  fsnav::spy::ParticipantInfo fast_dds;
  fast_dds.key = "010f6b2a1c9e4d7700000001000001c1";
  fast_dds.name = "robot_monitor";
  EXPECT_EQ(fsnav::spy::vendor_of(fast_dds.key), "eProsima Fast DDS");
  EXPECT_EQ(fsnav::spy::guid_prefix_of(fast_dds.key), "010f6b2a1c9e4d7700000001");
  EXPECT_EQ(fsnav::spy::describe(fast_dds),
            "eProsima Fast DDS participant \"robot_monitor\", guid prefix 010f6b2a1c9e4d7700000001");

  fsnav::spy::ParticipantInfo unnamed;
  unnamed.key = "01ff00000000000000000000000001c1";
  EXPECT_EQ(fsnav::spy::describe(unnamed), "vendor 0x01ff participant without a name, guid prefix 01ff00000000000000000000");
  EXPECT_EQ(fsnav::spy::vendor_of("0101000000000000000000000000abcd"), "RTI Connext DDS");
  EXPECT_EQ(fsnav::spy::vendor_of("0110"), "");  // not a GUID

  fsnav::spy::ParticipantInfo service = fast_dds;
  service.service = "sim_bridge";
  EXPECT_EQ(fsnav::spy::describe(service), "sim_bridge");

  std::ostringstream text;
  fsnav::spy::print_snapshot({{fast_dds}, {}}, text);
  EXPECT_NE(text.str().find("  eProsima Fast DDS participant \"robot_monitor\", guid prefix 010f6b2a1c9e4d7700000001\n"),
            std::string::npos)
      << text.str();
  const auto json = fsnav::spy::snapshot_json({{fast_dds}, {}});
  EXPECT_EQ(json["participants"][0]["vendor"], "eProsima Fast DDS");
  EXPECT_EQ(json["participants"][0]["guid_prefix"], "010f6b2a1c9e4d7700000001");
  EXPECT_EQ(json["participants"][0]["name"], "robot_monitor");
}

// A live participant without fsnav user data (an application on Cyclone DDS itself).
TEST(Spy, ListsAParticipantOutsideFsnavByVendorAndName) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, "robot_monitor");
  const fsnav::dds::Entity other(dds_create_participant(39, qos, nullptr));
  dds_delete_qos(qos);
  ASSERT_GT(other.handle(), 0);
  fsnav::dds::Participant spy(39, "fsnav-spy");

  const auto snapshot = fsnav::spy::discover(spy, 1000ms);
  ASSERT_EQ(snapshot.participants.size(), 1u);
  const auto& p = snapshot.participants[0];
  EXPECT_EQ(p.service, "");
  EXPECT_EQ(p.name, "robot_monitor");
  EXPECT_EQ(fsnav::spy::vendor_of(p.key), "Eclipse Cyclone DDS");
  EXPECT_EQ(fsnav::spy::describe(p), "Eclipse Cyclone DDS participant \"robot_monitor\", guid prefix " + p.key.substr(0, 24));
}

TEST(Spy, EchoesSamplesAsJsonWithImagesSummarised) {
  fsnav::dds::Participant sim(34, "sim_bridge");
  fsnav::dds::Writer<fsnav_msg_Observation> writer(sim, fsnav::topics::kObservation);
  fsnav::dds::Participant spy(34, "fsnav-spy");
  auto tap = fsnav::spy::open_tap(spy, "fsnav/sensors/observation");
  ASSERT_NE(tap, nullptr);
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));

  fsnav::dds::Sample<fsnav_msg_Observation> obs;
  fsnav::dds::assign(obs->episode_id, "ep-1");
  obs->step = 7;
  obs->pose.yaw = 0.5;
  fsnav::dds::assign_sequence(obs->rgb, std::vector<uint8_t>(1000, 3));
  fsnav::dds::assign_sequence(obs->depth_mm, std::vector<uint16_t>(640, 1500));
  writer.write(obs);
  ASSERT_TRUE(tap->wait(5000ms));
  const auto samples = tap->take();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0]["episode_id"], "ep-1");
  EXPECT_EQ(samples[0]["step"], 7);
  EXPECT_DOUBLE_EQ(samples[0]["pose"]["yaw"].get<double>(), 0.5);
  EXPECT_EQ(samples[0]["rgb"]["bytes"], 1000);
  EXPECT_EQ(samples[0]["depth_mm"]["count"], 640);
}

TEST(Spy, UnknownTopicIsRefused) {
  fsnav::dds::Participant spy(35, "fsnav-spy");
  EXPECT_EQ(fsnav::spy::open_tap(spy, "fsnav/no/such"), nullptr);
  EXPECT_EQ(fsnav::spy::known_topics().size(), 19u);
}

TEST(Spy, CommandLineListsARunningProcess) {
  fsnav::ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav_test_dds_peer";
  spec.args = {"36", "heartbeat"};
  spec.stdout_file = spec.stderr_file = "/dev/null";
  fsnav::Process service(spec);
  const fsnav::testing::TempDir tmp;
  const std::string out_file = tmp.file("list.json");
  fsnav::ProcessSpec spy_spec;
  spy_spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav-spy";
  // list reports what it discovered in --wait: 5 s leaves room for a loaded machine.
  spy_spec.args = {"--domain", "36", "list", "--json", "--wait", "5"};
  spy_spec.stdout_file = out_file;
  fsnav::Process spy(spy_spec);
  ASSERT_EQ(spy.wait(20000ms).value_or(-1), 0);
  std::ifstream in(out_file);
  const auto listing = nlohmann::json::parse(in);
  bool found = false;  // the heartbeat peer, and its topic with one writer
  for (const auto& p : listing["participants"]) found = found || p["service"] == "dds_peer";
  EXPECT_TRUE(found) << listing.dump();
  bool topic = false;
  for (const auto& t : listing["topics"]) topic = topic || (t["name"] == "fsnav/test/heartbeat" && t["writers"] == 1);
  EXPECT_TRUE(topic) << listing.dump();
}

}  // namespace
