#pragma once
// The sim's judge of the memory's recalls (issue 18): it reads memory_store's RETRIEVE queries
// and their replies off the bus — the system under test does not know — and counts, per
// episode, the keyframes recalled and those whose pose sees the query point: inside the
// camera's field of view and range, and by the building's own line of sight (line_of_sight,
// the oracle's ORACLE_LINE_OF_SIGHT rule). EpisodeResult.recalls carries the counts.
#include <deque>
#include <string>
#include <unordered_map>

#include "fsnav.h"
#include "fsnav/building/building.hpp"

namespace fsnav::sim_bridge {

class RecallAudit {
 public:
  RecallAudit(double hfov_rad, double range_m) : half_fov_rad_(hfov_rad / 2), range_m_(range_m) {}

  // A new episode: its counts start at 0; queries of another episode are ignored.
  void start(const std::string& episode_id);
  void on_query(const fsnav_msg_MemoryQuery& query);
  // Judges the keyframes of the reply to a RETRIEVE query seen before, in `building`.
  void on_reply(const fsnav_msg_MemoryReply& reply, const building::Building& building);
  const fsnav_msg_RecallCounts& counts() const { return counts_; }

  // Whether a view at (x, y, yaw) on `floor` shows the point (px, py).
  bool shows(const building::Building& building, int floor, double x, double y, double yaw, double px,
             double py) const;

 private:
  struct QueryPoint {
    int floor = 0;
    double x = 0;
    double y = 0;
  };
  static constexpr size_t kPendingLimit = 64;  // queries awaiting their reply (the deliberator has one or two)

  double half_fov_rad_;
  double range_m_;
  std::string episode_id_;
  std::unordered_map<std::string, QueryPoint> pending_;  // by request id
  std::deque<std::string> pending_order_;                // oldest first, to bound pending_
  fsnav_msg_RecallCounts counts_{};
};

}  // namespace fsnav::sim_bridge
