#pragma once
// Results files: JSON Lines of EpisodeRecord. Reading is strict (a malformed line stops
// with its file and line number) except for a torn last line, the trace of a run killed
// mid-write, which a resuming run cuts off. Writing appends one flushed line per record.
#include <cstdio>
#include <string>
#include <vector>

#include "fsnav/eval/record.hpp"

namespace fsnav::eval {

struct LoadedResults {
  std::vector<EpisodeRecord> records;
  // Bytes of complete lines; a torn tail (no final newline) lies beyond this offset.
  long long complete_bytes = 0;
  bool torn_tail = false;
};

enum class TornTail { Reject, Tolerate };

// Throws RecordError naming "<path>:<line>" for a malformed line or a record that appears
// twice (same episode and arm). A missing file reads as empty.
LoadedResults load_results(const std::string& path, TornTail torn = TornTail::Reject);

// Appends records to a results file, each flushed to disk before write() returns, so a
// killed run loses at most the line it was writing.
class ResultsWriter {
 public:
  // Cuts the file to `keep_bytes` first when it is >= 0 (drops a torn tail).
  explicit ResultsWriter(const std::string& path, long long keep_bytes = -1);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  void write(const EpisodeRecord& record);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

// Records of several shard files in one canonical order (benchmark, episode id, arm);
// the same record in two files is an error naming both places.
std::vector<EpisodeRecord> merge_results(const std::vector<std::string>& paths);
void write_results(const std::string& path, const std::vector<EpisodeRecord>& records);

}  // namespace fsnav::eval
