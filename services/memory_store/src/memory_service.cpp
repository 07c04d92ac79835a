#include "fsnav/memory_store/memory_service.hpp"

#include <algorithm>
#include <numeric>

#include "fsnav/common/dds/sample.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsnav::memory_store {

namespace {

using dds::assign;
using dds::items;

template <class Seq>
std::vector<Sighting> sightings_of(const Seq& seq) {
  std::vector<Sighting> out;
  out.reserve(seq._length);
  for (const auto& s : items(seq)) out.push_back(Sighting{s.category, s.x, s.y, s.z, s.score});
  return out;
}

KeyframeRecord record_of(const fsnav_msg_Keyframe& k) {
  KeyframeRecord r;
  r.id = k.keyframe_id;
  r.floor = k.floor;
  r.step = k.step;
  r.pose = Pose2{k.pose.x, k.pose.y, k.pose.yaw};
  r.z = k.pose.z;
  r.hfov_rad = k.hfov_rad;
  if (k.jpeg._length > 0) r.jpeg.assign(k.jpeg._buffer, k.jpeg._buffer + k.jpeg._length);
  r.visible_objects = sightings_of(k.visible_objects);
  const fsnav_msg_KeyframeDepth& d = k.depth;
  r.depth = KeyframeDepth{d.width, d.height, d.fx, d.fy, d.cx, d.cy, d.camera_height_m, d.tilt_rad, {}};
  if (d.depth_mm._length > 0) r.depth.depth_mm.assign(d.depth_mm._buffer, d.depth_mm._buffer + d.depth_mm._length);
  return r;
}

ObservationRecord record_of(const fsnav_msg_SemanticObservation& o) {
  ObservationRecord r;
  r.floor = o.floor;
  r.step = o.step;
  r.pose = Pose2{o.pose.x, o.pose.y, o.pose.yaw};
  r.keyframe_id = o.keyframe_id;
  r.grid = GridTransform{o.grid_origin_x, o.grid_origin_y, o.grid_resolution_m};
  for (const auto& p : items(o.room_probabilities)) r.room_votes.push_back(RoomVote{p.room_type, p.probability});
  r.footprint.reserve(o.footprint._length);
  for (const auto& c : items(o.footprint)) r.footprint.push_back(Cell{c.row, c.col});
  r.objects = sightings_of(o.objects);
  return r;
}

fsnav_msg_ReplyStatus status_of(QueryStatus status) {
  switch (status) {
    case QueryStatus::Ok: return fsnav_msg_STATUS_OK;
    case QueryStatus::Empty: return fsnav_msg_STATUS_EMPTY;
    case QueryStatus::Invalid: return fsnav_msg_STATUS_INVALID;
    case QueryStatus::Disabled: return fsnav_msg_STATUS_DISABLED;
  }
  return fsnav_msg_STATUS_INVALID;
}

fsnav_msg_RecallRung rung_of(RecallRung rung) {
  switch (rung) {
    case RecallRung::ExactFootprint: return fsnav_msg_RUNG_EXACT_FOOTPRINT;
    case RecallRung::RelaxedFootprint: return fsnav_msg_RUNG_RELAXED_FOOTPRINT;
    case RecallRung::DiscoveryFrame: return fsnav_msg_RUNG_DISCOVERY_FRAME;
    case RecallRung::Empty: return fsnav_msg_RUNG_EMPTY;
  }
  return fsnav_msg_RUNG_EMPTY;
}

template <class Seq>
void fill_instances(Seq& seq, const std::vector<Instance>& instances, size_t bound) {
  dds::resize_sequence(seq, std::min(instances.size(), bound));
  for (uint32_t i = 0; i < seq._length; ++i) {
    auto& out = seq._buffer[i];
    assign(out.category, instances[i].category);
    out.x = instances[i].x;
    out.y = instances[i].y;
    out.count = instances[i].count;
  }
}

void fill_keyframe_ref(fsnav_msg_KeyframeRef& out, const KeyframeRecord& k, float score, const RoomEstimate& room) {
  out.keyframe_id = k.id;
  out.score = score;
  out.pose = fsnav_msg_OdomPose{k.pose.x, k.pose.y, k.z, k.pose.yaw};
  out.step = k.step;
  assign(out.room_type, room.room_type);
}

void fill_floors(fsnav_msg_MemoryReply& reply, const std::vector<FloorSummary>& floors) {
  dds::resize_sequence(reply.floors, std::min<size_t>(floors.size(), 8));
  for (uint32_t i = 0; i < reply.floors._length; ++i) {
    auto& out = reply.floors._buffer[i];
    const FloorSummary& in = floors[i];
    out.floor = in.floor;
    dds::resize_sequence(out.rooms_seen, std::min<size_t>(in.rooms_seen.size(), 16));
    for (uint32_t r = 0; r < out.rooms_seen._length; ++r) assign(out.rooms_seen._buffer[r], in.rooms_seen[r]);
    fill_instances(out.confirmed_objects, in.confirmed_objects, 64);
    out.explored_m2 = static_cast<float>(in.explored_m2);
    out.frontier_count = 0;  // frontiers are the reactive base's; it fills them into FloorInfo itself
    out.plane_z = static_cast<float>(in.plane_z);
    out.explored_m3 = static_cast<float>(in.explored_m3);
    dds::resize_sequence(out.stair_openings, std::min<size_t>(in.stair_openings.size(), 8));
    for (uint32_t o = 0; o < out.stair_openings._length; ++o) {
      const StairOpening& opening = in.stair_openings[o];
      out.stair_openings._buffer[o] = fsnav_msg_StairOpening{static_cast<float>(opening.x), static_cast<float>(opening.y),
                                                             static_cast<float>(opening.area_m2)};
    }
  }
}

}  // namespace

bool MemoryService::leaves_episode(const fsnav_msg_EpisodeSpec& spec) const {
  const bool same_episode = episode_id_ == spec.episode_id && (run_id_ == spec.run_id || run_id_.empty());
  return !episode_id_.empty() && !same_episode;
}

std::optional<ResetEvent> MemoryService::on_episode(const fsnav_msg_EpisodeSpec& spec) {
  if (episode_id_ == spec.episode_id && run_id_ == spec.run_id) return std::nullopt;
  if (episode_id_ == spec.episode_id && run_id_.empty()) {
    run_id_ = spec.run_id;  // writes of this episode came before its spec: keep them
    return std::nullopt;
  }
  ResetEvent event{episode_id_, memory_.keyframes().total(), memory_.grid().cell_count(),
                   memory_.approximate_bytes()};
  previous_episode_id_ = episode_id_;
  episode_id_ = spec.episode_id;
  run_id_ = spec.run_id;
  memory_.reset(spec.ablation.semantic_grid, spec.ablation.occlusion_check);
  arrived_ = ArrivedWrites{};
  return event;
}

WriteOutcome MemoryService::check_episode(const char* episode_id) {
  // Before any spec, the first write names the episode: its spec may arrive after it on another topic.
  if (episode_id_.empty()) episode_id_ = episode_id;
  if (episode_id_ == episode_id) return std::nullopt;
  // The next episode's spec (another topic, another writer) can overtake the last writes of
  // the one that ended: too late to matter, and no sign of a fault.
  if (previous_episode_id_ == episode_id) {
    return Rejection{RejectReason::PreviousEpisode,
                     fmt::format("episode_id = '{}': that episode ended; the memory holds '{}'", episode_id,
                                 episode_id_)};
  }
  return Rejection{RejectReason::WrongEpisode,
                   fmt::format("episode_id = '{}': the memory holds episode '{}'", episode_id, episode_id_)};
}

WriteOutcome MemoryService::counted(WriteOutcome outcome) {
  if (outcome) ++rejected_[static_cast<size_t>(outcome->reason)];
  return outcome;
}

WriteOutcome MemoryService::on_keyframe(const fsnav_msg_Keyframe& keyframe) {
  if (auto wrong = check_episode(keyframe.episode_id)) return counted(wrong);
  arrived_.newest_keyframe_id = std::max<unsigned long>(arrived_.newest_keyframe_id, keyframe.keyframe_id);
  return counted(memory_.add_keyframe(record_of(keyframe)));
}

WriteOutcome MemoryService::on_observation(const fsnav_msg_SemanticObservation& observation) {
  if (auto wrong = check_episode(observation.episode_id)) return counted(wrong);
  WriteOutcome outcome = memory_.add_observation(record_of(observation));
  if (observation.step >= arrived_.newest_observation_step) {
    arrived_.newest_observation_step = observation.step;
    // A rejected observation's keyframe id may be the broken field: never wait for it.
    arrived_.keyframe_of_newest_observation = outcome ? 0 : observation.keyframe_id;
  }
  return counted(std::move(outcome));
}

bool MemoryService::writes_arrived_for(const fsnav_msg_MemoryQuery& query) const {
  if (query.step < 0) return true;
  return episode_id_ == query.episode_id && arrived_.newest_observation_step >= query.step &&
         arrived_.newest_keyframe_id >= arrived_.keyframe_of_newest_observation;
}

uint64_t MemoryService::rejected_total() const { return std::accumulate(rejected_.begin(), rejected_.end(), 0ull); }

void MemoryService::answer(const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply) const {
  assign(reply.episode_id, query.episode_id);
  reply.step = query.step;
  reply.rung = fsnav_msg_RUNG_EMPTY;
  assign(reply.step_context, "");  // an unbounded string is never left null
  auto finish = [&](QueryStatus status, const std::string& message) {
    reply.status = status_of(status);
    assign(reply.message, message);
  };
  if (!episode_id_.empty() && query.episode_id[0] != '\0' && episode_id_ != query.episode_id) {
    finish(QueryStatus::Invalid,
           fmt::format("query for episode '{}': the memory holds episode '{}'", query.episode_id, episode_id_));
    return;
  }
  switch (query.kind) {
    case fsnav_msg_MEMORY_RETRIEVE: {
      const Retrieval r =
          memory_.retrieve(RetrievalQuery{query.floor, query.x, query.y, query.keyframe_id, query.max_items});
      reply.rung = rung_of(r.rung);
      assign(reply.room_estimate, r.room.room_type);
      reply.room_confidence = r.room.confidence;
      reply.coverage = r.coverage;
      fill_instances(reply.instances, r.instances, 64);
      dds::resize_sequence(reply.keyframes, std::min<size_t>(r.keyframes.size(), 32));
      for (uint32_t i = 0; i < reply.keyframes._length; ++i) {
        const KeyframeRecord& k = *memory_.keyframes().find(r.keyframes[i].id);
        fill_keyframe_ref(reply.keyframes._buffer[i], k, static_cast<float>(r.keyframes[i].score),
                          memory_.room_label(k));
      }
      finish(r.status, r.message);
      return;
    }
    case fsnav_msg_MEMORY_RECALL_VIEW: {
      const ViewRecall v = memory_.recall_view(query.keyframe_id);
      if (v.keyframe) {
        dds::assign_sequence(reply.jpeg, v.keyframe->jpeg);
        dds::resize_sequence(reply.keyframes, 1);
        fill_keyframe_ref(reply.keyframes._buffer[0], *v.keyframe, 0.0f, memory_.room_label(*v.keyframe));
      }
      finish(v.status, v.message);
      return;
    }
    case fsnav_msg_MEMORY_MONTAGE: {
      const Montage m = memory_.montage(query.floor, query.max_items);
      dds::assign_sequence(reply.jpeg, m.jpeg);
      dds::resize_sequence(reply.keyframes, m.tiles.size());
      for (uint32_t i = 0; i < reply.keyframes._length; ++i) {
        const KeyframeRecord& k = *memory_.keyframes().find(m.tiles[i]);
        fill_keyframe_ref(reply.keyframes._buffer[i], k, 0.0f, memory_.room_label(k));
      }
      finish(m.status, m.message);
      return;
    }
    case fsnav_msg_MEMORY_FLOOR_SUMMARY: {
      const FloorSummaries s = memory_.floor_summaries(query.floor);
      fill_floors(reply, s.floors);
      finish(s.status, s.message);
      return;
    }
    case fsnav_msg_MEMORY_STEP_CONTEXT: {
      const StepContext c = memory_.step_context(query.floor, query.x, query.y);
      assign(reply.step_context, c.text);
      finish(c.status, c.status == QueryStatus::Ok ? "step context" : c.text);
      return;
    }
  }
  finish(QueryStatus::Invalid, fmt::format("unknown query kind {}", static_cast<int>(query.kind)));
}

}  // namespace fsnav::memory_store
