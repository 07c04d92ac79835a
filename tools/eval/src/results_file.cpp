#include "fsnav/eval/results_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <tuple>

namespace fsnav::eval {

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path + ": cannot be read (" + std::strerror(errno) + ")");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Where each record came from, to name both places of a duplicate.
using Origins = std::map<std::string, std::string>;

void remember(Origins& origins, const EpisodeRecord& record, const std::string& where) {
  const auto [it, inserted] = origins.emplace(record.benchmark + "\n" + record.key(), where);
  if (!inserted)
    throw RecordError(where + ": " + record.arm + " on episode " + record.episode_id + " is already recorded at " +
                      it->second);
}

LoadedResults parse_lines(const std::string& path, const std::string& text, TornTail torn, Origins& origins) {
  LoadedResults loaded;
  size_t begin = 0;
  int line_number = 0;
  while (begin < text.size()) {
    ++line_number;
    const size_t newline = text.find('\n', begin);
    const std::string where = path + ":" + std::to_string(line_number);
    if (newline == std::string::npos) {
      if (torn == TornTail::Tolerate) {
        loaded.torn_tail = true;
        break;
      }
      // A last line without newline is fine for a file written by hand, if it parses.
      const EpisodeRecord record = parse_record(text.substr(begin), where);
      remember(origins, record, where);
      loaded.records.push_back(record);
      loaded.complete_bytes = static_cast<long long>(text.size());
      break;
    }
    const std::string line = text.substr(begin, newline - begin);
    if (line.find_first_not_of(" \t\r") == std::string::npos) throw RecordError(where + ": empty line");
    const EpisodeRecord record = parse_record(line, where);
    remember(origins, record, where);
    loaded.records.push_back(record);
    begin = newline + 1;
    loaded.complete_bytes = static_cast<long long>(begin);
  }
  return loaded;
}

}  // namespace

LoadedResults load_results(const std::string& path, TornTail torn) {
  if (!std::filesystem::exists(path)) return {};
  Origins origins;
  return parse_lines(path, read_all(path), torn, origins);
}

ResultsWriter::ResultsWriter(const std::string& path, long long keep_bytes) : path_(path) {
  if (keep_bytes >= 0 && std::filesystem::exists(path))
    std::filesystem::resize_file(path, static_cast<std::uintmax_t>(keep_bytes));
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw RecordError(path + ": cannot be opened for appending (" + std::strerror(errno) + ")");
}

ResultsWriter::~ResultsWriter() {
  if (file_) std::fclose(file_);
}

void ResultsWriter::write(const EpisodeRecord& record) {
  const std::string line = to_json_line(record) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0 ||
      ::fsync(fileno(file_)) != 0)
    throw RecordError(path_ + ": write failed (" + std::strerror(errno) + ")");
}

std::vector<EpisodeRecord> merge_results(const std::vector<std::string>& paths) {
  Origins origins;
  std::vector<EpisodeRecord> merged;
  for (const auto& path : paths) {
    if (!std::filesystem::exists(path)) throw RecordError(path + ": no such results file");
    auto loaded = parse_lines(path, read_all(path), TornTail::Reject, origins);
    merged.insert(merged.end(), loaded.records.begin(), loaded.records.end());
  }
  std::stable_sort(merged.begin(), merged.end(), [](const EpisodeRecord& a, const EpisodeRecord& b) {
    return std::tie(a.benchmark, a.episode_id, a.arm) < std::tie(b.benchmark, b.episode_id, b.arm);
  });
  return merged;
}

void write_results(const std::string& path, const std::vector<EpisodeRecord>& records) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw RecordError(temporary + ": cannot be written (" + std::strerror(errno) + ")");
    for (const auto& r : records) out << to_json_line(r) << '\n';
    if (!out.flush()) throw RecordError(temporary + ": write failed");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace fsnav::eval
