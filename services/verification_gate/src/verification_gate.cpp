#include "fsnav/verification_gate/verification_gate.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "fsnav/slow/model_call.hpp"
#include "fsnav/vlm_reply/schemas.hpp"

namespace fsnav::verification_gate {

GateSettings load_gate_settings(const Config& config) {
  config.expect_only({"proxy_address", "call_timeout_s", "cap_per_episode", "reject_min_confidence", "prompt"});
  GateSettings s;
  s.proxy_address = config.get_string("proxy_address");
  s.call_timeout_s = config.get_double("call_timeout_s", 0.1, 180);
  s.cap_per_episode = static_cast<int>(config.get_int("cap_per_episode", 0, 10000));
  s.reject_min_confidence = config.get_double("reject_min_confidence", 0.0, 1.0);
  s.prompt = config.get_string("prompt");
  if (s.prompt.find("{{category}}") == std::string::npos) {
    throw ConfigError(config.source() + ": prompt: must contain {{category}} (where the proposed category goes)");
  }
  return s;
}

VerificationGate::VerificationGate(GateSettings settings, slow::ModelPort& model)
    : settings_(std::move(settings)), model_(model) {}

void VerificationGate::start_episode(GateEpisode episode) {
  if (!episode_.episode_id.empty() && counters_.requests > 0) {
    spdlog::info("episode {}: gate {} requests, {} model calls, {} accepted, {} vetoed, {} failed open "
                 "({} over cap, {} malformed): veto rate {:.2f}",
                 episode_.episode_id, counters_.requests, counters_.calls, counters_.accepts, counters_.rejects,
                 counters_.fail_open, counters_.over_cap, counters_.bad_input, counters_.veto_rate());
  }
  episode_ = std::move(episode);
  counters_ = {};
}

void VerificationGate::follow(GateEpisode episode) {
  if (episode.episode_id == episode_.episode_id) {
    if (episode.run_key == episode_.run_key) return;
    if (provisional()) {
      episode_.run_key = std::move(episode.run_key);
      return;
    }
  }
  start_episode(std::move(episode));
}

GateDecision VerificationGate::fail_open(std::string reason) {
  ++counters_.fail_open;
  return {fsnav_msg_GATE_ACCEPT_FAIL_OPEN, std::move(reason)};
}

GateDecision VerificationGate::decide(const fsnav_msg_GateRequest& request) {
  // A request can overtake its episode's spec (different writers): it belongs to its own
  // episode, never to the previous one's budget and counts.
  if (episode_.episode_id != request.episode_id) start_episode({request.episode_id, request.episode_id});
  ++counters_.requests;
  GateDecision decision;
  if (request.detection.category[0] == '\0' || request.crop_jpeg._length == 0) {
    ++counters_.bad_input;
    decision = fail_open(request.crop_jpeg._length == 0 ? "malformed request: no crop image"
                                                        : "malformed request: no category");
  } else if (static_cast<int>(counters_.calls) >= settings_.cap_per_episode) {
    ++counters_.over_cap;
    decision = fail_open(fmt::format("gate cap of {} calls per episode spent", settings_.cap_per_episode));
  } else {
    decision = ask_model(request);
  }
  const auto level = decision.verdict == fsnav_msg_GATE_ACCEPT ? spdlog::level::debug : spdlog::level::info;
  spdlog::log(level, "episode {} step {}: candidate {} ({}) -> {}: {}", request.episode_id, request.step,
              request.candidate_id, request.detection.category,
              decision.verdict == fsnav_msg_GATE_ACCEPT   ? "accept"
              : decision.verdict == fsnav_msg_GATE_REJECT ? "reject"
                                                          : "accept (fail open)",
              decision.reason);
  return decision;
}

GateDecision VerificationGate::ask_model(const fsnav_msg_GateRequest& request) {
  std::string category = request.detection.category;
  std::string spoken = category;
  std::replace(spoken.begin(), spoken.end(), '_', ' ');
  vlm::CompleteRequest call;
  call.set_run_id(episode_.run_key);
  call.set_decision_id(fmt::format("{}:gate:{}:{}", request.episode_id, request.step, request.candidate_id));
  call.set_purpose(vlm::PURPOSE_GATE);
  call.set_task(vlm::TASK_VERIFY);
  call.set_system_prompt("You verify object detections for an indoor robot. Answer only with one JSON object.");
  const std::string schema(vlm_reply::reply_schema(vlm::TASK_VERIFY));
  call.set_reply_schema_json(schema);
  call.set_max_tokens(64);
  auto* image = call.add_parts()->mutable_image();
  image->set_jpeg(std::string(request.crop_jpeg._buffer, request.crop_jpeg._buffer + request.crop_jpeg._length));
  image->set_label("detection crop");
  image->set_floor(request.floor);
  image->set_x(request.x);
  image->set_y(request.y);
  std::string prompt = settings_.prompt;
  prompt.replace(prompt.find("{{category}}"), 12, spoken);
  call.add_parts()->set_text(prompt);
  auto* context = call.mutable_context();
  context->set_episode_id(request.episode_id);
  context->set_step(request.step);
  context->set_goal_category(category);
  context->set_floor(request.floor);
  auto* candidate = context->add_candidates();
  candidate->set_label("detection");
  candidate->set_x(request.x);
  candidate->set_y(request.y);
  candidate->set_floor(request.floor);
  candidate->set_description(fmt::format("{} detected with score {:.2f}", category, request.detection.score));

  slow::DecisionTally tally;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(settings_.call_timeout_s));
  const slow::CallOutcome outcome =
      slow::call_model(model_, call, nlohmann::json::parse(schema), deadline, tally);
  counters_.calls += tally.calls;
  if (!outcome.ok()) return fail_open(std::string(slow::to_string(outcome.cause)) + ": " + outcome.detail);
  const bool is_target = outcome.reply["is_target"].get<bool>();
  const double confidence = outcome.reply["confidence"].get<double>();
  if (!is_target && confidence >= settings_.reject_min_confidence) {
    ++counters_.rejects;
    return {fsnav_msg_GATE_REJECT, fmt::format("not a {} (confidence {:.2f})", spoken, confidence), confidence};
  }
  ++counters_.accepts;
  return {fsnav_msg_GATE_ACCEPT, is_target ? fmt::format("a {} (confidence {:.2f})", spoken, confidence)
                                           : fmt::format("doubtful rejection (confidence {:.2f}) does not veto", confidence),
          confidence};
}

}  // namespace fsnav::verification_gate
