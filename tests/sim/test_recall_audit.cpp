// RecallAudit: the sim counts the keyframes memory RETRIEVE replies recalled and those whose
// pose sees the query point (field of view, range, the building's line of sight), per episode.
#include <gtest/gtest.h>

#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/recall_audit.hpp"
#include "sim_fixtures.hpp"

namespace fsnav::sim_bridge {
namespace {

// A 6 × 3 m room with a wall at x = 2.95..3.05 m (a one-cell-thick wall of two 5 cm cells).
building::Building walled_room() {
  building::Building b = testing::box_room(6.0, 3.0, 2);
  building::Floor& f = b.floors[0];
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 59; c <= 60; ++c) f.solid.at(r, c) = 1, f.navigable.at(r, c) = 0;
  building::derive_masks(b);
  return b;
}

dds::Sample<fsnav_msg_MemoryQuery> retrieve(const std::string& episode, const std::string& request, double x, double y) {
  dds::Sample<fsnav_msg_MemoryQuery> q;
  dds::assign(q->request_id, request);
  dds::assign(q->episode_id, episode);
  q->kind = fsnav_msg_MEMORY_RETRIEVE;
  q->x = x;
  q->y = y;
  return q;
}

// A reply recalling keyframes at the given poses (facing +x).
dds::Sample<fsnav_msg_MemoryReply> reply(const std::string& request, const std::vector<std::pair<double, double>>& at) {
  dds::Sample<fsnav_msg_MemoryReply> r;
  dds::assign(r->request_id, request);
  dds::resize_sequence(r->keyframes, at.size());
  for (size_t i = 0; i < at.size(); ++i) r->keyframes._buffer[i].pose = fsnav_msg_OdomPose{at[i].first, at[i].second, 0, 0};
  return r;
}

TEST(RecallAudit, CountsTheRecalledViewsAndThoseThatSeeTheirPoint) {
  const building::Building b = walled_room();
  RecallAudit audit(79.0 * M_PI / 180.0, 5.0);
  audit.start("ep");
  audit.on_query(*retrieve("ep", "q1", 4.5, 1.5));
  // One view behind the wall, one beyond it facing the point.
  audit.on_reply(*reply("q1", {{1.0, 1.5}, {3.5, 1.5}}), b);
  EXPECT_EQ(audit.counts().views, 2u);
  EXPECT_EQ(audit.counts().views_in_sight, 1u) << "the view behind the wall does not show the point";
  audit.on_reply(*reply("q1", {{3.5, 1.5}}), b);
  EXPECT_EQ(audit.counts().views, 2u) << "a reply is judged once";
  audit.on_query(*retrieve("other", "q2", 4.5, 1.5));
  audit.on_reply(*reply("q2", {{3.5, 1.5}}), b);
  EXPECT_EQ(audit.counts().views, 2u) << "a query of another episode is not counted";
  audit.start("ep2");
  EXPECT_EQ(audit.counts().views, 0u);
}

TEST(RecallAudit, AViewShowsAPointOnlyInsideItsFieldOfViewAndRange) {
  const building::Building b = walled_room();
  const RecallAudit audit(79.0 * M_PI / 180.0, 2.0);
  EXPECT_TRUE(audit.shows(b, 0, 3.5, 1.5, 0.0, 4.5, 1.5));
  EXPECT_FALSE(audit.shows(b, 0, 3.5, 1.5, M_PI, 4.5, 1.5)) << "facing away";
  EXPECT_FALSE(audit.shows(b, 0, 3.2, 0.5, 0.0, 5.5, 1.5)) << "beyond the 2 m range";
  EXPECT_FALSE(audit.shows(b, 3, 3.5, 1.5, 0.0, 4.5, 1.5)) << "no such floor";
}

}  // namespace
}  // namespace fsnav::sim_bridge
