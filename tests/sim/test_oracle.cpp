// The simulated-VLM oracle's sight questions (docs/oracle.md): what a view can show is
// decided by ray casting in the building, walls and tall furniture in between hide a point.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fsnav/sim_bridge/running_episode.hpp"
#include "fsnav/sim_bridge/oracle.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;
using namespace fsnav::sim_bridge::testing;

namespace {

// A 6 × 3 m room split at x = 3 by a wall with a gap at its top (y 2.5–2.85), a low bed at the
// far end (the episode's goal) and, on the near side, a wardrobe and a low table.
building::Building split_room() {
  building::Building b = box_room(6.0, 3.0, 2);
  building::Floor& f = b.floors[0];
  for (int r = 0; r < f.rows(); ++r) {
    if (r >= 50 && r <= 56) continue;  // the gap
    for (int c = 59; c <= 60; ++c) f.solid.at(r, c) = 1, f.navigable.at(r, c) = 0;
  }
  b.objects.push_back({1, "bed", 0, 5.0, 0.1, 5.9, 1.0, 0.0, 0.6});
  b.objects.push_back({2, "wardrobe", 0, 1.8, 1.0, 2.0, 1.75, 0.0, 2.0});
  b.objects.push_back({3, "table", 0, 1.8, 0.6, 2.0, 0.9, 0.0, 0.5});
  for (const building::ObjectBox& o : b.objects) {
    const fsnav::Cell lo = f.grid.world_to_cell(o.x_min, o.y_min), hi = f.grid.world_to_cell(o.x_max, o.y_max);
    for (int r = lo.row; r <= hi.row; ++r)
      for (int c = lo.col; c <= hi.col; ++c) f.navigable.at(r, c) = 0;
  }
  building::derive_masks(b);
  return b;
}

CameraParams small_camera() {
  CameraParams camera;
  camera.width = 64, camera.height = 48;
  return camera;
}

class OracleSight : public ::testing::Test {
 protected:
  void SetUp() override {
    auto started = Episode::start(building_, renderer_, perception_, {"e", "bed", 0, 1.0, 0.5, 0.0, 500, 1});
    ASSERT_TRUE(started) << started.error();
    episode_ = std::move(*started);
  }

  // in_sight of each target from a camera at (x, y).
  std::vector<bool> in_sight(double x, double y, std::vector<std::pair<double, double>> targets) {
    OracleQuestion q;
    q.kind = fsnav_msg_ORACLE_LINE_OF_SIGHT;
    q.x = x, q.y = y;
    q.targets = std::move(targets);
    const OracleAnswer a = answer_oracle(*episode_, q);
    EXPECT_TRUE(a.ok) << a.json;
    return nlohmann::json::parse(a.json).at("in_sight").get<std::vector<bool>>();
  }

  building::Building building_ = split_room();
  Renderer renderer_{building_, small_camera()};
  Perception perception_{PerceptionParams{}};
  std::unique_ptr<Episode> episode_;
};

}  // namespace

TEST_F(OracleSight, AWallBetweenHidesThePointAnOpenViewShowsIt) {
  const auto seen = in_sight(1.0, 0.5, {{4.5, 0.5}, {2.5, 0.3}, {4.5, 2.7}});
  EXPECT_EQ(seen, (std::vector<bool>{false, true, false})) << "behind the wall / same side / behind the wall";
  // Through the gap in the wall the far side is in sight.
  EXPECT_EQ(in_sight(1.0, 2.7, {{4.5, 2.7}}), std::vector<bool>{true});
}

TEST_F(OracleSight, TallFurnitureHidesLowFurnitureDoesNot) {
  EXPECT_EQ(in_sight(1.0, 1.35, {{2.5, 1.35}}), std::vector<bool>{false}) << "a 2 m wardrobe in between";
  EXPECT_EQ(in_sight(1.0, 0.75, {{2.5, 0.75}}), std::vector<bool>{true}) << "a 0.5 m table is below the camera";
}

TEST_F(OracleSight, APointOnTheEdgeOfAWallIsStillInSight) {
  // A frontier point estimated 5 cm into the wall's face (x 2.95–3.05) is not hidden by it.
  EXPECT_EQ(in_sight(1.0, 0.5, {{2.97, 0.5}}), std::vector<bool>{true});
  EXPECT_EQ(in_sight(1.0, 0.5, {}), std::vector<bool>{});
}

// A kind the IDL does not define (a malformed OracleQuery) is answered with an error, not a guess.
TEST_F(OracleSight, AnUnknownKindIsAnError) {
  OracleQuestion q;
  q.kind = static_cast<fsnav::OracleKind>(fsnav_msg_ORACLE_LINE_OF_SIGHT + 7);
  const OracleAnswer a = answer_oracle(*episode_, q);
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.json.find("unknown oracle kind"), std::string::npos) << a.json;
}

// Rescan's passage question casts its rays by the same rule: a view facing a wardrobe does
// not see the unexplored floor behind it.
TEST_F(OracleSight, KeyframePassageDoesNotSeeThroughTallFurniture) {
  OracleQuestion q;
  q.kind = fsnav_msg_ORACLE_KEYFRAME_PASSAGE;
  q.x = 1.6, q.y = 1.35, q.yaw = 0.0;  // 0.2 m in front of the wardrobe, facing it
  const OracleAnswer a = answer_oracle(*episode_, q);
  ASSERT_TRUE(a.ok) << a.json;
  const auto answer = nlohmann::json::parse(a.json);
  if (answer["shows_passage"].get<bool>()) {
    EXPECT_LT(answer["passage_x"].get<double>(), 1.8) << "the passage lies behind the wardrobe: " << a.json;
  }
}
