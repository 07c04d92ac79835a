// memory_store: wires the DDS topics of DESIGN.md §3 to the coordinate-anchored memory.
#include <spdlog/spdlog.h>

#include <chrono>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/memory/memory_service.hpp"

namespace {

using namespace fsnav;

void log_rejection(const memory::MemoryService& service, const char* what, unsigned long id, long step,
                   const memory::Rejection& rejection) {
  spdlog::warn("rejected {} {} (step {}): {}: {} ({} rejected writes so far)", what, id, step,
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
    for (const auto& request : replier.take_requests(32)) {
      dds::Sample<fsnav_msg_MemoryReply> reply;
      service.answer(*request.data, *reply);
      replier.reply(*request.data, *reply);
      spdlog::debug("query {} kind {} from {}: status {}", request.data->request_id,
                    static_cast<int>(request.data->kind), request.data->requester, static_cast<int>(reply->status));
    }
  });
  spdlog::info("memory ready: {} floors x {} keyframes, {} object categories, {} room types",
               config.keyframes.max_floors, config.keyframes.per_floor_capacity, config.object_categories.size(),
               config.room_types.size());
  node.run([&] { waitset.dispatch(std::chrono::milliseconds(100)); });
}

}  // namespace

int main(int argc, char** argv) { return run_service("memory_store", argc, argv, serve); }
