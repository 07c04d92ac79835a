// deliberator: fsnav/delib/trigger -> fsnav/delib/command through the skills' loops, with
// the memory over DDS and the model through the vlm_proxy (DESIGN.md §1, §4).
#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/delib/deliberator.hpp"
#include "fsnav/slow/dds_memory_port.hpp"
#include "fsnav/slow/vlm_port.hpp"

namespace {

using namespace fsnav;

// Applies the newest episode spec (a late joiner is replayed several, by instance).
void follow_episode(dds::Reader<fsnav_msg_EpisodeSpec>& reader, delib::Deliberator& deliberator) {
  auto specs = reader.take_all();
  const dds::Received<fsnav_msg_EpisodeSpec>* newest = nullptr;
  for (const auto& s : specs) {
    if (!newest || s.info.source_timestamp > newest->info.source_timestamp) newest = &s;
  }
  if (!newest) return;
  delib::EpisodeSettings episode = delib::episode_settings(*newest->data);
  // The run key names the run too: a later run of the same episode id is a new episode.
  if (deliberator.episode().run_key == episode.run_key) return;
  deliberator.start_episode(std::move(episode));
  const auto& e = deliberator.episode();
  spdlog::info("episode {} (goal {}, run {}): frontier_choice {} evidence {} semantic_grid {} rescan {}", e.episode_id,
               e.goal, e.run_key, static_cast<int>(e.frontier_choice), static_cast<int>(e.evidence), e.semantic_grid,
               e.rescan);
}

void serve(ServiceNode& node) {
  delib::DeliberatorSettings settings = delib::load_deliberator_settings(
      Config::load(node.config_path("deliberator.yaml")), node.options().config_dir);
  if (!node.options().vlm_address.empty()) settings.proxy_address = node.options().vlm_address;
  delib::SkillRegistry skills(settings.skills_dir);
  skills.load();
  slow::VlmProxyPort model(settings.proxy_address);
  slow::DdsMemoryPort memory(node.participant(), "deliberator",
                             std::chrono::milliseconds(static_cast<long>(settings.memory_timeout_s * 1000)));
  delib::Deliberator deliberator(settings, skills, delib::KnowledgeGraph::load(Config::load(settings.knowledge_graph)),
                                 model, memory);

  dds::Reader<fsnav_msg_EpisodeSpec> episodes(node.participant(), topics::kEpisodeSpec);
  dds::Replier<fsnav_msg_Trigger, fsnav_msg_Command> replier(node.participant(), topics::kTrigger, topics::kCommand);
  dds::WaitSet waitset(node.participant());
  waitset.attach(episodes.handle(), [&] { follow_episode(episodes, deliberator); });
  waitset.attach(replier.requests().handle(), [&] {
    follow_episode(episodes, deliberator);
    for (const auto& request : replier.take_requests(16)) {
      const fsnav_msg_Trigger& trigger = *request.data;
      if (deliberator.episode().episode_id != trigger.episode_id) {
        spdlog::warn("trigger of episode {} while following episode {}: answered for it anyway", trigger.episode_id,
                     deliberator.episode().episode_id);
      }
      const delib::Decision decision = deliberator.handle(trigger);
      dds::Sample<fsnav_msg_Command> command;
      delib::to_message(decision, trigger.episode_id, trigger.step, *command);
      replier.reply(trigger, *command);
    }
  });
  spdlog::info("deliberator ready: proxy {}, skills {}", settings.proxy_address, settings.skills_dir);
  auto next_reload_check = std::chrono::steady_clock::now();
  node.run([&] {
    waitset.dispatch(std::chrono::milliseconds(100));
    if (std::chrono::steady_clock::now() >= next_reload_check) {
      skills.reload_if_changed();
      next_reload_check = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(settings.reload_check_s * 1000));
    }
  });
}

}  // namespace

int main(int argc, char** argv) { return run_service("deliberator", argc, argv, serve); }
