// The built-in hm3d-like set: every episode has a navigable start and a finite geodesic
// distance to a view point of its goal, and a second call reuses the cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "fsnav/sim/categories.hpp"
#include "fsnav/sim/episodes.hpp"
#include "fsnav/sim/generator.hpp"
#include "fsnav/sim/navigation.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim;

namespace {

void expect_all_reachable(const SetInfo& set) {
  auto episodes = load_episodes(set.episodes_path);
  ASSERT_TRUE(episodes) << episodes.error();
  ASSERT_EQ(static_cast<int>(episodes->size()), set.episode_count);
  std::map<std::string, Building> buildings;
  for (const auto& path : set.building_paths) {
    auto b = load_building(path);
    ASSERT_TRUE(b) << b.error();
    buildings.emplace(b->name, std::move(*b));
  }
  std::map<std::pair<std::string, std::string>, GoalField> fields;
  for (const auto& e : *episodes) {
    const Building& b = buildings.at(e.building);
    ASSERT_TRUE(b.floor(e.floor)->navigable_at(e.start_x, e.start_y)) << e.episode_id;
    auto key = std::make_pair(e.building, e.goal_category);
    if (!fields.count(key)) fields.emplace(key, goal_field(b, e.goal_category));
    const float d = fields.at(key).distance.at_world(e.floor, e.start_x, e.start_y);
    ASSERT_TRUE(std::isfinite(d)) << e.episode_id;
    ASSERT_NEAR(d, e.geodesic_m, 1e-3) << e.episode_id;
  }
}

TEST(SimSets, Hm3dLikeEpisodesAreAllReachable) {
  fsnav::sim::testing::TempDir cache("sets");
  auto set = make_builtin_set("hm3d-like", cache.str());
  ASSERT_TRUE(set) << set.error();
  EXPECT_EQ(set->building_paths.size(), 20u);
  EXPECT_EQ(set->episode_count, 2000);
  EXPECT_FALSE(set->from_cache);
  for (const auto& [category, n] : set->difficulty.by_category)
    EXPECT_NE(std::find(hm3d_categories().begin(), hm3d_categories().end(), category), hm3d_categories().end());
  EXPECT_EQ(set->difficulty.by_bin.size(), 3u);  // easy, medium and hard episodes all present
  expect_all_reachable(*set);
  auto again = make_builtin_set("hm3d-like", cache.str());
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->from_cache);
  EXPECT_EQ(again->episode_count, 2000);
}

TEST(SimSets, UnknownSetIsRefused) {
  auto set = make_builtin_set("gibson-like", "/tmp");
  ASSERT_FALSE(set);
  EXPECT_NE(set.error().find("allowed are hm3d-like, mp3d-like"), std::string::npos);
}

TEST(SimGenerator, SameSeedSameBuildingAndMultiFloorStairsConnect) {
  GeneratorParams p;
  p.name = "g";
  p.seed = 99;
  p.floors = 3;
  p.width_m = 22;
  p.depth_m = 14;
  const Building a = generate_building(p), b = generate_building(p);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t f = 0; f < a.floors.size(); ++f) EXPECT_EQ(a.floors[f].navigable.cells, b.floors[f].navigable.cells);
  ASSERT_EQ(a.floors.size(), 3u);
  ASSERT_EQ(a.stairs.size(), 2u);
  // Every floor is reachable from floor 0 through the ramps.
  const auto& f0 = a.floors[0];
  for (int r = 0; r < f0.rows(); ++r)
    for (int c = 0; c < f0.cols(); ++c)
      if (f0.navigable.at(r, c)) {
        const DistanceField d = geodesic_field(a, {{0, {r, c}}});
        for (const auto& f : a.floors) {
          bool any = false;
          for (int rr = 0; rr < f.rows() && !any; ++rr)
            for (int cc = 0; cc < f.cols() && !any; ++cc) any = std::isfinite(d.at(f.index, {rr, cc}));
          EXPECT_TRUE(any) << "floor " << f.index;
        }
        return;
      }
  FAIL() << "no navigable cell on floor 0";
}

TEST(SimGenerator, OutOfRangeParametersAreRefused) {
  GeneratorParams p;
  p.floors = 4;
  EXPECT_THROW(generate_building(p), std::invalid_argument);
}

}  // namespace
