#pragma once
// fsnav-spy record / replay / info over recording.hpp's file format.
#include <chrono>
#include <cstddef>
#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/spy/mcap_bytes.hpp"
#include "fsnav/spy/recording.hpp"

namespace fsnav::spy {

using TopicCounts = std::map<std::string, size_t>;

struct RecordOptions {
  std::vector<std::string> topics;  // empty: every fsnav topic
  double duration_s = 0;            // 0: until shutdown is requested (Ctrl-C, SIGTERM)
  mcap::Compression compression = mcap::Compression::Zstd;  // MCAP only
};

enum class RecordingFormat { JsonLines, Mcap };

// By the file's extension: .mcap or .jsonl. Throws std::invalid_argument for any other.
RecordingFormat format_of(const std::string& path);

// Subscribes to the topics and writes every sample to `out` as it comes, flushing after each
// batch, until shutdown or the duration. Throws std::invalid_argument for a name that is not an
// fsnav topic. Returns the samples written per topic.
TopicCounts record(const dds::Participant& participant, const RecordOptions& options, std::ostream& out);

struct ReplayOptions {
  double rate = 1;                   // recorded timing scaled by 1/rate; 0: as fast as possible
  std::vector<std::string> topics;   // empty: every topic in the recording
  std::chrono::milliseconds discovery{2000};  // longest wait for a reader of each topic
};

struct ReplaySummary {
  TopicCounts published;
  size_t malformed = 0;
  bool torn_tail = false;
};

// Publishes the recording's samples on their topics with the recorded timing. Malformed lines
// are reported to `problems` and skipped. Throws RecordingError when the header is unreadable.
ReplaySummary replay(const dds::Participant& participant, std::istream& in, const ReplayOptions& options,
                     std::ostream& problems);

struct RecordingInfo {
  RecordingHeader header;
  double duration_s = 0;  // "t" of the last good sample
  TopicCounts samples;
  size_t malformed = 0;
  bool torn_tail = false;
};

// Reads (and decodes) the whole recording. Throws RecordingError when the header is unreadable.
RecordingInfo inspect(std::istream& in, std::ostream& problems);

// "fsnav/trace/step 120, fsnav/episode/result 1" (or "none").
std::string counts_text(const TopicCounts& counts);

}  // namespace fsnav::spy
