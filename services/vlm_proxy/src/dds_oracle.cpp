#include <chrono>

#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/vlm_proxy/oracle.hpp"

namespace fsnav::vlm_proxy {

struct DdsOracle::Impl {
  Impl(const dds::Participant& participant, const std::string& name)
      : requester(participant, topics::kOracleQuery, topics::kOracleReply, name) {}
  dds::Requester<fsnav_msg_OracleQuery, fsnav_msg_OracleReply> requester;
};

DdsOracle::DdsOracle(const dds::Participant& participant, const std::string& requester_name)
    : impl_(std::make_unique<Impl>(participant, requester_name)) {}

DdsOracle::~DdsOracle() = default;

Expected<nlohmann::json, std::string> DdsOracle::ask(const OracleQuestion& question,
                                                     std::chrono::steady_clock::time_point deadline) {
  dds::Sample<fsnav_msg_OracleQuery> query;
  dds::assign(query->episode_id, question.episode_id);
  query->step = question.step;
  query->kind = question.kind;
  query->floor = question.floor;
  query->pose.x = question.x;
  query->pose.y = question.y;
  query->pose.yaw = question.yaw;
  query->from_x = question.from_x;
  query->from_y = question.from_y;
  dds::assign(query->category, question.category);
  if (question.targets.size() > kMaxSightTargets) {
    return unexpected("oracle: " + std::to_string(question.targets.size()) + " sight targets in one question (at most " +
                      std::to_string(kMaxSightTargets) + ")");
  }
  std::vector<fsnav_msg_SightTarget> targets;
  for (const auto& [x, y] : question.targets) targets.push_back({x, y});
  dds::assign_sequence(query->targets, targets);

  std::lock_guard lock(mutex_);
  if (!impl_->requester.replier_matched()) return unexpected(std::string("no sim_bridge serves the oracle"));
  const std::string id = impl_->requester.send(*query);
  auto reply = impl_->requester.wait_reply(id, deadline);
  if (!reply) return unexpected(std::string("oracle: ") + dds::to_string(reply.error()));
  nlohmann::json answer = nlohmann::json::parse(dds::view((*reply)->answer_json), nullptr, false);
  if (answer.is_discarded() || !answer.is_object()) {
    return unexpected(std::string("oracle answer is not a JSON object"));
  }
  if (!(*reply)->ok) return unexpected(kOracleRefused + answer.value("error", std::string("no reason given")));
  return answer;
}

}  // namespace fsnav::vlm_proxy
