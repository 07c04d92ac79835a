#pragma once
// Runs episodes on a stack over DDS: publishes fsnav/episode/spec and waits for the
// fsnav/episode/result with the same episode and run id. One episode at a time.
#include <chrono>
#include <functional>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/eval/runner.hpp"

namespace fsnav::eval {

struct StackClientOptions {
  std::chrono::milliseconds episode_timeout{600000};  // wall time; then an error line
  std::chrono::milliseconds poll{100};                // how often idle() and stop() are checked
  std::function<void()> idle = [] {};                 // e.g. the launcher's supervise()
  std::function<bool()> stop = [] { return false; };
};

// The IDL spec of a request (exposed for tests).
void fill_spec(const EpisodeRequest& request, fsnav_msg_EpisodeSpec& spec);
// The outcome carried by a result sample.
EpisodeOutcome outcome_from(const fsnav_msg_EpisodeResult& result);

class StackClient final : public EpisodeExecutor {
 public:
  StackClient(const dds::Participant& participant, StackClientOptions options);

  // True once a reader of specs and a writer of results (the sim) are matched.
  bool wait_for_stack(std::chrono::milliseconds timeout);
  EpisodeOutcome execute(const EpisodeRequest& request) override;

 private:
  StackClientOptions options_;
  dds::Writer<fsnav_msg_EpisodeSpec> spec_writer_;
  dds::Reader<fsnav_msg_EpisodeResult> result_reader_;
};

}  // namespace fsnav::eval
