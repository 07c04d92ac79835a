#include "fsnav/spy/mcap_bytes.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <array>
#include <memory>

namespace fsnav::spy::mcap {

namespace {

constexpr std::array<uint32_t, 256> crc_table() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

constexpr auto kCrcTable = crc_table();

// zstd level 3 (its default) keeps up with a full stack on one core; higher levels do not
// pay for themselves on already-encoded images.
constexpr int kZstdLevel = 3;

std::string zstd_compress(std::string_view data) {
  std::string out(ZSTD_compressBound(data.size()), '\0');
  const size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), kZstdLevel);
  if (ZSTD_isError(n)) throw McapError(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

std::string zstd_decompress(std::string_view data, uint64_t size) {
  std::string out(size, '\0');
  const size_t n = ZSTD_decompress(out.data(), out.size(), data.data(), data.size());
  if (ZSTD_isError(n)) throw McapError(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != size) throw McapError("zstd: decompressed to " + std::to_string(n) + " bytes, not " + std::to_string(size));
  return out;
}

std::string lz4_compress(std::string_view data) {
  LZ4F_preferences_t preferences{};
  preferences.frameInfo.contentSize = data.size();
  std::string out(LZ4F_compressFrameBound(data.size(), &preferences), '\0');
  const size_t n = LZ4F_compressFrame(out.data(), out.size(), data.data(), data.size(), &preferences);
  if (LZ4F_isError(n)) throw McapError(std::string("lz4: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

std::string lz4_decompress(std::string_view data, uint64_t size) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) throw McapError("lz4: no context");
  const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> context(raw, LZ4F_freeDecompressionContext);
  std::string out(size, '\0');
  size_t in_pos = 0, out_pos = 0;
  for (;;) {
    size_t in_n = data.size() - in_pos, out_n = out.size() - out_pos;
    const size_t hint = LZ4F_decompress(context.get(), out.data() + out_pos, &out_n, data.data() + in_pos, &in_n, nullptr);
    if (LZ4F_isError(hint)) throw McapError(std::string("lz4: ") + LZ4F_getErrorName(hint));
    in_pos += in_n;
    out_pos += out_n;
    if (hint == 0) break;  // the frame is complete
    if (in_n == 0 && out_n == 0) throw McapError("lz4: the frame is cut short");
  }
  if (out_pos != size) throw McapError("lz4: decompressed to " + std::to_string(out_pos) + " bytes, not " + std::to_string(size));
  return out;
}

}  // namespace

uint32_t crc32(std::string_view data, uint32_t crc) {
  crc = ~crc;
  for (const char c : data) crc = kCrcTable[(crc ^ static_cast<uint8_t>(c)) & 0xff] ^ (crc >> 8);
  return ~crc;
}

std::string_view compression_name(Compression compression) {
  switch (compression) {
    case Compression::Zstd: return "zstd";
    case Compression::Lz4: return "lz4";
    case Compression::None: break;
  }
  return "";
}

Compression compression_from_name(std::string_view name) {
  if (name == "zstd") return Compression::Zstd;
  if (name == "lz4") return Compression::Lz4;
  if (name.empty()) return Compression::None;
  throw McapError("unknown compression '" + std::string(name) + "' (zstd, lz4 or none)");
}

std::string compress(Compression compression, std::string_view data) {
  switch (compression) {
    case Compression::Zstd: return zstd_compress(data);
    case Compression::Lz4: return lz4_compress(data);
    case Compression::None: break;
  }
  return std::string(data);
}

std::string decompress(Compression compression, std::string_view data, uint64_t uncompressed_size) {
  switch (compression) {
    case Compression::Zstd: return zstd_decompress(data, uncompressed_size);
    case Compression::Lz4: return lz4_decompress(data, uncompressed_size);
    case Compression::None: break;
  }
  if (data.size() != uncompressed_size)
    throw McapError("uncompressed chunk of " + std::to_string(data.size()) + " bytes says " +
                    std::to_string(uncompressed_size));
  return std::string(data);
}

std::string record(Op op, std::string_view content) {
  FieldWriter out;
  out.u8(static_cast<uint8_t>(op)).u64(content.size()).raw(content);
  return std::move(out.bytes());
}

}  // namespace fsnav::spy::mcap
