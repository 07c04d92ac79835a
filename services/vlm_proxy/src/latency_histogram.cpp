#include "fsnav/vlm_proxy/latency_histogram.hpp"

#include <algorithm>

namespace fsnav::vlm_proxy {

void LatencyHistograms::record(const std::string& backend, vlm::Purpose purpose, double seconds) {
  const size_t bucket = std::lower_bound(bounds_s_.begin(), bounds_s_.end(), seconds) - bounds_s_.begin();
  std::lock_guard lock(mutex_);
  auto& counts = counts_[{backend, static_cast<int>(purpose)}];
  counts.resize(bounds_s_.size() + 1, 0);
  ++counts[bucket];
}

std::vector<vlm::LatencyHistogram> LatencyHistograms::snapshot() const {
  std::lock_guard lock(mutex_);
  std::vector<vlm::LatencyHistogram> out;
  for (const auto& [key, counts] : counts_) {
    vlm::LatencyHistogram& h = out.emplace_back();
    h.set_backend(key.first);
    h.set_purpose(static_cast<vlm::Purpose>(key.second));
    for (double b : bounds_s_) h.add_bounds_s(b);
    for (uint64_t n : counts) h.add_counts(n);
  }
  return out;
}

}  // namespace fsnav::vlm_proxy
