#include "fsnav/spy/mcap_writer.hpp"

#include <algorithm>

namespace fsnav::spy::mcap {

Writer::Writer(std::ostream& out, WriterOptions options) : out_(out), options_(std::move(options)) {
  emit(kMagic);
  FieldWriter header;
  header.string(options_.profile).string(options_.library);
  emit_record(Op::Header, header.bytes());
  out_.flush();
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; the stream's state tells the caller
  }
}

uint16_t Writer::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  const auto id = static_cast<uint16_t>(schema_records_.size() + 1);
  FieldWriter schema;
  schema.u16(id).string(name).string(encoding).u32(static_cast<uint32_t>(data.size())).raw(data);
  emit_record(Op::Schema, schema.bytes());
  schema_records_.push_back(std::move(schema.bytes()));
  return id;
}

uint16_t Writer::add_channel(uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                             const std::map<std::string, std::string>& metadata) {
  if (schema_id > schema_records_.size()) throw McapError("channel '" + std::string(topic) + "': no schema " + std::to_string(schema_id));
  const auto id = static_cast<uint16_t>(channel_records_.size() + 1);
  FieldWriter entries;
  for (const auto& [key, value] : metadata) entries.string(key).string(value);
  FieldWriter channel;
  channel.u16(id).u16(schema_id).string(topic).string(message_encoding).u32(static_cast<uint32_t>(entries.bytes().size()))
      .raw(entries.bytes());
  emit_record(Op::Channel, channel.bytes());
  channel_records_.push_back(std::move(channel.bytes()));
  channel_counts_[id] = 0;
  return id;
}

void Writer::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
                   std::string_view data) {
  if (closed_) throw McapError("write after close");
  if (channel_id == 0 || channel_id > channel_records_.size())
    throw McapError("message on unknown channel " + std::to_string(channel_id));
  const size_t record_size = kRecordPrefix + 22 + data.size();
  if (!chunk_.empty() && chunk_.records.size() + record_size > options_.chunk_size) finish_chunk();

  if (chunk_.empty()) chunk_.start = log_time;
  chunk_.start = std::min(chunk_.start, log_time);
  chunk_.end = std::max(chunk_.end, log_time);
  chunk_.index[channel_id].emplace_back(log_time, chunk_.records.size());
  FieldWriter message;
  message.u8(static_cast<uint8_t>(Op::Message)).u64(22 + data.size()).u16(channel_id).u32(sequence).u64(log_time)
      .u64(publish_time);
  chunk_.records += message.bytes();
  chunk_.records.append(data);

  ++channel_counts_[channel_id];
  ++message_count_;
  first_time_ = std::min(first_time_, log_time);
  last_time_ = std::max(last_time_, log_time);
  if (chunk_.records.size() >= options_.chunk_size) finish_chunk();
}

void Writer::finish_chunk() {
  if (chunk_.empty()) {
    out_.flush();
    return;
  }
  const std::string compressed = compress(options_.compression, chunk_.records);
  const std::string_view compression = compression_name(options_.compression);
  FieldWriter chunk;
  chunk.u64(chunk_.start).u64(chunk_.end).u64(chunk_.records.size()).u32(crc32(chunk_.records)).string(compression)
      .u64(compressed.size());
  const uint64_t chunk_start = position_;
  // The content is emitted in two parts so the compressed bytes are not copied once more.
  FieldWriter prefix;
  prefix.u8(static_cast<uint8_t>(Op::Chunk)).u64(chunk.bytes().size() + compressed.size());
  emit(prefix.bytes());
  emit(chunk.bytes());
  emit(compressed);
  const uint64_t chunk_length = position_ - chunk_start;

  FieldWriter offsets;
  const uint64_t indexes_start = position_;
  for (const auto& [channel, entries] : chunk_.index) {
    offsets.u16(channel).u64(position_);
    FieldWriter index;
    index.u16(channel).u32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) index.u64(time).u64(offset);
    emit_record(Op::MessageIndex, index.bytes());
  }
  FieldWriter chunk_index;
  chunk_index.u64(chunk_.start).u64(chunk_.end).u64(chunk_start).u64(chunk_length)
      .u32(static_cast<uint32_t>(offsets.bytes().size())).raw(offsets.bytes()).u64(position_ - indexes_start)
      .string(compression).u64(compressed.size()).u64(chunk_.records.size());
  chunk_indexes_.push_back(std::move(chunk_index.bytes()));
  chunk_ = Chunk{};
  out_.flush();
}

void Writer::close() {
  if (closed_) return;
  finish_chunk();
  closed_ = true;
  FieldWriter data_end;
  data_end.u32(data_crc_);
  emit_record(Op::DataEnd, data_end.bytes());

  const uint64_t summary_start = position_;
  data_crc_ = 0;  // from here on: the summary CRC
  emit_group(Op::Schema, schema_records_);
  emit_group(Op::Channel, channel_records_);
  FieldWriter counts;
  for (const auto& [channel, n] : channel_counts_) counts.u16(channel).u64(n);
  FieldWriter statistics;
  const bool any = message_count_ > 0;
  statistics.u64(message_count_).u16(static_cast<uint16_t>(schema_records_.size()))
      .u32(static_cast<uint32_t>(channel_records_.size())).u32(0).u32(0).u32(static_cast<uint32_t>(chunk_indexes_.size()))
      .u64(any ? first_time_ : 0).u64(any ? last_time_ : 0).u32(static_cast<uint32_t>(counts.bytes().size()))
      .raw(counts.bytes());
  emit_group(Op::Statistics, {statistics.bytes()});
  emit_group(Op::ChunkIndex, chunk_indexes_);

  const uint64_t summary_offset_start = position_;
  for (const Group& group : groups_) {
    FieldWriter offset;
    offset.u8(static_cast<uint8_t>(group.op)).u64(group.start).u64(group.length);
    emit_record(Op::SummaryOffset, offset.bytes());
  }
  const bool has_summary = summary_offset_start > summary_start;
  FieldWriter footer;
  footer.u8(static_cast<uint8_t>(Op::Footer)).u64(20).u64(has_summary ? summary_start : 0)
      .u64(groups_.empty() ? 0 : summary_offset_start);
  emit(footer.bytes());
  FieldWriter footer_crc;
  footer_crc.u32(data_crc_);
  emit(footer_crc.bytes());
  emit(kMagic);
  out_.flush();
}

void Writer::emit(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc32(bytes, data_crc_);
  position_ += bytes.size();
}

void Writer::emit_record(Op op, std::string_view content) {
  FieldWriter prefix;
  prefix.u8(static_cast<uint8_t>(op)).u64(content.size());
  emit(prefix.bytes());
  emit(content);
}

void Writer::emit_group(Op op, const std::vector<std::string>& contents) {
  if (contents.empty()) return;
  const uint64_t start = position_;
  for (const auto& content : contents) emit_record(op, content);
  groups_.push_back({op, start, position_ - start});
}

}  // namespace fsnav::spy::mcap
