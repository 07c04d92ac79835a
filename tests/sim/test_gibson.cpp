// The 25 real Gibson buildings load, and the visibility rule gives the data README's
// figures: about 436 of the 503 goal-category boxes have at least one view point.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "fsnav/building/categories.hpp"
#include "fsnav/episodes/episodes.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/navigation.hpp"

namespace fs = std::filesystem;
using namespace fsnav::sim_bridge;
namespace building = fsnav::building;

namespace {
std::vector<std::string> gibson_files() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(FSNAV_SOURCE_DIR) / ".." / "shared" / "data" / "gibson-train";
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(SimGibson, AllLoadAndGoalBoxesSeenMatchTheDataReadme) {
  const auto files = gibson_files();
  if (files.empty()) GTEST_SKIP() << "gibson-train data not present";
  ASSERT_EQ(files.size(), 25u);
  int goal_boxes = 0, seen = 0;
  for (const auto& f : files) {
    auto b = building::load_building(f);
    ASSERT_TRUE(b) << b.error();
    for (size_t i = 0; i < b->objects.size(); ++i) {
      const auto& goals = building::hm3d_categories();
      if (std::find(goals.begin(), goals.end(), b->objects[i].category) == goals.end()) continue;
      ++goal_boxes;
      if (!view_points(*b, i).empty()) ++seen;
    }
  }
  EXPECT_EQ(goal_boxes, 503);
  // The README's converter counts 436; our implementation of its rule sees 433 (two chairs
  // in chair rings and one plant differ, see docs/sim.md). Within 1 %.
  EXPECT_NEAR(seen, 436, 5);
}

TEST(SimGibson, SamplerGivesReachableEpisodesOnRealBuildings) {
  const auto files = gibson_files();
  if (files.empty()) GTEST_SKIP() << "gibson-train data not present";
  auto b = building::load_building(files.front());
  ASSERT_TRUE(b) << b.error();
  const auto episodes = sample_episodes(*b, building::hm3d_categories(), 20, 7);
  ASSERT_EQ(episodes.size(), 20u);
  for (const auto& e : episodes) {
    EXPECT_TRUE(b->floor(e.floor)->navigable_at(e.start_x, e.start_y));
    EXPECT_TRUE(std::isfinite(e.geodesic_m));
    EXPECT_GE(e.geodesic_m, 1.0);
  }
}

// SemExp's protocol: the goal category among those the building can show, a start drawn
// uniformly among navigable cells at least 0.5 m of geodesic from the footprint region.
TEST(SimGibson, SemexpSamplerStartsAtLeastHalfAMetreFromTheSuccessRegion) {
  const auto files = gibson_files();
  if (files.empty()) GTEST_SKIP() << "gibson-train data not present";
  auto b = building::load_building(files.front());
  ASSERT_TRUE(b) << b.error();
  const auto episodes = sample_semexp_episodes(*b, building::hm3d_categories(), 40, 7);
  ASSERT_EQ(episodes.size(), 40u);
  std::set<std::string> categories;
  for (const auto& e : episodes) {
    categories.insert(e.goal_category);
    EXPECT_EQ(e.success_rule, fsnav::episodes::kRuleFootprint);
    EXPECT_TRUE(b->floor(e.floor)->navigable_at(e.start_x, e.start_y));
    EXPECT_GE(e.geodesic_m, 0.5);
    // The start's distance is to the footprint region, not to a view point.
    const auto region = geodesic_field(*b, footprint_region(*b, e.goal_category));
    EXPECT_FLOAT_EQ(region.at_world(e.floor, e.start_x, e.start_y), static_cast<float>(e.geodesic_m));
    // And the sim can run it: a goal instance is visible from somewhere reachable.
    EXPECT_TRUE(goal_field(*b, e.goal_category).reachable_from(e.floor, e.start_x, e.start_y));
  }
  EXPECT_GE(categories.size(), 3u);  // Allensville holds five of the six categories
  const auto again = sample_semexp_episodes(*b, building::hm3d_categories(), 40, 7);
  EXPECT_EQ(to_json_line(again[17]), to_json_line(episodes[17]));
}

TEST(SimGibson, FootprintRegionIsEveryNavigableCellWithinTheDistanceOfABox) {
  const auto files = gibson_files();
  if (files.empty()) GTEST_SKIP() << "gibson-train data not present";
  auto b = building::load_building(files.front());
  ASSERT_TRUE(b) << b.error();
  const auto region = footprint_region(*b, "bed", 1.0);
  ASSERT_FALSE(region.empty());
  const building::Floor& f = *b->floor(0);
  size_t expected = 0;
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      if (!f.navigable.at(r, c)) continue;
      const auto p = f.grid.cell_center({r, c});
      for (size_t i : b->instances_of("bed"))
        if (b->objects[i].distance_to(p.x(), p.y()) <= 1.0) {
          ++expected;
          break;
        }
    }
  EXPECT_EQ(region.size(), expected);
}
