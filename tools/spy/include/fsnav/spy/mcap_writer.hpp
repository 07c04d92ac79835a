#pragma once
// An MCAP writer (spec version 0): Header; Schema and Channel records in the data section
// as they are added; Message records in compressed Chunks, each followed by its Message
// Index records; then Data End, a Summary (schemas, channels, statistics, chunk indexes),
// Summary Offsets and the Footer. Every CRC the spec defines is filled in.
//
// Crash safety: a chunk and its indexes are written and flushed as soon as it closes, and
// nothing else is pending then, so a file cut anywhere holds every closed chunk whole.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "fsnav/spy/mcap_bytes.hpp"

namespace fsnav::spy::mcap {

struct WriterOptions {
  Compression compression = Compression::Zstd;
  // A chunk closes once its records reach this size (uncompressed); a larger message gets
  // a chunk of its own rather than growing the one before it.
  size_t chunk_size = 4 << 20;
  std::string profile;  // the Header's profile ("" : none of the registry's)
  std::string library = "fsnav-spy";
};

class Writer {
 public:
  // Writes the magic and the Header.
  Writer(std::ostream& out, WriterOptions options);
  // Finishes the file when close() was not called (an exception unwinding the recorder).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids start at 1 (0 means "no schema" in the spec).
  uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  uint16_t add_channel(uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                       const std::map<std::string, std::string>& metadata = {});

  // Times are nanoseconds since the Unix epoch. Throws McapError for an unknown channel.
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
             std::string_view data);

  // Closes the open chunk (if it has messages) and flushes: the recorder calls this
  // periodically so that a crash loses at most that period.
  void finish_chunk();
  // Writes the summary and the footer. Idempotent.
  void close();

  size_t chunks_written() const { return chunk_indexes_.size(); }
  uint64_t bytes_written() const { return position_; }

 private:
  struct Chunk {
    std::string records;
    uint64_t start = 0, end = 0;
    std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> index;  // channel -> (log time, offset)
    bool empty() const { return records.empty(); }
  };

  void emit(std::string_view bytes);
  void emit_record(Op op, std::string_view content);
  // The summary group of one opcode, remembered for its Summary Offset record.
  void emit_group(Op op, const std::vector<std::string>& contents);

  std::ostream& out_;
  WriterOptions options_;
  uint64_t position_ = 0;
  uint32_t data_crc_ = 0;  // of every byte so far, for Data End
  bool closed_ = false;

  std::vector<std::string> schema_records_;   // contents, for the summary
  std::vector<std::string> channel_records_;  // contents, for the summary
  std::map<uint16_t, uint64_t> channel_counts_;
  std::vector<std::string> chunk_indexes_;
  uint64_t message_count_ = 0, first_time_ = UINT64_MAX, last_time_ = 0;
  Chunk chunk_;

  struct Group {
    Op op;
    uint64_t start, length;
  };
  std::vector<Group> groups_;
};

}  // namespace fsnav::spy::mcap
