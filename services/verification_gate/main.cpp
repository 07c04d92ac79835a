// verification_gate: fsnav/gate/request -> fsnav/gate/reply through the vlm_proxy; fails open.
#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/verification_gate/verification_gate.hpp"
#include "fsnav/slow/vlm_port.hpp"

namespace {

using namespace fsnav;

constexpr std::chrono::milliseconds kSpecGrace{200};

void follow_episode(dds::Reader<fsnav_msg_EpisodeSpec>& reader, verification_gate::VerificationGate& gate) {
  auto specs = reader.take_all();
  const dds::Received<fsnav_msg_EpisodeSpec>* newest = nullptr;
  for (const auto& s : specs) {
    if (!newest || s.info.source_timestamp > newest->info.source_timestamp) newest = &s;
  }
  if (!newest) return;
  const auto& spec = *newest->data;
  gate.follow({spec.episode_id, slow::proxy_run_key(spec.run_id, spec.arm, spec.episode_id)});
}

void serve(ServiceNode& node) {
  verification_gate::GateSettings settings = verification_gate::load_gate_settings(Config::load(node.config_path("verification_gate.yaml")));
  if (!node.options().vlm_address.empty()) settings.proxy_address = node.options().vlm_address;
  slow::VlmProxyPort model(settings.proxy_address);
  verification_gate::VerificationGate gate(settings, model);
  dds::Reader<fsnav_msg_EpisodeSpec> episodes(node.participant(), topics::kEpisodeSpec);
  dds::Replier<fsnav_msg_GateRequest, fsnav_msg_GateReply> replier(node.participant(), topics::kGateRequest,
                                                                   topics::kGateReply);
  dds::WaitSet waitset(node.participant());
  waitset.attach(episodes.handle(), [&] { follow_episode(episodes, gate); });
  waitset.attach(replier.requests().handle(), [&] {
    follow_episode(episodes, gate);
    for (const auto& request : replier.take_requests(16)) {
      // A request can overtake its episode's spec (another writer): give the spec a moment
      // so the call is charged to the episode's run; decide() copes if it never comes.
      if (!gate.follows_spec_of(request.data->episode_id) && episodes.wait(kSpecGrace)) follow_episode(episodes, gate);
      const verification_gate::GateDecision decision = gate.decide(*request.data);
      dds::Sample<fsnav_msg_GateReply> reply;
      dds::assign(reply->episode_id, request.data->episode_id);
      reply->step = request.data->step;
      reply->candidate_id = request.data->candidate_id;
      reply->verdict = decision.verdict;
      dds::assign(reply->reason, decision.reason);
      reply->confidence = static_cast<float>(decision.confidence);
      replier.reply(*request.data, *reply);
    }
  });
  spdlog::info("verification gate ready: proxy {}, cap {} calls per episode", settings.proxy_address,
               settings.cap_per_episode);
  node.run([&] { waitset.dispatch(std::chrono::milliseconds(100)); });
  gate.start_episode({});  // logs the last episode's veto rate
}

}  // namespace

int main(int argc, char** argv) { return run_service("verification_gate", argc, argv, serve); }
