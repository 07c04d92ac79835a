#pragma once
// The recording file: JSON lines, a header then one line per sample.
//   {"format": "fsnav-recording/1", "domain": 3, "started_utc": "2024-...Z",
//    "topics": [{"name": "fsnav/trace/step", "type": "fsnav::msg::StepTrace"}, ...]}
//   {"t": 0.125, "topic": "fsnav/trace/step", "sample": {...full sample...}}
// "t" is seconds since the recorder started. RecordingReader reads it back: a malformed
// line (bad JSON, unknown topic, a field that does not fit the IDL) is reported with its
// line number and field path, counted and skipped; a torn last line (the recorder was
// killed mid-write) is noted, not counted as malformed.
#include <cstddef>
#include <istream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsnav/spy/topic_codec.hpp"

namespace fsnav::spy {

inline constexpr const char* kRecordingFormat = "fsnav-recording/1";

struct RecordedTopic {
  std::string name;
  std::string type;
};

struct RecordingHeader {
  int domain = 0;
  std::string started_utc;
  std::vector<RecordedTopic> topics;
};

// A header that cannot be read: the file is not a recording this tool can replay.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The header line, without its newline ("format" first, for `head -1`).
std::string header_line(const RecordingHeader& header);
// Throws RecordingError naming what is wrong.
RecordingHeader parse_header(const std::string& line);
// One sample line, without its newline.
std::string sample_line(double t, const std::string& topic, const nlohmann::json& sample);

struct RecordedSample {
  size_t line = 0;
  double t = 0;
  const TopicCodec* codec = nullptr;
  std::unique_ptr<DecodedSample> sample;
};

class RecordingReader {
 public:
  // Reads the header (throws RecordingError). Problems with later lines go to `problems`,
  // one line each. An empty `selected` keeps every topic; otherwise lines of other topics
  // are skipped unread.
  RecordingReader(std::istream& in, const std::vector<std::unique_ptr<TopicCodec>>& codecs,
                  std::set<std::string> selected, std::ostream& problems);

  const RecordingHeader& header() const { return header_; }
  // The next good sample, or nullopt at the end of the file.
  std::optional<RecordedSample> next();

  size_t malformed() const { return malformed_; }
  bool torn_tail() const { return torn_tail_; }

 private:
  // The sample of one line; nullopt when it is skipped (malformed, torn or not selected).
  std::optional<RecordedSample> decode(const std::string& text, bool last_without_newline);
  // Counts and reports a malformed line.
  std::nullopt_t reject(const std::string& problem);

  std::istream& in_;
  const std::vector<std::unique_ptr<TopicCodec>>& codecs_;
  std::set<std::string> selected_;
  std::ostream& problems_;
  RecordingHeader header_;
  size_t line_ = 1;
  size_t malformed_ = 0;
  bool torn_tail_ = false;
};

}  // namespace fsnav::spy
