// The built-in hm3d-like set: every episode has a navigable start and a finite geodesic
// distance to a view point of its goal, and a second call reuses the cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fsnav/building/categories.hpp"
#include "fsnav/episodes/episodes.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/episode_sets.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/navigation.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;
namespace episodes = fsnav::episodes;

namespace {

void expect_all_reachable(const SetInfo& set) {
  const auto episodes = fsnav::episodes::read_episodes(set.episodes_path);
  ASSERT_EQ(static_cast<int>(episodes.size()), set.episode_count);
  std::map<std::string, building::Building> buildings;
  for (const auto& path : set.building_paths) {
    auto b = building::load_building(path);
    ASSERT_TRUE(b) << b.error();
    buildings.emplace(b->name, std::move(*b));
  }
  std::map<std::pair<std::string, std::string>, GoalField> fields;
  for (const auto& e : episodes) {
    const building::Building& b = buildings.at(e.building);
    ASSERT_TRUE(b.floor(e.floor)->navigable_at(e.start_x, e.start_y)) << e.episode_id;
    for (const building::Stair& s : b.stairs)  // a start on a ramp stands part way up, on neither floor
      EXPECT_FALSE((s.lower_floor == e.floor || s.upper_floor == e.floor) && s.contains(e.start_x, e.start_y))
          << e.episode_id << " starts on stair " << s.id;
    auto key = std::make_pair(e.building, e.goal_category);
    if (!fields.count(key)) fields.emplace(key, goal_field(b, e.goal_category));
    const float d = fields.at(key).distance.at_world(e.floor, e.start_x, e.start_y);
    ASSERT_TRUE(std::isfinite(d)) << e.episode_id;
    ASSERT_NEAR(d, e.geodesic_m, 1e-3) << e.episode_id;
  }
}

TEST(SimSets, Hm3dLikeEpisodesAreAllReachable) {
  fsnav::sim_bridge::testing::TempDir cache("sets");
  auto set = make_builtin_set("hm3d-like", cache.str());
  ASSERT_TRUE(set) << set.error();
  EXPECT_EQ(set->building_paths.size(), 20u);
  EXPECT_EQ(set->episode_count, 2000);
  EXPECT_FALSE(set->from_cache);
  for (const auto& [category, n] : set->difficulty.by_category)
    EXPECT_NE(std::find(building::hm3d_categories().begin(), building::hm3d_categories().end(), category), building::hm3d_categories().end());
  EXPECT_EQ(set->difficulty.by_bin.size(), 3u);  // easy, medium and hard episodes all present
  expect_all_reachable(*set);
  // The default cross-floor share (config/sets.yaml, docs/sim.md) holds on the whole set, and
  // every line says whether it is cross-floor, truly.
  const auto episodes = fsnav::episodes::read_episodes(set->episodes_path);
  int cross = 0;
  std::map<std::string, building::Building> buildings;
  for (const auto& path : set->building_paths) {
    auto b = building::load_building(path);
    buildings.emplace(b->name, std::move(*b));
  }
  for (const auto& e : episodes) {
    ASSERT_TRUE(e.cross_floor.has_value()) << e.episode_id;
    EXPECT_EQ(*e.cross_floor, goal_only_on_other_floors(buildings.at(e.building), e.goal_category, e.floor)) << e.episode_id;
    cross += *e.cross_floor ? 1 : 0;
  }
  EXPECT_NEAR(cross / 2000.0, default_set_options("hm3d-like")->cross_floor_share, 0.01);
  EXPECT_EQ(set->difficulty.cross_floor, cross);
  auto again = make_builtin_set("hm3d-like", cache.str());
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->from_cache);
  EXPECT_EQ(again->episode_count, 2000);
}

GeneratorParams generator_params(const std::string& name, uint64_t seed, int floors, double width_m, double depth_m) {
  GeneratorParams p;
  p.name = name;
  p.seed = seed;
  p.floors = floors;
  p.width_m = width_m;
  p.depth_m = depth_m;
  return p;
}

building::Building two_floor_building() { return generate_building(generator_params("xf", 7, 2, 16, 11)); }

int cross_floor_count(const std::vector<episodes::Episode>& episodes) {
  int n = 0;
  for (const auto& e : episodes) n += e.cross_floor.value_or(false) ? 1 : 0;
  return n;
}

TEST(SimSets, SamplerGivesTheAskedCrossFloorEpisodesDeterministically) {
  const building::Building b = two_floor_building();
  const auto asked = sample_episodes(b, building::hm3d_categories(), 60, 11, 24);
  ASSERT_EQ(asked.size(), 60u);
  EXPECT_EQ(cross_floor_count(asked), 24);  // 40 % asked, 40 % given
  for (const auto& e : asked) {
    EXPECT_EQ(*e.cross_floor, goal_only_on_other_floors(b, e.goal_category, e.floor)) << e.episode_id;
    EXPECT_TRUE(std::isfinite(e.geodesic_m) && e.geodesic_m >= 1.0) << e.episode_id;
  }
  const auto again = sample_episodes(b, building::hm3d_categories(), 60, 11, 24);
  ASSERT_EQ(again.size(), asked.size());
  for (size_t i = 0; i < asked.size(); ++i) EXPECT_EQ(to_json_line(again[i]), to_json_line(asked[i]));
  EXPECT_EQ(cross_floor_count(sample_episodes(b, building::hm3d_categories(), 60, 11, 0)), 0);
}

TEST(SimSets, MalformedCrossFloorShareIsRefusedNamingKeyAndValue) {
  for (const std::string value : {"1.5", "-0.1", "lots"}) {
    const auto config = fsnav::Config::parse("hm3d-like:\n  cross_floor_share: " + value + "\n", "sets.yaml");
    try {
      load_set_options(config, "hm3d-like");
      FAIL() << value << " was accepted";
    } catch (const fsnav::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("sets.yaml: key 'hm3d-like.cross_floor_share' = '" + value + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(value == "lots" ? "expected a number" : "allowed range is [0, 1]"), std::string::npos) << what;
    }
  }
  const auto typo = fsnav::Config::parse("hm3d-like:\n  cross_floor_rate: 0.2\n", "sets.yaml");
  EXPECT_THROW(load_set_options(typo, "hm3d-like"), fsnav::ConfigError);
  const auto given = load_set_options(fsnav::Config::parse("mp3d-like:\n  cross_floor_share: 0.25\n", "s.yaml"), "mp3d-like");
  EXPECT_DOUBLE_EQ(given.cross_floor_share, 0.25);
  EXPECT_DOUBLE_EQ(load_set_options(fsnav::Config::parse("{}", "s.yaml"), "hm3d-like").cross_floor_share,
                   default_set_options("hm3d-like")->cross_floor_share);
}

TEST(SimSets, ShareAboveTheMultiFloorEpisodesIsRefusedBeforeGenerating) {
  fsnav::sim_bridge::testing::TempDir cache("sets-refused");
  SetOptions options;
  options.cross_floor_share = 0.9;
  options.source = "sets.yaml";
  auto set = make_builtin_set("hm3d-like", cache.str(), options);
  ASSERT_FALSE(set);
  EXPECT_NE(set.error().find("sets.yaml: key 'hm3d-like.cross_floor_share' = '0.9': allowed range is [0, 0.55]"),
            std::string::npos)
      << set.error();
  EXPECT_FALSE(std::filesystem::exists(cache.str() + "/hm3d-like"));
}

TEST(SimSets, ShippedSetsConfigHoldsTheDocumentedDefaults) {
  const auto config = fsnav::Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/sets.yaml");
  for (const auto& name : builtin_set_names())
    EXPECT_DOUBLE_EQ(load_set_options(config, name).cross_floor_share, default_set_options(name)->cross_floor_share) << name;
}

// A cached copy's manifest of this version with a malformed field: the error names the file and
// the field (each case alone), and the copy is not silently used.
TEST(SimSets, MalformedManifestIsRefusedNamingTheField) {
  const std::string share = std::to_string(default_set_options("hm3d-like")->cross_floor_share);
  const std::string head = R"({"set": "hm3d-like", "version": 4, )";
  const std::vector<std::pair<std::string, std::string>> cases{
      {head + R"("cross_floor_share": "0.2", "buildings": []})", "field 'cross_floor_share' must be a number"},
      {head + R"("cross_floor_share": )" + share + R"(})", "field 'buildings' is missing"},
      {head + R"("cross_floor_share": )" + share + R"(, "buildings": [{"name": "b", "file": 3, "floors": 1}]})",
       "field 'buildings[0].file' must be a non-empty string, got 3"},
      {head + R"("cross_floor_share": )" + share + R"(, "buildings": [{"name": "b", "file": "b.json", "floors": 0}]})",
       "field 'buildings[0].floors' must lie in [1, 99]"},
      {R"({"set": 7, "version": 4})", "field 'set' must be a non-empty string"},
  };
  for (const auto& [manifest, problem] : cases) {
    fsnav::sim_bridge::testing::TempDir cache("sets-manifest");
    std::filesystem::create_directories(cache.str() + "/hm3d-like");
    std::ofstream(cache.str() + "/hm3d-like/set.json") << manifest;
    auto set = make_builtin_set("hm3d-like", cache.str());
    ASSERT_FALSE(set) << manifest;
    EXPECT_NE(set.error().find(cache.str() + "/hm3d-like/set.json: " + problem), std::string::npos) << set.error();
    EXPECT_NE(set.error().find("delete " + cache.str() + "/hm3d-like"), std::string::npos) << set.error();
  }
}

TEST(SimSets, UnknownSetIsRefused) {
  auto set = make_builtin_set("gibson-like", "/tmp");
  ASSERT_FALSE(set);
  EXPECT_NE(set.error().find("allowed are hm3d-like, mp3d-like"), std::string::npos);
}

TEST(SimGenerator, SameSeedSameBuildingAndMultiFloorStairsConnect) {
  const GeneratorParams p = generator_params("g", 99, 3, 22, 14);
  const building::Building a = generate_building(p), b = generate_building(p);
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
