#include "fsnav/sim_bridge/recall_audit.hpp"

#include <cmath>

#include "fsnav/common/geometry.hpp"
#include "fsnav/sim_bridge/navigation.hpp"

namespace fsnav::sim_bridge {

void RecallAudit::start(const std::string& episode_id) {
  episode_id_ = episode_id;
  pending_.clear();
  pending_order_.clear();
  counts_ = fsnav_msg_RecallCounts{};
}

void RecallAudit::on_query(const fsnav_msg_MemoryQuery& query) {
  if (query.kind != fsnav_msg_MEMORY_RETRIEVE || episode_id_ != query.episode_id) return;
  if (pending_.size() >= kPendingLimit) {
    pending_.erase(pending_order_.front());
    pending_order_.pop_front();
  }
  if (pending_.emplace(query.request_id, QueryPoint{query.floor, query.x, query.y}).second)
    pending_order_.push_back(query.request_id);
}

void RecallAudit::on_reply(const fsnav_msg_MemoryReply& reply, const building::Building& building) {
  const auto it = pending_.find(reply.request_id);
  if (it == pending_.end()) return;  // not a RETRIEVE of this episode, or seen before its query
  const QueryPoint point = it->second;
  pending_.erase(it);
  for (uint32_t i = 0; i < reply.keyframes._length; ++i) {
    const fsnav_msg_OdomPose& pose = reply.keyframes._buffer[i].pose;
    ++counts_.views;
    if (shows(building, point.floor, pose.x, pose.y, pose.yaw, point.x, point.y)) ++counts_.views_in_sight;
  }
}

bool RecallAudit::shows(const building::Building& building, int floor, double x, double y, double yaw, double px,
                        double py) const {
  const building::Floor* f = building.floor(floor);
  if (!f || distance(x, y, px, py) > range_m_) return false;
  if (std::abs(wrap_angle(std::atan2(py - y, px - x) - yaw)) > half_fov_rad_) return false;
  return line_of_sight(building, *f, x, y, px, py, kSightTargetSlackM);
}

}  // namespace fsnav::sim_bridge
