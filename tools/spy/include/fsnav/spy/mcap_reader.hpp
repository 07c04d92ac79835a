#pragma once
// Reads an MCAP file front to back, as fsnav-spy info and replay need it: Schema and Channel
// records wherever they are, Message records loose or inside Chunks (each chunk's CRC
// checked), up to Data End; then the summary up to the Footer and the closing magic.
//
// Damage is reported, not fatal: a chunk whose CRC or compression is wrong is named on
// `problems` and skipped, and a file that ends inside a record (a recorder that crashed or was
// killed) yields every message before that point and says where it stopped.
#include <cstdint>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fsnav/spy/mcap_bytes.hpp"

namespace fsnav::spy::mcap {

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::string data;
};

class Reader {
 public:
  // Checks the magic and the Header; throws McapError when the file is not MCAP.
  Reader(std::istream& in, std::ostream& problems);

  // The next message in file order, or nullopt at the end of the data (or of what is there).
  std::optional<Message> next();

  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  const std::map<uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<uint16_t, Channel>& channels() const { return channels_; }
  // The channel of `message`; nullptr when the file never defined it.
  const Channel* channel_of(const Message& message) const;

  // After next() returned nullopt:
  bool finished() const { return finished_; }      // Footer and closing magic read
  bool torn() const { return torn_; }              // the file ends inside a record
  size_t damaged_chunks() const { return damaged_chunks_; }

 private:
  struct RecordView {
    Op op;
    std::string content;
    uint64_t offset;
    uint32_t crc_before;  // of the data section up to this record
  };
  // The next record of the file; nullopt at its end (torn_ set when it ends mid-record).
  std::optional<RecordView> read_record();
  // Handles one record of the data section; a Message comes back, anything else is absorbed.
  std::optional<Message> absorb(Op op, std::string_view content, const std::string& where);
  void open_chunk(const RecordView& chunk);
  void read_summary();
  bool check_crc(uint32_t expected, uint32_t actual, const std::string& what);

  std::istream& in_;
  std::ostream& problems_;
  uint64_t position_ = 0;
  uint32_t crc_ = 0;  // of the data section so far, for Data End
  std::string profile_, library_;
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;

  std::string chunk_;  // the open chunk's records, uncompressed
  size_t chunk_pos_ = 0;
  uint64_t chunk_offset_ = 0;

  bool data_done_ = false, finished_ = false, torn_ = false;
  size_t damaged_chunks_ = 0;
};

// True when `in` starts with the MCAP magic (the stream is rewound).
bool starts_with_magic(std::istream& in);

}  // namespace fsnav::spy::mcap
