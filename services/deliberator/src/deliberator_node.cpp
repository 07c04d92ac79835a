#include "fsnav/deliberator/deliberator_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/deliberator/deliberator.hpp"
#include "fsnav/deliberator/skill_registry.hpp"
#include "fsnav/slow/dds_memory_port.hpp"
#include "fsnav/slow/vlm_port.hpp"

namespace fsnav::deliberator {

namespace {

// Applies the newest episode spec (a late joiner is replayed several, by instance).
void follow_episode(dds::Reader<fsnav_msg_EpisodeSpec>& reader, Deliberator& deliberator) {
  auto specs = reader.take_all();
  const dds::Received<fsnav_msg_EpisodeSpec>* newest = nullptr;
  for (const auto& s : specs) {
    if (!newest || s.info.source_timestamp > newest->info.source_timestamp) newest = &s;
  }
  if (!newest) return;
  EpisodeSettings episode = episode_settings(*newest->data);
  // The run key names the run too: a later run of the same episode id is a new episode.
  if (deliberator.episode().run_key == episode.run_key) return;
  deliberator.start_episode(std::move(episode));
  const auto& e = deliberator.episode();
  spdlog::info("episode {} (goal {}, run {}): frontier_choice {} evidence {} semantic_grid {} rescan {}", e.episode_id,
               e.goal, e.run_key, static_cast<int>(e.frontier_choice), static_cast<int>(e.evidence), e.semantic_grid,
               e.rescan);
}

SkillRegistry loaded_skills(const std::string& directory) {
  SkillRegistry skills(directory);
  skills.load();
  return skills;
}

}  // namespace

struct DeliberatorNode::Io {
  Io(dds::Participant& participant, DeliberatorSettings settings_in)
      : settings(std::move(settings_in)),
        skills(loaded_skills(settings.skills_dir)),
        model(settings.proxy_address),
        memory(participant, "deliberator",
               std::chrono::milliseconds(static_cast<long>(settings.memory_timeout_s * 1000))),
        deliberator(settings, skills, KnowledgeGraph::load(Config::load(settings.knowledge_graph)), model, memory),
        episodes(participant, topics::kEpisodeSpec),
        replier(participant, topics::kTrigger, topics::kCommand),
        waitset(participant) {
    waitset.attach(episodes.handle(), [this] { follow_episode(episodes, deliberator); });
    waitset.attach(replier.requests().handle(), [this] {
      follow_episode(episodes, deliberator);
      for (const auto& request : replier.take_requests(16)) answer(*request.data);
    });
  }

  void answer(const fsnav_msg_Trigger& trigger) {
    if (deliberator.episode().episode_id != trigger.episode_id) {
      spdlog::warn("trigger of episode {} while following episode {}: answered for it anyway", trigger.episode_id,
                   deliberator.episode().episode_id);
    }
    const Decision decision = deliberator.handle(trigger);
    dds::Sample<fsnav_msg_Command> command;
    to_message(decision, trigger.episode_id, trigger.step, *command);
    replier.reply(trigger, *command);
  }

  const DeliberatorSettings settings;
  SkillRegistry skills;
  slow::VlmProxyPort model;
  slow::DdsMemoryPort memory;
  Deliberator deliberator;
  dds::Reader<fsnav_msg_EpisodeSpec> episodes;
  dds::Replier<fsnav_msg_Trigger, fsnav_msg_Command> replier;
  dds::WaitSet waitset;
  std::chrono::steady_clock::time_point next_reload_check = std::chrono::steady_clock::now();
};

DeliberatorNode::DeliberatorNode(dds::Participant& participant, DeliberatorSettings settings)
    : io_(std::make_unique<Io>(participant, std::move(settings))) {}

DeliberatorNode::~DeliberatorNode() = default;

void DeliberatorNode::poll() {
  io_->waitset.dispatch(std::chrono::milliseconds(100));
  if (std::chrono::steady_clock::now() >= io_->next_reload_check) {
    io_->skills.reload_if_changed();
    io_->next_reload_check = std::chrono::steady_clock::now() +
                             std::chrono::milliseconds(static_cast<long>(io_->settings.reload_check_s * 1000));
  }
}

}  // namespace fsnav::deliberator
