#include "recording.hpp"

#include <cmath>

#include "sample_reader.hpp"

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
  if (json.value("format", "") != kRecordingFormat)
    throw RecordingError(std::string("line 1: format is not \"") + kRecordingFormat + "\"");
  RecordingHeader header;
  try {
    header.domain = json.at("domain").get<int>();
    header.started_utc = json.at("started_utc").get<std::string>();
    for (const auto& topic : json.at("topics"))
      header.topics.push_back({topic.at("name").get<std::string>(), topic.at("type").get<std::string>()});
  } catch (const nlohmann::json::exception& e) {
    throw RecordingError(std::string("line 1: header: ") + e.what());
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
  const auto t = json.find("t");
  if (t == json.end() || !t->is_number() || !std::isfinite(t->get<double>()) || t->get<double>() < 0)
    return reject("\"t\" is missing or not a time in seconds >= 0");
  const auto topic = json.find("topic");
  if (topic == json.end() || !topic->is_string()) return reject("\"topic\" is missing or not a string");
  const auto& name = topic->get_ref<const std::string&>();
  if (!selected_.empty() && !selected_.count(name)) return std::nullopt;
  const TopicCodec* codec = find_codec(codecs_, name);
  if (!codec) return reject("unknown topic '" + name + "'");
  const auto sample = json.find("sample");
  if (sample == json.end()) return reject("\"sample\" is missing");
  try {
    return RecordedSample{line_, t->get<double>(), codec, codec->decode(*sample)};
  } catch (const SampleError& e) {
    return reject(name + ": " + e.what());
  }
}

}  // namespace fsnav::spy
