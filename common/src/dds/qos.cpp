#include "fsnav/common/dds/qos.hpp"

namespace fsnav::dds {

int32_t default_depth(QosProfile profile) {
  switch (profile) {
    case QosProfile::Sensor: return 2;
    case QosProfile::State: return 8;
    case QosProfile::Request: return 32;
  }
  return 2;
}

Qos::Qos(QosOptions options) : qos_(dds_create_qos()) {
  const int32_t depth = options.depth > 0 ? options.depth : default_depth(options.profile);
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, kLivelinessLease);
  if (options.profile == QosProfile::State) {
    dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
    // Without this a late joiner gets one sample per instance, whatever the history depth.
    dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
  }
}

Qos::~Qos() { dds_delete_qos(qos_); }

}  // namespace fsnav::dds
