#pragma once
// The keyframe store: thumbnails with pose, floor, step and visible objects, under a
// per-floor capacity. Eviction removes the oldest keyframe of the floor being written, so a
// newly entered floor never evicts the memory of earlier ones.
#include <deque>
#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

#include "fsnav/memory_store/records.hpp"

namespace fsnav::memory_store {

class KeyframeStore {
 public:
  explicit KeyframeStore(int per_floor_capacity) : capacity_(static_cast<size_t>(per_floor_capacity)) {}

  bool contains(KeyframeId id) const { return by_id_.count(id) > 0; }
  // Stores a keyframe whose id is not yet stored; returns the id it evicted, if any.
  std::optional<KeyframeId> insert(KeyframeRecord keyframe);
  const KeyframeRecord* find(KeyframeId id) const;

  // The floor's keyframes, oldest first.
  std::vector<const KeyframeRecord*> on_floor(int floor) const;
  size_t count(int floor) const;
  size_t total() const { return by_id_.size(); }
  std::vector<int> floors() const;

  size_t approximate_bytes() const;
  void clear();

 private:
  size_t capacity_;
  std::unordered_map<KeyframeId, KeyframeRecord> by_id_;
  std::map<int, std::deque<KeyframeId>> order_;  // per floor, oldest first
};

}  // namespace fsnav::memory_store
