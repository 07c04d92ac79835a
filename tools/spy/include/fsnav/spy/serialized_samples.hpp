#pragma once
// fsnav samples in their serialized form, through Cyclone's serdata API: what a reader
// received (encapsulation header and XCDR1 body, byte for byte as the writer sent them) and
// how such bytes go out again without being decoded into a C struct and encoded anew.
#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

struct ddsi_sertype;

namespace fsnav::spy {

struct SerializedSample {
  std::string cdr;               // the 4-byte encapsulation header, then the body
  uint64_t source_time_ns = 0;   // the writer's timestamp (Unix epoch)
  uint64_t receive_time_ns = 0;  // when it was taken here (Unix epoch)
};

// Takes every sample with data from `reader` (disposes and unregistrations carry none).
std::vector<SerializedSample> take_serialized(dds_entity_t reader);

// A counted reference to the sertype of a topic. Cyclone 0.10 has no call that returns a
// topic's sertype, but every serdata knows its own: the constructor writes `probe` on `topic`
// under a partition of its own and takes it back through a reader in that partition (nothing
// reaches the stack's readers, which are in the default partition).
class TopicSertype {
 public:
  // Throws std::runtime_error when the probe sample does not come back.
  TopicSertype(dds_entity_t participant, dds_entity_t topic, const void* probe);
  ~TopicSertype();
  TopicSertype(const TopicSertype&) = delete;
  TopicSertype& operator=(const TopicSertype&) = delete;
  const ddsi_sertype* get() const { return type_; }

 private:
  const ddsi_sertype* type_ = nullptr;
};

// Writes `cdr` on `writer` as it is; false when Cyclone finds it is not valid CDR of `type`.
// Throws std::runtime_error when the write itself fails.
bool write_serialized(dds_entity_t writer, const TopicSertype& type, std::string_view cdr);

}  // namespace fsnav::spy
