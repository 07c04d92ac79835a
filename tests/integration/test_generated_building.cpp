// End to end in fast mode (DDS domains 176, 177): sim_bridge and reactive_base as real processes,
// reactive_only (no gate, no deliberator), in buildings made by the sim's own generator from fixed
// seeds: one 12 m × 8 m floor, a corridor with rooms on both sides. The episode is one the sim's
// sampler draws, the first of them whose goal lies in a room of another type than the start's
// room, so the base has to leave its room and explore before it can see the goal. Building seed 3
// has a door jamb that the path clips, nearer than the depth's minimum range: without mapping its
// collisions the base looped at it to the step cap.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "sim/sim_fixtures.hpp"

namespace fsnav::integration {
namespace {

using namespace std::chrono_literals;
using sim_bridge::testing::TempDir;
using sim_bridge::testing::write_text;

constexpr int kMaxSteps = 500;  // the ObjectNav challenge cap
constexpr uint64_t kEpisodeSeed = 3;

struct GeneratedCase {
  uint64_t building_seed;
  int domain;
};
void PrintTo(const GeneratedCase& c, std::ostream* os) { *os << "building seed " << c.building_seed; }
// Geodesic start → goal view point: a few metres, past the start room's door.
constexpr double kMinGeodesicM = 3.0, kMaxGeodesicM = 8.0;

std::string room_of(const building::Building& b, int floor, double x, double y) {
  const building::Floor& f = *b.floor(floor);
  return f.room_at(f.grid.world_to_cell(x, y));
}

// True when no instance of the goal category stands in a room of the start's room type.
bool goal_in_another_room(const building::Building& b, const episodes::Episode& e) {
  const std::string start_room = room_of(b, e.floor, e.start_x, e.start_y);
  for (size_t i : b.instances_of(e.goal_category)) {
    const building::ObjectBox& o = b.objects[i];
    if (o.floor == e.floor && room_of(b, o.floor, o.centre_x(), o.centre_y()) == start_room) return false;
  }
  return true;
}

std::optional<episodes::Episode> episode_needing_exploration(const building::Building& b) {
  for (const auto& e : sim_bridge::sample_episodes(b, building::hm3d_categories(), 20, kEpisodeSeed))
    if (e.geodesic_m >= kMinGeodesicM && e.geodesic_m <= kMaxGeodesicM && goal_in_another_room(b, e)) return e;
  return std::nullopt;
}

std::string source_config(const std::string& name) {
  auto text = read_file(std::string(FSNAV_SOURCE_DIR) + "/config/" + name);
  if (!text) throw std::runtime_error(text.error());
  return std::string(text->begin(), text->end());
}

std::string text_of(const std::string& path) {
  auto text = read_file(path);
  return text ? std::string(text->begin(), text->end()) : "(no " + path + ")\n";
}

// The production configs, with the camera at 320×240 and a detector without false positives: a
// false goal STOP is what the verification gate is for, absent in reactive_only.
void write_configs(const TempDir& dir) {
  write_text(dir.file("sim_bridge.yaml"),
             "mode: fast\nactuation_s: 0.25\ncamera: {width: 320, height: 240, hfov_deg: 79, min_depth_m: 0.5, "
             "max_depth_m: 5.0, height_m: 0.88}\nrgb_encoding: jpeg\nrgb_delivery: on_request\njpeg_quality: 80\ncache_dir: " +
                 dir.str() + "\nrepublish_s: 0.5\n");
  std::string perception = source_config("perception.yaml");
  const std::string fp_key = "false_positives_per_frame: ";
  const size_t at = perception.find(fp_key);
  if (at == std::string::npos) throw std::runtime_error("perception.yaml has no " + fp_key);
  perception.replace(at, perception.find_first_of(" \n#", at + fp_key.size()) - at, fp_key + "0.0");
  write_text(dir.file("perception.yaml"), perception);
  write_text(dir.file("reactive_base.yaml"), source_config("reactive_base.yaml"));
}

Process start(const TempDir& dir, const std::string& name, int domain) {
  return Process(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/" + name,
                             {"--domain", std::to_string(domain), "--config-dir", dir.str(), "--log-level", "info"},
                             {},
                             dir.file(name + ".log"),
                             dir.file(name + ".log")});
}

class GeneratedBuilding : public ::testing::TestWithParam<GeneratedCase> {};

TEST_P(GeneratedBuilding, ReactiveOnlyFindsTheGoalInAnotherRoom) {
  const int domain = GetParam().domain;
  TempDir dir("generated");
  const building::Building building = sim_bridge::testing::small_generated_building("e2e", GetParam().building_seed);
  const auto episode = episode_needing_exploration(building);
  ASSERT_TRUE(episode) << "the sampler drew no episode with the goal in another room";
  auto path = building::write_building(building, dir.str());
  ASSERT_TRUE(path) << path.error();
  write_configs(dir);

  // The test's participant first: with unicast discovery on loopback, a participant that joins
  // after the services may not be matched by them.
  dds::Participant participant(domain, "generated-building-test");
  dds::Writer<fsnav_msg_EpisodeSpec> specs(participant, topics::kEpisodeSpec);
  dds::Reader<fsnav_msg_EpisodeResult> results(participant, topics::kEpisodeResult);
  dds::Reader<fsnav_msg_Action> actions(participant, topics::kAction);
  Process sim_process = start(dir, "sim_bridge", domain);
  Process base_process = start(dir, "reactive_base", domain);
  const auto logs = [&] {
    return "---- sim_bridge\n" + text_of(dir.file("sim_bridge.log")) + "---- reactive_base\n" +
           text_of(dir.file("reactive_base.log"));
  };
  ASSERT_TRUE(specs.wait_for_readers(2, 20s)) << "sim_bridge and reactive_base never both subscribed\n" << logs();
  ASSERT_TRUE(actions.wait_for_writers(1, 10s)) << "reactive_base never published actions\n" << logs();
  // The two services may not have matched each other yet: no sleep stands in for that. A step
  // the base misses is sent again (republish_s: 0.5 above) and the waits below have deadlines.

  const std::string& episode_id = episode->episode_id;
  dds::Sample<fsnav_msg_EpisodeSpec> spec;
  dds::assign(spec->episode_id, episode_id);
  dds::assign(spec->run_id, "generated-building");
  dds::assign(spec->arm, "reactive_only");
  dds::assign(spec->building, *path);
  dds::assign(spec->goal_category, episode->goal_category);
  spec->floor = episode->floor;
  spec->start = fsnav_msg_OdomPose{episode->start_x, episode->start_y, 0, episode->start_yaw};
  spec->max_steps = kMaxSteps;
  spec->seed = 7;
  spec->ablation.slow_layer = false;
  specs.write(spec);

  std::optional<dds::Sample<fsnav_msg_EpisodeResult>> result;
  const auto until = std::chrono::steady_clock::now() + 300s;  // ends with the result; generous for a loaded machine
  while (!result && std::chrono::steady_clock::now() < until) {
    results.wait(50ms);
    for (auto& r : results.take_all())
      if (episode_id == r.data->episode_id) result = std::move(r.data);
  }
  ASSERT_TRUE(result) << "no result within 120 s\n" << logs();
  const auto& r = **result;
  std::printf("%s: %s from (%.2f, %.2f) in the %s, geodesic %.2f m: success %d, %d steps, SPL %.3f, path %.2f m\n",
              episode_id.c_str(), episode->goal_category.c_str(), episode->start_x, episode->start_y,
              room_of(building, episode->floor, episode->start_x, episode->start_y).c_str(), episode->geodesic_m,
              r.success, r.steps, r.spl, r.path_length_m);
  EXPECT_TRUE(r.success) << "failure class " << static_cast<int>(r.failure_class) << "\n" << logs();
  EXPECT_EQ(r.failure_class, fsnav_msg_FAILURE_NONE);
  EXPECT_GT(r.spl, 0.0);
  EXPECT_LE(r.spl, 1.0);
  EXPECT_LT(r.steps, kMaxSteps);
  EXPECT_NEAR(r.geodesic_m, episode->geodesic_m, 0.05);
  EXPECT_EQ(base_process.stop(), 0) << logs();
  EXPECT_EQ(sim_process.stop(), 0) << logs();
}

INSTANTIATE_TEST_SUITE_P(Seeds, GeneratedBuilding,
                         ::testing::Values(GeneratedCase{4, 176}, GeneratedCase{3, 177}),
                         [](const auto& info) { return "building_seed_" + std::to_string(info.param.building_seed); });

}  // namespace
}  // namespace fsnav::integration
