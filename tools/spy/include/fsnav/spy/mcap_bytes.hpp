#pragma once
// The byte layer of MCAP (https://mcap.dev/spec, version 0): little-endian integers,
// uint32-length-prefixed strings, CRC32 and chunk compression. The writer and the reader
// share it, so both sides agree on every field's width.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fsnav::spy::mcap {

inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

enum class Op : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0a,
  Statistics = 0x0b,
  Metadata = 0x0c,
  MetadataIndex = 0x0d,
  SummaryOffset = 0x0e,
  DataEnd = 0x0f,
};

// A file, record or field that breaks the format; the message says which and where.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// CRC-32 (ISO-HDLC, as zlib's crc32), continued from `crc` over `data`.
uint32_t crc32(std::string_view data, uint32_t crc = 0);

enum class Compression { None, Zstd, Lz4 };

// "", "zstd", "lz4": the names the spec's registry gives.
std::string_view compression_name(Compression compression);
// Throws McapError for a name outside the registry's zstd, lz4 and "".
Compression compression_from_name(std::string_view name);
std::string compress(Compression compression, std::string_view data);
// Throws McapError when `data` does not decompress to exactly `uncompressed_size` bytes.
std::string decompress(Compression compression, std::string_view data, uint64_t uncompressed_size);

// Appends fields to a record's content.
class FieldWriter {
 public:
  FieldWriter& u8(uint8_t v) { return put(v, 1); }
  FieldWriter& u16(uint16_t v) { return put(v, 2); }
  FieldWriter& u32(uint32_t v) { return put(v, 4); }
  FieldWriter& u64(uint64_t v) { return put(v, 8); }
  FieldWriter& string(std::string_view s) {
    u32(static_cast<uint32_t>(s.size()));
    return raw(s);
  }
  FieldWriter& raw(std::string_view s) {
    bytes_.append(s);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }

 private:
  FieldWriter& put(uint64_t v, int width) {
    for (int i = 0; i < width; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    return *this;
  }
  std::string bytes_;
};

// Reads fields from a record's content; a field past its end throws McapError naming `what`.
class FieldReader {
 public:
  FieldReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  uint8_t u8() { return static_cast<uint8_t>(get(1)); }
  uint16_t u16() { return static_cast<uint16_t>(get(2)); }
  uint32_t u32() { return static_cast<uint32_t>(get(4)); }
  uint64_t u64() { return get(8); }
  std::string_view string() { return raw(u32()); }
  std::string_view raw(uint64_t n) {
    need(n);
    const std::string_view out = bytes_.substr(pos_, n);
    pos_ += n;
    return out;
  }
  std::string_view rest() { return raw(bytes_.size() - pos_); }
  bool done() const { return pos_ == bytes_.size(); }

 private:
  void need(uint64_t n) const {
    if (n > bytes_.size() - pos_) throw McapError(what_ + ": a field runs past the end of the record");
  }
  uint64_t get(int width) {
    need(width);
    uint64_t v = 0;
    for (int i = 0; i < width; ++i) v |= uint64_t(static_cast<uint8_t>(bytes_[pos_ + i])) << (8 * i);
    pos_ += width;
    return v;
  }
  std::string_view bytes_;
  std::string what_;
  size_t pos_ = 0;
};

// <opcode><uint64 content length><content>
std::string record(Op op, std::string_view content);
inline constexpr size_t kRecordPrefix = 9;

}  // namespace fsnav::spy::mcap
