// Floor changes end to end: sim_bridge and reactive_base as real processes (DDS domains
// 180, 186, 187, 188), reactive_only (no gate, no deliberator), on small buildings made here: an
// 8 × 3.2 m hall per floor joined by 45° ramps, the goal (a TV on a far wall) on one floor only.
//   - climbing: from the ground floor to the TV upstairs (see the stairs, climb them, STOP);
//   - descending: from upstairs to the TV downstairs (a stair down is seen as an opening in
//     the floor, its points below the floor);
//   - a floor with frontiers left: the ground floor has a hall behind glass, seen, never reached;
//     the floor stalls by its gain and the base takes the stairs to the TV upstairs;
//   - a floor left and returned to: three floors, from the middle one (started by the foot of
//     its stair up, facing away), the TV on the ground floor. The middle floor's stair up is the
//     one the robot takes first; the top floor has nothing,
//     so it comes back down by the passage it came up by and goes on down.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "fsnav/building/building.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "sim_fixtures.hpp"

using namespace std::chrono_literals;
using namespace fsnav;
using fsnav::sim_bridge::testing::TempDir;

namespace {

constexpr int kMaxSteps = 400;
constexpr double kRes = 0.05;
constexpr int kMarginCells = 4;  // the navigable mask keeps 0.2 m from walls and furniture
const char* const kLogLevel = "warn";

struct Rect {
  double x0, y0, x1, y1;
};

void fill(building::Mask& m, const Rect& r, uint8_t v) {
  for (int row = 0; row < m.rows; ++row)
    for (int col = 0; col < m.cols; ++col) {
      const double x = (col + 0.5) * kRes, y = (row + 0.5) * kRes;
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) m.at(row, col) = v;
    }
}

// A 1 m wide ramp along x rising from `bottom_x` to `top_x` at y = `y`, with a railing on
// the side `railing_y` (a wall 0.1 m thick from the ramp's edge): its lower floor closes its top
// end, its upper floor its bottom end.
struct Ramp {
  int lower;
  double bottom_x, top_x, y, railing_y;
};

Rect ramp_footprint(const Ramp& r) {
  return Rect{std::min(r.bottom_x, r.top_x), r.y - 0.5, std::max(r.bottom_x, r.top_x), r.y + 0.5};
}

// Walls on `floor` for the ramps it has: the railing, and the end the floor closes.
void add_ramp_walls(building::Floor& floor, const std::vector<Ramp>& ramps) {
  for (const Ramp& r : ramps) {
    const bool lower = floor.index == r.lower, upper = floor.index == r.lower + 1;
    if (!lower && !upper) continue;
    const Rect f = ramp_footprint(r);
    const double ry0 = r.railing_y > r.y ? f.y1 : f.y0 - 0.1;
    fill(floor.solid, Rect{f.x0, ry0, f.x1, ry0 + 0.1}, 1);
    const double closed_x = lower ? r.top_x : r.bottom_x;  // the lower floor closes the top, the upper the bottom
    const bool at_low_x = closed_x <= std::min(r.bottom_x, r.top_x) + 1e-9;
    const double wx0 = at_low_x ? closed_x - 0.1 : closed_x;
    fill(floor.solid, Rect{wx0, std::min(f.y0, ry0), wx0 + 0.1, std::max(f.y1, ry0 + 0.1)}, 1);
  }
}

// `floors` halls of 8 × 3.2 m stacked 3 m apart, joined by `ramps`, with a TV against the east
// wall of `tv_floor`. With `glass_hall_m` > 0 the ground floor has a second hall that deep
// north of the first, behind a pane of glass along the first hall's north wall: the camera
// sees the second hall's floor, the robot cannot get there (it is not navigable, and no door
// leads there), so its frontiers stay until the episode ends.
building::Building stacked_halls(int floors, const std::vector<Ramp>& ramps, int tv_floor, double glass_hall_m = 0) {
  building::Building b;
  b.name = "halls" + std::to_string(floors) + "f";
  b.source = "test_floor_change";
  b.license = "test data";
  b.resolution_m = kRes;
  b.wall_height_m = 2.5;
  const int rows = 64 + static_cast<int>(std::lround(glass_hall_m / kRes)), cols = 160;  // (3.2 m + glass hall) × 8 m
  const double depth_m = rows * kRes;
  for (int f = 0; f < floors; ++f) {
    building::Floor floor;
    floor.index = f;
    floor.elevation_m = 3.0 * f;
    floor.grid = GridTransform{0.0, 0.0, kRes};
    floor.solid = building::make_mask(rows, cols, 0);
    for (const Rect& wall : {Rect{0, 0, 8, 0.1}, Rect{0, depth_m - 0.1, 8, depth_m}, Rect{0, 0, 0.1, depth_m},
                             Rect{7.9, 0, 8, depth_m}})
      fill(floor.solid, wall, 1);
    // The first hall's north wall: solid upstairs, glass on the ground floor (added below).
    if (f > 0 || glass_hall_m <= 0) fill(floor.solid, Rect{0, 3.1, 8, 3.2}, 1);
    if (f > 0 && glass_hall_m > 0) fill(floor.solid, Rect{0, 3.2, 8, depth_m}, 1);
    add_ramp_walls(floor, ramps);
    floor.rooms = building::make_mask(rows, cols, 0);
    floor.room_types = {"none"};
    b.floors.push_back(std::move(floor));
  }
  b.objects.push_back({1, "tv_monitor", tv_floor, 7.65, 1.6, 7.9, 2.6, 0.5, 1.2});
  int id = 1;
  for (const Ramp& r : ramps) b.stairs.push_back({id++, r.lower, r.lower + 1, r.bottom_x, r.y, r.top_x, r.y, 1.0});
  for (building::Floor& floor : b.floors) {
    floor.navigable = building::make_mask(rows, cols, 0);
    for (int row = 0; row < rows; ++row)
      for (int col = 0; col < cols; ++col) {
        bool clear = true;
        for (int dr = -kMarginCells; dr <= kMarginCells && clear; ++dr)
          for (int dc = -kMarginCells; dc <= kMarginCells && clear; ++dc) {
            const int r = row + dr, c = col + dc;
            if (!floor.solid.inside(r, c) || floor.solid.at(r, c)) clear = false;
            for (const auto& o : b.objects) {
              const double x = (c + 0.5) * kRes, y = (r + 0.5) * kRes;
              if (o.floor == floor.index && x >= o.x_min && x <= o.x_max && y >= o.y_min && y <= o.y_max) clear = false;
            }
          }
        const double y = (row + 0.5) * kRes;
        const bool behind_glass = floor.index == 0 && glass_hall_m > 0 && y >= 3.1 - kMarginCells * kRes;
        floor.navigable.at(row, col) = clear && !behind_glass ? 1 : 0;
      }
  }
  building::derive_masks(b);
  return b;
}

// The first test's ramp: from its bottom (4.5, 0.6) up to its top (1.5, 0.6), railing on its north side.
const Ramp kSouthRamp{0, 4.5, 1.5, 0.6, 1.15};
// The three-floor building's second ramp, floor 1 to 2: from (3.5, 2.6) up to (6.5, 2.6) along the north wall, railing south.
const Ramp kNorthRamp{1, 3.5, 6.5, 2.6, 2.05};

std::string sim_config(const std::string& cache_dir) {
  return "mode: fast\nactuation_s: 0.25\ncamera: {width: 320, height: 240, hfov_deg: 79, min_depth_m: 0.5, "
         "max_depth_m: 5.0, height_m: 0.88}\nrgb_encoding: jpeg\nrgb_delivery: on_request\njpeg_quality: 80\ncache_dir: " +
         cache_dir + "\nrepublish_s: 0.5\n";
}

void copy_config(const TempDir& dir, const std::string& name) {
  auto text = read_file(std::string(FSNAV_SOURCE_DIR) + "/config/" + name);
  ASSERT_TRUE(text) << name;
  ASSERT_TRUE(write_file(dir.file(name), *text)) << name;
}

struct FloorEpisode {
  std::optional<fsnav_msg_EpisodeResult> result;
  std::vector<long> floors;  // the sim's floor of each observation, consecutive repeats dropped
  long last_step = -1;
  fsnav_msg_OdomPose last_pose{};
};

// One reactive_only episode of sim_bridge and reactive_base as processes on `domain`.
FloorEpisode run_episode(int domain, const building::Building& building, long start_floor, const fsnav_msg_OdomPose& start,
                         long max_steps = kMaxSteps) {
  FloorEpisode episode;
  TempDir dir("floors");
  auto path = building::write_building(building, dir.str());
  EXPECT_TRUE(path) << path.error();
  if (!path) return episode;
  sim_bridge::testing::write_text(dir.file("sim_bridge.yaml"), sim_config(dir.str()));
  // Without detector false positives: a false goal STOP on the wrong floor is the gate's problem
  // (absent in reactive_only), not what these tests are about.
  auto perception = read_file(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml");
  EXPECT_TRUE(perception);
  if (!perception) return episode;
  std::string perception_yaml(perception->begin(), perception->end());
  const std::string fp_key = "false_positives_per_frame: ";
  const size_t fp_at = perception_yaml.find(fp_key);
  EXPECT_NE(fp_at, std::string::npos);
  perception_yaml.replace(fp_at, perception_yaml.find_first_of(" \n#", fp_at + fp_key.size()) - fp_at, fp_key + "0.0");
  sim_bridge::testing::write_text(dir.file("perception.yaml"), perception_yaml);
  copy_config(dir, "reactive_base.yaml");

  const std::vector<std::string> common{"--domain", std::to_string(domain), "--config-dir", dir.str(), "--log-level",
                                        kLogLevel};
  Process sim_process(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/sim_bridge", common});
  Process base_process(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/reactive_base", common});

  dds::Participant participant(domain, "floor-change-test");
  dds::Writer<fsnav_msg_EpisodeSpec> specs(participant, topics::kEpisodeSpec);
  dds::Reader<fsnav_msg_Observation> observations(participant, topics::kObservation);
  dds::Reader<fsnav_msg_EpisodeResult> results(participant, topics::kEpisodeResult);
  dds::Reader<fsnav_msg_Action> actions(participant, topics::kAction);
  EXPECT_TRUE(specs.wait_for_readers(2, 20s)) << "sim_bridge and reactive_base never both subscribed";
  EXPECT_TRUE(observations.wait_for_writers(1, 10s));
  EXPECT_TRUE(actions.wait_for_writers(1, 10s)) << "reactive_base never published actions";
  // The two services may not have matched each other yet: no sleep stands in for that. A step
  // the base misses is sent again (republish_s: 0.5 above) and the waits below have deadlines.

  dds::Sample<fsnav_msg_EpisodeSpec> spec;
  dds::assign(spec->episode_id, "floors:0");
  dds::assign(spec->run_id, "floor-change");
  dds::assign(spec->arm, "reactive_only");
  dds::assign(spec->building, *path);
  dds::assign(spec->goal_category, "tv_monitor");
  spec->floor = start_floor;
  spec->start = start;
  spec->max_steps = max_steps;
  spec->seed = 7;
  spec->ablation.slow_layer = false;
  specs.write(spec);

  const auto until = std::chrono::steady_clock::now() + 300s;  // ends with the result; generous for a loaded machine
  while (!episode.result && std::chrono::steady_clock::now() < until) {
    results.wait(20ms);
    for (auto& r : observations.take_all()) {
      if (std::string("floors:0") != r.data->episode_id) continue;
      if (episode.floors.empty() || episode.floors.back() != r.data->floor) episode.floors.push_back(r.data->floor);
      if (r.data->step > episode.last_step) episode.last_step = r.data->step, episode.last_pose = r.data->pose;
    }
    for (auto& r : results.take_all())
      if (std::string("floors:0") == r.data->episode_id) episode.result = *r.data;
  }
  EXPECT_EQ(base_process.stop(), 0);
  EXPECT_EQ(sim_process.stop(), 0);
  return episode;
}

std::string describe(const FloorEpisode& e) {
  std::string floors;
  for (long f : e.floors) floors += (floors.empty() ? "" : " ") + std::to_string(f);
  const auto& p = e.last_pose;
  std::string text = "floors visited: " + floors + "; last pose (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                     ", z " + std::to_string(p.z) + ")";
  if (e.result) {
    text += "; " + std::to_string(e.result->steps) + " steps, failure class " +
            std::to_string(static_cast<int>(e.result->failure_class));
  }
  return text;
}

TEST(SimFloorChange, ReactiveBaseClimbsToAGoalOnlyUpstairs) {
  const FloorEpisode e = run_episode(180, stacked_halls(2, {kSouthRamp}, 1), 0, fsnav_msg_OdomPose{6.5, 2.2, 0, M_PI});
  ASSERT_TRUE(e.result) << "no result; " << describe(e);
  EXPECT_EQ(e.floors, (std::vector<long>{0, 1})) << describe(e);
  EXPECT_TRUE(e.result->success) << describe(e);
  EXPECT_GT(e.result->geodesic_m, 0);
}

// Frontiers are left on the ground floor for the whole episode (behind the glass): the floor
// stalls by its gain, the base takes the stairs and finds the TV upstairs.
TEST(SimFloorChange, ReactiveBaseLeavesAFloorWithFrontiersLeftForAGoalUpstairs) {
  const FloorEpisode e =
      run_episode(188, stacked_halls(2, {kSouthRamp}, 1, 6.0), 0, fsnav_msg_OdomPose{6.5, 2.2, 0, M_PI});
  ASSERT_TRUE(e.result) << "no result; " << describe(e);
  EXPECT_EQ(e.floors, (std::vector<long>{0, 1})) << describe(e);
  EXPECT_TRUE(e.result->success) << describe(e);
}

// Started upstairs, the robot finds the stair down by the stairwell it sees through the opening
// (a level camera's rays pass over a 45° ramp's treads to the stairwell's walls below the floor,
// which the detector sees as the stair), takes it and finds the TV on the ground floor. It fails
// when the stairwell renders as wall: the robot exhausts the upper hall and STOPs at the edge.
TEST(SimFloorChange, ReactiveBaseDescendsToAGoalOnlyDownstairs) {
  const FloorEpisode e = run_episode(186, stacked_halls(2, {kSouthRamp}, 0), 1, fsnav_msg_OdomPose{6.5, 2.2, 3.0, M_PI});
  ASSERT_TRUE(e.result) << "no result; " << describe(e);
  EXPECT_EQ(e.floors, (std::vector<long>{1, 0})) << describe(e);
  EXPECT_TRUE(e.result->success) << describe(e);
}

// Started on the middle floor facing the foot of the stair up, with the stair down 2 m off
// behind, the robot goes up first, finds the top floor empty, comes back down through the
// middle floor and on to the TV on the ground floor. (Until session 19 it started at (2.5, 2.6)
// facing away; with the planner's band widened past the body and frontiers ranked by the walk,
// from there it took the stair down first and never saw the top floor. The start is sensitive:
// 0.1 m off it the robot may take the stair down first.)
TEST(SimFloorChange, AFloorLeftIsReturnedToWhenTheFloorAboveHasNothing) {
  const FloorEpisode e =
      run_episode(187, stacked_halls(3, {kSouthRamp, kNorthRamp}, 0), 1, fsnav_msg_OdomPose{3.0, 2.7, 3.0, 0.0}, 500);
  ASSERT_TRUE(e.result) << "no result; " << describe(e);
  EXPECT_EQ(e.floors, (std::vector<long>{1, 2, 1, 0})) << describe(e);
  EXPECT_TRUE(e.result->success) << describe(e);
}

}  // namespace
