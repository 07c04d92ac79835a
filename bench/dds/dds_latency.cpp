// bench_dds_latency: round trip of fsnav's Observation sample on loopback at 64 KiB and
// 1 MiB payloads, next to ddsperf ping/pong at the same sizes in the same invocation.
// Prints: size=<bytes> fsnav_median_us=<n> fsnav_p99_us=<n> ddsperf_median_us=<n>
// All three are round trips (ddsperf's own printout is half of one; see measure_ddsperf).
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/common/topics.hpp"

namespace {

using namespace std::chrono_literals;
using Observation = fsnav_msg_Observation;

const fsnav::dds::TopicSpec<Observation> kPing{"fsnav/bench/ping", {fsnav::dds::QosProfile::Sensor, 2}};
const fsnav::dds::TopicSpec<Observation> kPong{"fsnav/bench/pong", {fsnav::dds::QosProfile::Sensor, 2}};

// Answers each ping from the DDS receive thread, as ddsperf's pong does by default.
int run_pong(int domain) {
  fsnav::ShutdownSignal::install();
  fsnav::dds::Participant participant(domain, "bench_pong");
  fsnav::dds::Writer<Observation> pong(participant, kPong);
  std::unique_ptr<fsnav::dds::Reader<Observation>> ping;
  fsnav::dds::Sample<Observation> sample;
  ping = std::make_unique<fsnav::dds::Reader<Observation>>(
      participant, kPing, fsnav::dds::ReaderCallbacks{{}, [&] {
        while (ping->take_into(sample)) pong.write(sample);
      }});
  while (!fsnav::ShutdownSignal::requested()) std::this_thread::sleep_for(100ms);
  return 0;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

struct Figures {
  double median_us;
  double p99_us;
};

// Sends each ping from the receive thread as soon as the previous pong arrived, as ddsperf's
// ping does in its default listener mode.
class Pinger {
 public:
  Pinger(fsnav::dds::Participant& participant, size_t size, int rounds)
      : writer_(participant, kPing), rounds_(rounds) {
    std::vector<uint8_t> payload(size, 0x5a);
    fsnav::dds::assign_sequence(sample_->rgb, payload);
    reader_ = std::make_unique<fsnav::dds::Reader<Observation>>(
        participant, kPong, fsnav::dds::ReaderCallbacks{{}, [this] { on_pong(); }});
  }

  bool matched() { return writer_.wait_for_readers(1, 10s) && reader_->wait_for_writers(1, 10s); }

  Figures run() {
    send(-rounds_ / 10);  // the first tenth warms up
    std::unique_lock lock(mutex_);
    if (!done_cv_.wait_for(lock, 120s, [this] { return done_; })) throw std::runtime_error("pong stopped answering");
    return {percentile(rtts_, 0.5), percentile(rtts_, 0.99)};
  }

 private:
  void send(int step) {
    sample_->step = step;
    sent_at_ = std::chrono::steady_clock::now();
    writer_.write(sample_);
  }

  void on_pong() {
    while (reader_->take_into(received_)) {
      if (received_->step != sample_->step) continue;
      const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent_at_).count();
      if (sample_->step >= 0) rtts_.push_back(us);
      if (sample_->step + 1 < rounds_) {
        send(sample_->step + 1);
      } else {
        std::lock_guard lock(mutex_);
        done_ = true;
        done_cv_.notify_one();
      }
    }
  }

  fsnav::dds::Writer<Observation> writer_;
  std::unique_ptr<fsnav::dds::Reader<Observation>> reader_;
  fsnav::dds::Sample<Observation> sample_;
  fsnav::dds::Sample<Observation> received_;
  int rounds_;
  std::chrono::steady_clock::time_point sent_at_;
  std::vector<double> rtts_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
};

// Runs ddsperf ping against a ddsperf pong for `seconds` and returns the round trip: the
// median of its per-second medians (the first second is warm-up), doubled, because ddsperf
// reports half the round trip as its latency ((t_now - t_sent) / 2 in its pong handler).
double measure_ddsperf(int domain, size_t size, int seconds) {
  fsnav::ProcessSpec pong_spec{"/usr/bin/ddsperf", {"-i", std::to_string(domain), "pong"}, {}, "/dev/null", "/dev/null"};
  fsnav::Process pong(pong_spec);
  std::this_thread::sleep_for(300ms);
  const std::string command = "ddsperf -i " + std::to_string(domain) + " -D " + std::to_string(seconds) +
                              " ping size " + std::to_string(size) + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> out(popen(command.c_str(), "r"), pclose);
  if (!out) throw std::runtime_error("cannot run ddsperf");
  std::vector<double> medians;
  std::array<char, 512> line{};
  bool first = true;
  while (fgets(line.data(), line.size(), out.get())) {
    const std::string text = line.data();
    const auto at = text.find(" 50% ");
    if (at == std::string::npos) continue;
    if (first) {
      first = false;
      continue;
    }
    medians.push_back(std::stod(text.substr(at + 5)));
  }
  if (medians.empty()) throw std::runtime_error("ddsperf printed no latency lines");
  return 2.0 * percentile(medians, 0.5);
}

}  // namespace

int main(int argc, char** argv) {
  const int domain = 201;
  if (argc == 3 && std::string(argv[1]) == "--pong") return run_pong(std::stoi(argv[2]));
  if (argc != 1) {
    std::cerr << "usage: bench_dds_latency   (needs CYCLONEDDS_URI pointing at config/cyclonedds.xml)\n";
    return 2;
  }
  fsnav::ProcessSpec pong_spec{fsnav::sibling_executable("bench_dds_latency"), {"--pong", std::to_string(domain)}};
  fsnav::Process pong(pong_spec);
  fsnav::dds::Participant participant(domain, "bench_ping");
  for (const auto& [size, rounds] : std::vector<std::pair<size_t, int>>{{64 * 1024, 5000}, {1024 * 1024, 500}}) {
    Pinger pinger(participant, size, rounds);
    if (!pinger.matched()) {
      std::cerr << "pong process did not match\n";
      return 1;
    }
    const Figures ours = pinger.run();
    const double theirs = measure_ddsperf(domain + 1, size, 4);
    std::printf("size=%zu fsnav_median_us=%.1f fsnav_p99_us=%.1f ddsperf_median_us=%.1f\n", size, ours.median_us,
                ours.p99_us, theirs);
    std::fflush(stdout);
  }
  return 0;
}
