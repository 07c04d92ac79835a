#include "fsnav/common/dds/reader.hpp"

namespace fsnav::dds::internal {

void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  auto* state = static_cast<ReaderListenerState*>(arg);
  if (status.not_alive_count_change > 0 && state->callbacks.on_writer_lost) {
    state->callbacks.on_writer_lost(static_cast<uint32_t>(status.not_alive_count_change), status.alive_count);
  }
}

void on_data_available(dds_entity_t, void* arg) {
  auto* state = static_cast<ReaderListenerState*>(arg);
  if (state->callbacks.on_data) state->callbacks.on_data();
}

}  // namespace fsnav::dds::internal
