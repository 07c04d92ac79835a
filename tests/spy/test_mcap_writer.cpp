// The MCAP writer and reader of fsnav-spy (tools/spy/mcap_*.hpp) without DDS: files round-trip
// under each compression with the spec's CRCs and offsets right, and the edge cases a recorder
// meets are handled: topics that never get a message, an observation bigger than a chunk, a
// recorder killed in the middle of a chunk, a type the IDL does not define, and a damaged
// chunk (reported, skipped, the rest read).
#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fsnav/spy/fsnav_idl.hpp"
#include "fsnav/spy/mcap_reader.hpp"
#include "fsnav/spy/mcap_recording.hpp"
#include "fsnav/spy/mcap_writer.hpp"

namespace {

namespace mcap = fsnav::spy::mcap;
using fsnav::spy::McapRecordingWriter;
using fsnav::spy::SerializedSample;

// Bytes that look like a serialized sample: XCDR1 little-endian header, then a body.
std::string cdr_of(const std::string& body) { return std::string("\x00\x01\x00\x00", 4) + body; }

SerializedSample sample(uint64_t t, const std::string& body) { return {cdr_of(body), t - 5, t}; }

struct ReadBack {
  std::vector<mcap::Message> messages;
  std::map<uint16_t, mcap::Channel> channels;
  std::map<uint16_t, mcap::Schema> schemas;
  bool finished = false, torn = false;
  size_t damaged = 0;
  std::string problems;
};

ReadBack read_all(const std::string& bytes) {
  std::istringstream in(bytes);
  std::ostringstream problems;
  mcap::Reader reader(in, problems);
  ReadBack out;
  while (auto message = reader.next()) out.messages.push_back(std::move(*message));
  out.channels = reader.channels();
  out.schemas = reader.schemas();
  out.finished = reader.finished();
  out.torn = reader.torn();
  out.damaged = reader.damaged_chunks();
  out.problems = problems.str();
  return out;
}

uint64_t le(const std::string& bytes, size_t at, int width) {
  uint64_t v = 0;
  for (int i = 0; i < width; ++i) v |= uint64_t(static_cast<uint8_t>(bytes[at + i])) << (8 * i);
  return v;
}

// The offset of the first record with opcode `op`, walking the records after the magic.
size_t first_record(const std::string& file, mcap::Op op) {
  for (size_t at = mcap::kMagic.size(); at + 9 <= file.size(); at += 9 + le(file, at + 1, 8))
    if (file[at] == static_cast<char>(op)) return at;
  return std::string::npos;
}

// A recording of three topics, `n` messages each, with small chunks.
std::string three_topics(mcap::Compression compression, int n, size_t chunk_size = 1 << 10) {
  std::ostringstream out;
  {
    McapRecordingWriter writer(out, {compression, chunk_size});
    writer.add_topic("fsnav/sim/clock", "fsnav::msg::Clock", 7);
    writer.add_topic("fsnav/trace/step", "fsnav::msg::StepTrace", 7);
    writer.add_topic("fsnav/episode/result", "fsnav::msg::EpisodeResult", 7);
    for (int i = 0; i < n; ++i) {
      writer.write("fsnav/sim/clock", sample(1000 + 10 * i, "clock " + std::to_string(i)));
      writer.write("fsnav/trace/step", sample(1001 + 10 * i, std::string(100, char('a' + i % 26))));
    }
    writer.write("fsnav/episode/result", sample(5000000, "result"));
    writer.close();
  }
  return out.str();
}

class McapRoundTrip : public ::testing::TestWithParam<mcap::Compression> {};

TEST_P(McapRoundTrip, MessagesSchemasAndChannelsComeBackInOrder) {
  const auto read = read_all(three_topics(GetParam(), 40));
  EXPECT_TRUE(read.finished);
  EXPECT_FALSE(read.torn);
  EXPECT_EQ(read.problems, "");
  ASSERT_EQ(read.messages.size(), 81u);
  EXPECT_EQ(read.messages[0].data, cdr_of("clock 0"));
  EXPECT_EQ(read.messages[0].log_time, 1000u);
  EXPECT_EQ(read.messages[0].publish_time, 995u);  // the source timestamp
  EXPECT_EQ(read.messages[2].sequence, 1u);        // per channel
  EXPECT_EQ(read.messages[80].data, cdr_of("result"));
  ASSERT_EQ(read.channels.size(), 3u);
  EXPECT_EQ(read.channels.at(2).topic, "fsnav/trace/step");
  EXPECT_EQ(read.channels.at(2).message_encoding, "cdr");
  const auto& schema = read.schemas.at(read.channels.at(2).schema_id);
  EXPECT_EQ(schema.name, "fsnav::msg::StepTrace");
  EXPECT_EQ(schema.encoding, "omgidl");
  EXPECT_EQ(schema.data, fsnav::spy::fsnav_idl());
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(mcap::Compression::Zstd, mcap::Compression::Lz4, mcap::Compression::None),
                         [](const auto& info) {
                           const auto name = mcap::compression_name(info.param);
                           return name.empty() ? std::string("none") : std::string(name);
                         });

TEST(McapWriter, CrcsAndSummaryOffsetsAgreeWithTheBytes) {
  const std::string file = three_topics(mcap::Compression::Zstd, 40);
  ASSERT_EQ(file.substr(file.size() - 8), mcap::kMagic);
  const size_t footer = file.size() - 8 - 29;  // opcode, length, two offsets, CRC
  ASSERT_EQ(file[footer], static_cast<char>(mcap::Op::Footer));
  const uint64_t summary_start = le(file, footer + 9, 8);
  const uint64_t summary_offset_start = le(file, footer + 17, 8);
  const uint32_t summary_crc = static_cast<uint32_t>(le(file, footer + 25, 4));
  EXPECT_EQ(summary_crc, mcap::crc32(std::string_view(file).substr(summary_start, footer + 25 - summary_start)));

  // Data End is the record just before the summary; its CRC covers everything before it.
  const size_t data_end = summary_start - 13;
  ASSERT_EQ(file[data_end], static_cast<char>(mcap::Op::DataEnd));
  EXPECT_EQ(le(file, data_end + 9, 4), mcap::crc32(std::string_view(file).substr(0, data_end)));

  // Each Summary Offset points at a group of records of its opcode that ends where the next begins.
  std::vector<uint8_t> groups;
  for (size_t at = summary_offset_start; at < footer; at += 9 + 17) {
    ASSERT_EQ(file[at], static_cast<char>(mcap::Op::SummaryOffset));
    const auto op = static_cast<uint8_t>(file[at + 9]);
    const uint64_t start = le(file, at + 10, 8), length = le(file, at + 18, 8);
    EXPECT_EQ(static_cast<uint8_t>(file[start]), op);
    EXPECT_LE(start + length, summary_offset_start);
    groups.push_back(op);
  }
  EXPECT_EQ(groups, (std::vector<uint8_t>{0x03, 0x04, 0x0b, 0x08}));  // schemas, channels, statistics, chunk indexes
}

// Topics that never get a message are still channels of the file, with their schemas, and the
// file has no chunk at all: an empty chunk would carry zero times into the index.
TEST(McapWriter, EmptyTopicsAreChannelsWithoutChunks) {
  std::ostringstream out;
  McapRecordingWriter writer(out, {});
  writer.add_topic("fsnav/sim/clock", "fsnav::msg::Clock", 7);
  writer.add_topic("fsnav/episode/result", "fsnav::msg::EpisodeResult", 7);
  writer.finish_chunk();  // the recorder's periodic flush, with nothing to flush
  writer.close();
  const auto read = read_all(out.str());
  EXPECT_TRUE(read.finished);
  EXPECT_TRUE(read.messages.empty());
  ASSERT_EQ(read.channels.size(), 2u);
  EXPECT_EQ(read.schemas.size(), 2u);
  EXPECT_EQ(writer.chunks_written(), 0u);

  std::istringstream in(out.str());
  std::ostringstream problems;
  const auto info = fsnav::spy::inspect_mcap(in, problems);
  EXPECT_EQ(info.messages.at("fsnav/sim/clock"), 0u);
  EXPECT_EQ(info.messages.at("fsnav/episode/result"), 0u);
  EXPECT_EQ(info.duration_s, 0);
}

TEST(McapWriter, HugeObservationGetsAChunkOfItsOwn) {
  std::ostringstream out;
  mcap::Writer writer(out, {mcap::Compression::Zstd, 1 << 20});
  const uint16_t schema = writer.add_schema("fsnav::msg::Observation", "omgidl", "struct Observation {};");
  const uint16_t channel = writer.add_channel(schema, "fsnav/sensors/observation", "cdr");
  std::string huge(12 << 20, '\0');
  for (size_t i = 0; i < huge.size(); ++i) huge[i] = static_cast<char>((i * 2654435761u) >> 13);
  writer.write(channel, 0, 10, 10, "small before");
  writer.write(channel, 1, 20, 20, huge);
  EXPECT_EQ(writer.chunks_written(), 2u);  // the small one closed first, the huge one at once
  writer.write(channel, 2, 30, 30, "small after");
  writer.close();
  EXPECT_EQ(writer.chunks_written(), 3u);
  const auto read = read_all(out.str());
  ASSERT_EQ(read.messages.size(), 3u);
  EXPECT_EQ(read.messages[1].data.size(), huge.size());
  EXPECT_TRUE(read.messages[1].data == huge);
  EXPECT_EQ(read.messages[2].data, "small after");
}

// A recorder killed mid-chunk: the bytes on disk end after the last closed chunk (or inside
// it, when the kill came during its write). Every closed chunk is read; the cut is named.
TEST(McapWriter, CrashMidChunkKeepsEveryClosedChunk) {
  std::ostringstream out;
  // Closed only at the end of the test: the bytes taken before that are what a kill leaves.
  auto writer = std::make_unique<McapRecordingWriter>(out, mcap::WriterOptions{mcap::Compression::Zstd, 1 << 10});
  writer->add_topic("fsnav/trace/step", "fsnav::msg::StepTrace", 7);
  int written = 0;
  std::vector<size_t> chunk_ends;
  while (chunk_ends.size() < 2) {
    const size_t before = out.str().size();
    writer->write("fsnav/trace/step", sample(100 + written, std::string(300, 'x') + std::to_string(written)));
    ++written;
    if (out.str().size() != before) chunk_ends.push_back(out.str().size());
  }
  writer->write("fsnav/trace/step", sample(999, "in the open chunk"));  // never reaches the file
  const std::string on_disk = out.str();

  // The write that closed the second chunk went into the third, still open.
  const auto whole = read_all(on_disk);
  EXPECT_FALSE(whole.finished);
  EXPECT_FALSE(whole.torn);
  EXPECT_EQ(whole.messages.size(), static_cast<size_t>(written - 1));
  EXPECT_EQ(whole.messages.back().log_time, static_cast<uint64_t>(100 + written - 2));

  // Cut inside the second chunk: the first chunk's messages, and a clear word on where it stopped.
  const size_t second_chunk_start = chunk_ends[0];
  const auto cut = read_all(on_disk.substr(0, second_chunk_start + 40));
  EXPECT_TRUE(cut.torn);
  EXPECT_GT(cut.messages.size(), 0u);
  EXPECT_LT(cut.messages.size(), whole.messages.size());
  EXPECT_NE(cut.problems.find("not closed"), std::string::npos) << cut.problems;
}

TEST(McapWriter, UnknownTypeIsRefusedByName) {
  std::ostringstream out;
  McapRecordingWriter writer(out, {});
  writer.add_topic("fsnav/sim/clock", "fsnav::msg::Clock", 7);
  try {
    writer.add_topic("fsnav/sim/weather", "fsnav::msg::Weather", 7);
    FAIL() << "an unknown type was accepted";
  } catch (const mcap::McapError& e) {
    EXPECT_NE(std::string(e.what()).find("'fsnav::msg::Weather' is not a struct of idl/fsnav.idl"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(writer.add_topic("other", "geometry_msgs::msg::Pose", 7), mcap::McapError);
  EXPECT_THROW(writer.write("fsnav/sim/weather", sample(1, "x")), mcap::McapError);
  writer.write("fsnav/sim/clock", sample(1, "tick"));
  writer.close();
  const auto read = read_all(out.str());
  EXPECT_EQ(read.channels.size(), 1u);  // nothing half-written for the refused topic
  EXPECT_EQ(read.messages.size(), 1u);
}

TEST(McapReader, DamagedChunkIsNamedAndSkippedTheRestRead) {
  std::string file = three_topics(mcap::Compression::None, 40);
  // The first chunk's records start after its fixed fields; flip a byte of a message body.
  const size_t first_chunk = first_record(file, mcap::Op::Chunk);
  ASSERT_NE(first_chunk, std::string::npos);
  file[first_chunk + 9 + 8 + 8 + 8 + 4 + 4 + 8 + 60] ^= 0x55;
  const auto read = read_all(file);
  EXPECT_EQ(read.damaged, 1u);
  EXPECT_NE(read.problems.find("CRC mismatch"), std::string::npos) << read.problems;
  EXPECT_GT(read.messages.size(), 40u);  // the other chunks
  EXPECT_LT(read.messages.size(), 81u);
  EXPECT_TRUE(read.finished);
}

TEST(McapReader, NotMcapIsRefused) {
  std::istringstream in("{\"format\":\"fsnav-recording/1\"}\n");
  std::ostringstream problems;
  EXPECT_THROW(mcap::Reader(in, problems), mcap::McapError);
  std::istringstream empty("");
  EXPECT_THROW(mcap::Reader(empty, problems), mcap::McapError);
}

TEST(FsnavIdl, EveryTopicTypeIsAStructOfTheEmbeddedIdl) {
  for (const auto& codec : fsnav::spy::topic_codecs()) EXPECT_TRUE(fsnav::spy::idl_defines_struct(codec->type())) << codec->type();
  EXPECT_FALSE(fsnav::spy::idl_defines_struct("fsnav::msg::OdomPos"));  // a prefix of OdomPose
  EXPECT_FALSE(fsnav::spy::idl_defines_struct("fsnav::msg::"));
  EXPECT_FALSE(fsnav::spy::idl_defines_struct("OdomPose"));
}

}  // namespace
