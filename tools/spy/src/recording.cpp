#include "fsnav/spy/recording.hpp"

#include <string>

#include "fsnav/json_fields/json_fields.hpp"

#include "fsnav/spy/sample_reader.hpp"

namespace fsnav::spy {

std::string header_line(const RecordingHeader& header) {
  nlohmann::ordered_json topics = nlohmann::ordered_json::array();
  for (const auto& topic : header.topics) topics.push_back({{"name", topic.name}, {"type", topic.type}});
  const nlohmann::ordered_json line{{"format", kRecordingFormat},
                                    {"domain", header.domain},
                                    {"started_utc", header.started_utc},
                                    {"topics", topics}};
  return line.dump();
}

RecordingHeader parse_header(const std::string& line) {
  const auto json = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) throw RecordingError("line 1: the header is not a JSON object");
  RecordingHeader header;
  try {
    const json_fields::Field root(json, "line 1");
    root["format"].one_of({kRecordingFormat});
    header.domain = root["domain"].integer();
    header.started_utc = root["started_utc"].text();
    for (const auto& topic : root["topics"].items())
      header.topics.push_back({topic["name"].non_empty_text(), topic["type"].non_empty_text()});
  } catch (const json_fields::FieldError& e) {
    throw RecordingError(e.what());
  }
  return header;
}

std::string sample_line(double t, const std::string& topic, const nlohmann::json& sample) {
  // Written by hand to keep "t" and "topic" ahead of a large sample (and not copy it).
  return "{\"t\":" + nlohmann::json(t).dump() + ",\"topic\":" + nlohmann::json(topic).dump() +
         ",\"sample\":" + sample.dump() + "}";
}

RecordingReader::RecordingReader(std::istream& in, const std::vector<std::unique_ptr<TopicCodec>>& codecs,
                                 std::set<std::string> selected, std::ostream& problems)
    : in_(in), codecs_(codecs), selected_(std::move(selected)), problems_(problems) {
  std::string first;
  if (!std::getline(in_, first)) throw RecordingError("empty file: no header line");
  header_ = parse_header(first);
}

std::optional<RecordedSample> RecordingReader::next() {
  std::string text;
  while (std::getline(in_, text)) {
    ++line_;
    if (text.empty()) continue;
    if (auto sample = decode(text, in_.eof())) return sample;
  }
  return std::nullopt;
}

std::nullopt_t RecordingReader::reject(const std::string& problem) {
  ++malformed_;
  problems_ << "line " << line_ << ": " << problem << "\n";
  return std::nullopt;
}

std::optional<RecordedSample> RecordingReader::decode(const std::string& text, bool last_without_newline) {
  const auto json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() && last_without_newline) {
    torn_tail_ = true;  // a recorder killed mid-write; everything before it is whole
    problems_ << "line " << line_ << ": torn last line ignored\n";
    return std::nullopt;
  }
  if (json.is_discarded()) return reject("not valid JSON");
  if (!json.is_object()) return reject("not a JSON object");
  const json_fields::Field root(json, "line " + std::to_string(line_));
  try {
    const json_fields::Field time = root["t"];
    const double t = time.number();
    if (t < 0) time.fail_got("must be a time in seconds >= 0");
    const std::string name = root["topic"].text();
    if (!selected_.empty() && !selected_.count(name)) return std::nullopt;
    const TopicCodec* codec = find_codec(codecs_, name);
    if (!codec) return reject("unknown topic '" + name + "'");
    const auto sample = root["sample"];
    try {
      return RecordedSample{line_, t, codec, codec->decode(sample.value())};
    } catch (const SampleError& e) {
      return reject(name + ": " + e.what());
    }
  } catch (const json_fields::FieldError& e) {
    ++malformed_;
    problems_ << e.what() << "\n";  // "line N: field 't' is missing"
    return std::nullopt;
  }
}

}  // namespace fsnav::spy
