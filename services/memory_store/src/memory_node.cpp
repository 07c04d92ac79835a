#include "fsnav/memory_store/memory_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/memory_store/map_archive.hpp"
#include "fsnav/memory_store/memory_service.hpp"
#include "fsnav/memory_store/query_queue.hpp"

namespace fsnav::memory_store {

namespace {

// A late write of the episode that just ended is routine at a switch (debug); the rest is a fault.
void log_rejection(const MemoryService& service, const char* what, unsigned long id, long step,
                   const Rejection& rejection) {
  const auto level = rejection.reason == RejectReason::PreviousEpisode ? spdlog::level::debug : spdlog::level::warn;
  spdlog::log(level, "rejected {} {} (step {}): {}: {} ({} rejected writes so far)", what, id, step,
              to_string(rejection.reason), rejection.detail, service.rejected_total());
}

void save_map(const MapArchive& archive, const MemoryService& service) {
  if (!archive.enabled() || service.episode_id().empty()) return;
  const auto saved = archive.save(service.episode_id(), service.memory().map());
  if (saved) {
    spdlog::info("episode {}: 3-D map ({} nodes) saved to {}", service.episode_id(), service.memory().map().node_count(),
                 *saved);
  } else {
    spdlog::error("episode {}: 3-D map not saved: {}", service.episode_id(), saved.error());
  }
}

// The newest episode spec by source time: a late joiner is replayed up to four, by instance.
// The episode it ends has its map saved first.
void follow_episode(dds::Reader<fsnav_msg_EpisodeSpec>& reader, MemoryService& service, const MapArchive& archive,
                    dds_time_t& applied_at) {
  const dds::Received<fsnav_msg_EpisodeSpec>* newest = nullptr;
  auto specs = reader.take_all();
  for (const auto& s : specs) {
    if (s.info.source_timestamp >= applied_at && (!newest || s.info.source_timestamp > newest->info.source_timestamp))
      newest = &s;
  }
  if (!newest) return;
  applied_at = newest->info.source_timestamp;
  if (service.leaves_episode(*newest->data)) save_map(archive, service);
  if (auto reset = service.on_episode(*newest->data)) {
    spdlog::info("episode {} (semantic grid {}): memory reset, dropped {} keyframes, {} cells, {:.1f} MiB of '{}'",
                 service.episode_id(), service.memory().semantic_grid_enabled() ? "on" : "off", reset->keyframes,
                 reset->cells, reset->bytes / 1048576.0, reset->previous_episode);
  }
}

}  // namespace

struct MemoryNode::Io {
  Io(dds::Participant& participant, const MemoryConfig& config, std::string episode_log_dir)
      : service(config),
        archive(std::move(episode_log_dir)),
        episodes(participant, topics::kEpisodeSpec),
        keyframes(participant, topics::kKeyframe),
        observations(participant, topics::kMemoryObservation),
        replier(participant, topics::kMemoryQuery, topics::kMemoryReply),
        wait(config.retrieval.wait_for_writes_s),
        queries(service, std::chrono::duration_cast<QueryQueue::Clock::duration>(wait)),
        waitset(participant) {
    waitset.attach(episodes.handle(), [this] { follow(); });
    waitset.attach(keyframes.handle(), [this] {
      follow();
      for (const auto& k : keyframes.take_all()) {
        if (auto bad = service.on_keyframe(*k.data)) {
          log_rejection(service, "keyframe", k.data->keyframe_id, k.data->step, *bad);
        }
      }
    });
    waitset.attach(observations.handle(), [this] {
      follow();
      for (const auto& o : observations.take_all()) {
        if (auto bad = service.on_observation(*o.data)) {
          log_rejection(service, "observation of keyframe", o.data->keyframe_id, o.data->step, *bad);
        }
      }
    });
    waitset.attach(replier.requests().handle(), [this] {
      follow();
      for (auto& request : replier.take_requests(32)) queries.push(std::move(request.data), QueryQueue::Clock::now());
    });
  }

  void follow() { follow_episode(episodes, service, archive, episode_applied_at); }

  void send(const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply, bool on_time) {
    if (!on_time) {
      spdlog::warn("query {} of step {} (episode '{}'): the writes of its step are not in after {:.2f} s; "
                   "answered with what the memory holds",
                   query.request_id, query.step, query.episode_id, wait.count());
    }
    replier.reply(query, reply);
    spdlog::debug("query {} kind {} from {}: status {}", query.request_id, static_cast<int>(query.kind),
                  query.requester, static_cast<int>(reply.status));
  }

  MemoryService service;
  MapArchive archive;
  dds::Reader<fsnav_msg_EpisodeSpec> episodes;
  dds::Reader<fsnav_msg_Keyframe> keyframes;
  dds::Reader<fsnav_msg_SemanticObservation> observations;
  dds::Replier<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply> replier;
  const std::chrono::duration<double> wait;  // for the writes of a query's step
  QueryQueue queries;
  dds::WaitSet waitset;
  dds_time_t episode_applied_at = 0;
};

MemoryNode::MemoryNode(dds::Participant& participant, const MemoryConfig& config, std::string episode_log_dir)
    : io_(std::make_unique<Io>(participant, config, std::move(episode_log_dir))) {}

MemoryNode::~MemoryNode() { save_map(io_->archive, io_->service); }

void MemoryNode::poll() {
  // While a query waits for writes, look again soon; its writes wake the waitset anyway.
  io_->waitset.dispatch(io_->queries.empty() ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5));
  io_->queries.answer_ready(QueryQueue::Clock::now(),
                            [this](const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply, bool on_time) {
                              io_->send(query, reply, on_time);
                            });
}

}  // namespace fsnav::memory_store
