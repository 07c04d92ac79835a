#pragma once
// Latency histograms per (backend, purpose): fixed upper bounds in seconds plus one
// overflow bucket, so counts has bounds + 1 entries.
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "vlm.pb.h"

namespace fsnav::vlm_proxy {

class LatencyHistograms {
 public:
  // `bounds_s` must be strictly increasing (ProxySettings validates it).
  explicit LatencyHistograms(std::vector<double> bounds_s) : bounds_s_(std::move(bounds_s)) {}

  void record(const std::string& backend, vlm::Purpose purpose, double seconds);
  std::vector<vlm::LatencyHistogram> snapshot() const;

 private:
  std::vector<double> bounds_s_;
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, std::vector<uint64_t>> counts_;
};

}  // namespace fsnav::vlm_proxy
