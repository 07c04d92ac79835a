#include "fsnav/spy/mcap_reader.hpp"

namespace fsnav::spy::mcap {

namespace {

std::string at(uint64_t offset) { return "byte " + std::to_string(offset); }

}  // namespace

bool starts_with_magic(std::istream& in) {
  std::string magic(kMagic.size(), '\0');
  in.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  const bool yes = in.gcount() == static_cast<std::streamsize>(magic.size()) && magic == kMagic;
  in.clear();
  in.seekg(0);
  return yes;
}

Reader::Reader(std::istream& in, std::ostream& problems) : in_(in), problems_(problems) {
  std::string magic(kMagic.size(), '\0');
  in_.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (in_.gcount() != static_cast<std::streamsize>(magic.size()) || magic != kMagic)
    throw McapError("not an MCAP file (no MCAP magic at its start)");
  crc_ = crc32(magic);
  position_ = magic.size();
  const auto header = read_record();
  if (!header || header->op != Op::Header) throw McapError("no Header record after the magic");
  FieldReader fields(header->content, "Header");
  profile_ = fields.string();
  library_ = fields.string();
}

const Channel* Reader::channel_of(const Message& message) const {
  const auto it = channels_.find(message.channel_id);
  return it == channels_.end() ? nullptr : &it->second;
}

std::optional<Reader::RecordView> Reader::read_record() {
  const uint64_t offset = position_;
  char prefix[kRecordPrefix];
  in_.read(prefix, kRecordPrefix);
  const auto got = static_cast<size_t>(in_.gcount());
  if (got == 0) return std::nullopt;
  const auto record_end = [&] {
    torn_ = true;
    problems_ << "the file ends inside the record at " << at(offset)
              << ": the recording was not closed (the recorder crashed or was killed); read up to there\n";
    return std::nullopt;
  };
  if (got < kRecordPrefix) return record_end();
  FieldReader fields(std::string_view(prefix, kRecordPrefix), "record prefix");
  const auto op = static_cast<Op>(fields.u8());
  const uint64_t length = fields.u64();
  // A length no real file has (a torn or foreign byte stream) must not become an allocation.
  constexpr uint64_t kLongestRecord = uint64_t(1) << 36;
  if (length > kLongestRecord) {
    torn_ = true;
    problems_ << "record at " << at(offset) << " claims " << length << " bytes: the file is damaged from there on\n";
    return std::nullopt;
  }
  RecordView record{op, std::string(length, '\0'), offset, crc_};
  in_.read(record.content.data(), static_cast<std::streamsize>(length));
  if (static_cast<uint64_t>(in_.gcount()) != length) return record_end();
  if (!data_done_) crc_ = crc32(record.content, crc32(std::string_view(prefix, kRecordPrefix), crc_));
  position_ += kRecordPrefix + length;
  return record;
}

std::optional<Message> Reader::next() {
  for (;;) {
    if (chunk_pos_ < chunk_.size()) {
      const uint64_t offset = chunk_pos_;
      const std::string where = "chunk at " + at(chunk_offset_) + ", record at " + std::to_string(offset);
      try {
        FieldReader prefix(std::string_view(chunk_).substr(chunk_pos_), where);
        const auto op = static_cast<Op>(prefix.u8());
        const std::string_view content = prefix.raw(prefix.u64());
        chunk_pos_ += kRecordPrefix + content.size();
        if (auto message = absorb(op, content, where)) return message;
      } catch (const McapError& e) {
        problems_ << e.what() << "; the rest of that chunk is skipped\n";
        ++damaged_chunks_;
        chunk_.clear();
        chunk_pos_ = 0;
      }
      continue;
    }
    if (data_done_) return std::nullopt;
    auto record = read_record();
    if (!record) return std::nullopt;
    if (record->op == Op::DataEnd) {
      data_done_ = true;
      try {
        FieldReader fields(record->content, "Data End");
        check_crc(fields.u32(), record->crc_before, "the data section");
      } catch (const McapError& e) {
        problems_ << e.what() << "\n";
      }
      read_summary();
      return std::nullopt;
    }
    if (record->op == Op::Chunk) {
      open_chunk(*record);
      continue;
    }
    try {
      if (auto message = absorb(record->op, record->content, "record at " + at(record->offset))) return message;
    } catch (const McapError& e) {
      problems_ << e.what() << "; skipped\n";
    }
  }
}

std::optional<Message> Reader::absorb(Op op, std::string_view content, const std::string& where) {
  FieldReader fields(content, where);
  switch (op) {
    case Op::Schema: {
      Schema schema;
      schema.id = fields.u16();
      schema.name = fields.string();
      schema.encoding = fields.string();
      schema.data = fields.raw(fields.u32());
      if (schema.id != 0) schemas_[schema.id] = std::move(schema);  // id 0 is invalid: ignored, as the spec says
      return std::nullopt;
    }
    case Op::Channel: {
      Channel channel;
      channel.id = fields.u16();
      channel.schema_id = fields.u16();
      channel.topic = fields.string();
      channel.message_encoding = fields.string();
      channels_[channel.id] = std::move(channel);
      return std::nullopt;
    }
    case Op::Message: {
      Message message;
      message.channel_id = fields.u16();
      message.sequence = fields.u32();
      message.log_time = fields.u64();
      message.publish_time = fields.u64();
      message.data = fields.rest();
      return message;
    }
    default:  // indexes, attachments, metadata, private records: nothing replay or info needs
      return std::nullopt;
  }
}

void Reader::open_chunk(const RecordView& chunk) {
  const std::string where = "chunk at " + at(chunk.offset);
  try {
    FieldReader fields(chunk.content, where);
    fields.u64();  // message start time
    fields.u64();  // message end time
    const uint64_t uncompressed_size = fields.u64();
    const uint32_t uncompressed_crc = fields.u32();
    const Compression compression = compression_from_name(fields.string());
    const std::string_view records = fields.raw(fields.u64());
    std::string data = decompress(compression, records, uncompressed_size);
    if (!check_crc(uncompressed_crc, crc32(data), where)) {
      problems_ << where << ": its messages are skipped\n";
      ++damaged_chunks_;
      return;
    }
    chunk_ = std::move(data);
    chunk_pos_ = 0;
    chunk_offset_ = chunk.offset;
  } catch (const McapError& e) {
    problems_ << where << ": " << e.what() << "; its messages are skipped\n";
    ++damaged_chunks_;
  }
}

bool Reader::check_crc(uint32_t expected, uint32_t actual, const std::string& what) {
  if (expected == 0 || expected == actual) return true;  // 0: the writer computed none
  problems_ << what << ": CRC mismatch (the file says " << expected << ", the bytes give " << actual << ")\n";
  return false;
}

void Reader::read_summary() {
  while (auto record = read_record()) {
    if (record->op != Op::Footer) continue;
    std::string magic(kMagic.size(), '\0');
    in_.read(magic.data(), static_cast<std::streamsize>(magic.size()));
    finished_ = in_.gcount() == static_cast<std::streamsize>(magic.size()) && magic == kMagic;
    if (!finished_) problems_ << "no MCAP magic after the Footer\n";
    return;
  }
  if (!torn_) problems_ << "the summary has no Footer\n";
}

}  // namespace fsnav::spy::mcap
