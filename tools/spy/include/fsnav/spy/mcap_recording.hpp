#pragma once
// fsnav recordings as MCAP: one `omgidl` schema per DDS type (name fsnav::msg::<Type>, data
// the text of idl/fsnav.idl), one `cdr` channel per topic, and each sample's serialized
// bytes as the stack sent them. Log time is when the recorder took the sample, publish time
// the writer's source timestamp. fsnav-spy record writes it, info and replay read it back.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <map>
#include <ostream>
#include <string>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/spy/mcap_writer.hpp"
#include "fsnav/spy/recorder.hpp"
#include "fsnav/spy/serialized_samples.hpp"

namespace fsnav::spy {

// The MCAP writer as the recorder uses it: topics by name, with their types checked against
// the IDL the file will carry.
class McapRecordingWriter {
 public:
  McapRecordingWriter(std::ostream& out, mcap::WriterOptions options);
  // Throws mcap::McapError when `type` is not a struct of idl/fsnav.idl: readers of the file
  // could not decode its messages.
  void add_topic(const std::string& topic, const std::string& type, int domain);
  // Throws mcap::McapError for a topic that was not added.
  void write(const std::string& topic, const SerializedSample& sample);
  void finish_chunk() { writer_.finish_chunk(); }
  void close() { writer_.close(); }
  size_t chunks_written() const { return writer_.chunks_written(); }

 private:
  struct Topic {
    uint16_t channel;
    uint32_t sequence = 0;
  };
  mcap::Writer writer_;
  std::map<std::string, uint16_t> schemas_;  // by type
  std::map<std::string, Topic> topics_;
};

// Records like record() (recorder.hpp), into an MCAP file; chunks close at least every
// `chunk_period`, which bounds what a crash loses.
TopicCounts record_mcap(const dds::Participant& participant, const RecordOptions& options, std::ostream& out,
                        std::chrono::milliseconds chunk_period = std::chrono::milliseconds(1000));

// Replays an MCAP recording's messages as they are. Channels that are not fsnav topics
// with their own type (another tool's file, a renamed type) are named on `problems` and
// skipped; so are messages Cyclone rejects as CDR of their type (counted as malformed).
ReplaySummary replay_mcap(const dds::Participant& participant, std::istream& in, const ReplayOptions& options,
                          std::ostream& problems);

struct McapRecordingInfo {
  std::string library;
  double duration_s = 0;  // first to last log time
  TopicCounts messages;   // per channel topic, channels without messages included
  std::map<std::string, std::string> types;  // topic -> schema name
  size_t damaged_chunks = 0;
  bool torn = false;      // the file ends inside a record (the recorder did not close it)
  bool finished = false;  // Footer and closing magic present
};

// Reads the whole file (CRCs checked). Throws mcap::McapError when it is not MCAP.
McapRecordingInfo inspect_mcap(std::istream& in, std::ostream& problems);
void print_mcap_info(const std::string& path, const McapRecordingInfo& info, std::ostream& out);

}  // namespace fsnav::spy
