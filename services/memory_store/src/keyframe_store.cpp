#include "fsnav/memory_store/keyframe_store.hpp"

namespace fsnav::memory_store {

std::optional<KeyframeId> KeyframeStore::insert(KeyframeRecord keyframe) {
  std::optional<KeyframeId> evicted;
  auto& order = order_[keyframe.floor];
  if (order.size() >= capacity_) {
    evicted = order.front();
    by_id_.erase(order.front());
    order.pop_front();
  }
  order.push_back(keyframe.id);
  const KeyframeId id = keyframe.id;
  by_id_.emplace(id, std::move(keyframe));
  return evicted;
}

const KeyframeRecord* KeyframeStore::find(KeyframeId id) const {
  const auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : &it->second;
}

std::vector<const KeyframeRecord*> KeyframeStore::on_floor(int floor) const {
  std::vector<const KeyframeRecord*> out;
  const auto it = order_.find(floor);
  if (it == order_.end()) return out;
  out.reserve(it->second.size());
  for (KeyframeId id : it->second) out.push_back(&by_id_.at(id));
  return out;
}

size_t KeyframeStore::count(int floor) const {
  const auto it = order_.find(floor);
  return it == order_.end() ? 0 : it->second.size();
}

std::vector<int> KeyframeStore::floors() const {
  std::vector<int> out;
  for (const auto& [floor, ids] : order_) out.push_back(floor);
  return out;
}

size_t KeyframeStore::approximate_bytes() const {
  size_t bytes = by_id_.bucket_count() * sizeof(void*);
  for (const auto& [id, k] : by_id_) {
    bytes += sizeof(id) + sizeof(k) + 2 * sizeof(void*) + k.jpeg.capacity();
    for (const auto& s : k.visible_objects) bytes += sizeof(s) + s.category.capacity();
  }
  for (const auto& [floor, ids] : order_) bytes += ids.size() * sizeof(KeyframeId);
  return bytes;
}

void KeyframeStore::clear() {
  by_id_.clear();
  order_.clear();
}

}  // namespace fsnav::memory_store
