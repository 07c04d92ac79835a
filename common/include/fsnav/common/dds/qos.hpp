#pragma once
// The QoS profiles of DESIGN.md §3.
#include <dds/dds.h>

#include <cstdint>

namespace fsnav::dds {

enum class QosProfile {
  Sensor,   // RELIABLE + KEEP_LAST(2): observations, perception, traces
  State,    // RELIABLE + TRANSIENT_LOCAL + KEEP_LAST(depth): episode control, results, commands
  Request,  // RELIABLE + KEEP_LAST(depth), volatile: request/reply pairs
};

struct QosOptions {
  QosProfile profile = QosProfile::Sensor;
  int32_t depth = 0;  // 0 = the profile's default
};

constexpr int64_t kLivelinessLease = DDS_SECS(1);

// RAII owner of a dds_qos_t.
class Qos {
 public:
  explicit Qos(QosOptions options);
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  const dds_qos_t* get() const { return qos_; }
  dds_qos_t* get() { return qos_; }

 private:
  dds_qos_t* qos_;
};

int32_t default_depth(QosProfile profile);

}  // namespace fsnav::dds
