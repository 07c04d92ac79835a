#include "loop_context.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace fsnav::deliberator {

vlm::CompleteRequest LoopContext::request() const {
  vlm::CompleteRequest r;
  r.set_run_id(episode.run_key);
  r.set_decision_id(fmt::format("{}:{}:{}", episode.episode_id, skill.name, trigger.step));
  r.set_purpose(skill.purpose);
  r.set_task(skill.task);
  r.set_system_prompt(fill_prompt(skill.prompt("system"), prompt_values()));
  r.set_reply_schema_json(skill.reply_schema.dump());
  r.set_max_tokens(256);
  auto* context = r.mutable_context();
  context->set_episode_id(episode.episode_id);
  context->set_step(static_cast<int32_t>(trigger.step));
  context->set_goal_category(episode.goal);
  context->set_floor(static_cast<int32_t>(trigger.floor));
  context->set_robot_x(trigger.pose.x);
  context->set_robot_y(trigger.pose.y);
  context->set_robot_yaw(trigger.pose.yaw);
  return r;
}

std::string LoopContext::affinities_text() const {
  std::string out;
  for (const auto& [room, value] : graph.rooms_for(episode.goal)) {
    out += fmt::format("{}{} {:.2f}", out.empty() ? "" : ", ", room, value);
  }
  return out.empty() ? "no prior (the category is not in the knowledge graph)" : out;
}

std::map<std::string, std::string> LoopContext::prompt_values() const {
  std::string goal = episode.goal;
  std::replace(goal.begin(), goal.end(), '_', ' ');
  return {{"goal", goal}, {"affinities", affinities_text()}};
}

slow::CallOutcome LoopContext::call(const vlm::CompleteRequest& request, Decision& decision) const {
  const auto now = std::chrono::steady_clock::now();
  if (now >= deadline || decision.tally.think_s >= skill.budget.wall_clock_s) {
    slow::CallOutcome out;
    out.cause = fsnav_msg_FALLBACK_TIMEOUT;
    out.detail = fmt::format("the skill's wall-clock cap of {:.0f} s is spent", skill.budget.wall_clock_s);
    return out;
  }
  const auto call_deadline =
      std::min(deadline, now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(settings.call_timeout_s)));
  return slow::call_model(model, request, skill.reply_schema, call_deadline, decision.tally);
}

std::optional<dds::Sample<fsnav_msg_MemoryReply>> LoopContext::query_memory(fsnav_msg_MemoryQueryKind kind, int floor,
                                                                            double x, double y, uint32_t keyframe_id,
                                                                            int max_items) const {
  dds::Sample<fsnav_msg_MemoryQuery> q;
  dds::assign(q->episode_id, episode.episode_id);
  q->step = trigger.step;
  q->kind = kind;
  q->floor = floor;
  q->x = x;
  q->y = y;
  q->keyframe_id = keyframe_id;
  q->max_items = static_cast<uint16_t>(max_items);
  return memory.query(*q);
}

Decision fallback(Decision decision, fsnav_msg_FallbackCause cause, const std::string& why) {
  decision.kind = fsnav_msg_COMMAND_NONE;
  decision.fallback = cause;
  decision.rationale = why;
  return decision;
}

void add_text(vlm::CompleteRequest& request, const std::string& text) { request.add_parts()->set_text(text); }

void add_image(vlm::CompleteRequest& request, const std::vector<uint8_t>& jpeg, const std::string& label, int floor,
               const fsnav_msg_OdomPose& pose) {
  auto* image = request.add_parts()->mutable_image();
  image->set_jpeg(std::string(jpeg.begin(), jpeg.end()));
  image->set_label(label);
  image->set_floor(floor);
  image->set_x(pose.x);
  image->set_y(pose.y);
  image->set_yaw(pose.yaw);
}

std::vector<uint8_t> jpeg_of(const fsnav_msg_MemoryReply& reply) {
  return std::vector<uint8_t>(reply.jpeg._buffer, reply.jpeg._buffer + reply.jpeg._length);
}

}  // namespace fsnav::deliberator
