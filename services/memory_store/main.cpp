// memory_store: wires the DDS topics of DESIGN.md §3 to the coordinate-anchored memory.
#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/memory/memory_service.hpp"
#include "fsnav/memory/query_queue.hpp"

namespace {

using namespace fsnav;

// A late write of the episode that just ended is routine at a switch (debug); the rest is a fault.
void log_rejection(const memory::MemoryService& service, const char* what, unsigned long id, long step,
                   const memory::Rejection& rejection) {
  const auto level = rejection.reason == memory::RejectReason::PreviousEpisode ? spdlog::level::debug
                                                                                : spdlog::level::warn;
  spdlog::log(level, "rejected {} {} (step {}): {}: {} ({} rejected writes so far)", what, id, step,
              memory::to_string(rejection.reason), rejection.detail, service.rejected_total());
}

// The newest episode spec by source time: a late joiner is replayed up to four, by instance.
void follow_episode(dds::Reader<fsnav_msg_EpisodeSpec>& reader, memory::MemoryService& service,
                    dds_time_t& applied_at) {
  const dds::Received<fsnav_msg_EpisodeSpec>* newest = nullptr;
  auto specs = reader.take_all();
  for (const auto& s : specs) {
    if (s.info.source_timestamp >= applied_at && (!newest || s.info.source_timestamp > newest->info.source_timestamp))
      newest = &s;
  }
  if (!newest) return;
  applied_at = newest->info.source_timestamp;
  if (auto reset = service.on_episode(*newest->data)) {
    spdlog::info("episode {} (semantic grid {}): memory reset, dropped {} keyframes, {} cells, {:.1f} MiB of '{}'",
                 service.episode_id(), service.memory().semantic_grid_enabled() ? "on" : "off", reset->keyframes,
                 reset->cells, reset->bytes / 1048576.0, reset->previous_episode);
  }
}

void serve(ServiceNode& node) {
  const memory::MemoryConfig config =
      memory::load_memory_config(Config::load(node.config_path("memory_store.yaml")));
  memory::MemoryService service(config);
  dds::Reader<fsnav_msg_EpisodeSpec> episodes(node.participant(), topics::kEpisodeSpec);
  dds::Reader<fsnav_msg_Keyframe> keyframes(node.participant(), topics::kKeyframe);
  dds::Reader<fsnav_msg_SemanticObservation> observations(node.participant(), topics::kMemoryObservation);
  dds::Replier<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply> replier(node.participant(), topics::kMemoryQuery,
                                                                    topics::kMemoryReply);
  const auto wait = std::chrono::duration<double>(config.retrieval.wait_for_writes_s);
  memory::QueryQueue queries(service, std::chrono::duration_cast<memory::QueryQueue::Clock::duration>(wait));
  auto send = [&](const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply, bool on_time) {
    if (!on_time) {
      spdlog::warn("query {} of step {} (episode '{}'): the writes of its step are not in after {:.2f} s; "
                   "answered with what the memory holds",
                   query.request_id, query.step, query.episode_id, wait.count());
    }
    replier.reply(query, reply);
    spdlog::debug("query {} kind {} from {}: status {}", query.request_id, static_cast<int>(query.kind),
                  query.requester, static_cast<int>(reply.status));
  };
  dds_time_t episode_applied_at = 0;
  // Every handler first follows the episode, so writes of a new episode never meet the old one.
  auto episode = [&] { follow_episode(episodes, service, episode_applied_at); };

  dds::WaitSet waitset(node.participant());
  waitset.attach(episodes.handle(), episode);
  waitset.attach(keyframes.handle(), [&] {
    episode();
    for (const auto& k : keyframes.take_all()) {
      if (auto bad = service.on_keyframe(*k.data)) {
        log_rejection(service, "keyframe", k.data->keyframe_id, k.data->step, *bad);
      }
    }
  });
  waitset.attach(observations.handle(), [&] {
    episode();
    for (const auto& o : observations.take_all()) {
      if (auto bad = service.on_observation(*o.data)) {
        log_rejection(service, "observation of keyframe", o.data->keyframe_id, o.data->step, *bad);
      }
    }
  });
  waitset.attach(replier.requests().handle(), [&] {
    episode();
    for (auto& request : replier.take_requests(32)) queries.push(std::move(request.data), memory::QueryQueue::Clock::now());
  });
  spdlog::info("memory ready: {} floors x {} keyframes, {} object categories, {} room types",
               config.keyframes.max_floors, config.keyframes.per_floor_capacity, config.object_categories.size(),
               config.room_types.size());
  node.run([&] {
    // While a query waits for writes, look again soon; its writes wake the waitset anyway.
    waitset.dispatch(queries.empty() ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5));
    queries.answer_ready(memory::QueryQueue::Clock::now(), send);
  });
}

}  // namespace

int main(int argc, char** argv) { return run_service("memory_store", argc, argv, serve); }
