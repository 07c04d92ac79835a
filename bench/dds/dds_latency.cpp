// bench_dds_latency: round trip of fsnav's Observation sample on loopback at 64 KiB and
// 1 MiB payloads, next to ddsperf ping/pong at the same sizes in the same invocation.
// Prints: size=<bytes> fsnav_median_us=<n> fsnav_p99_us=<n> ddsperf_median_us=<n>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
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

int run_pong(int domain) {
  fsnav::ShutdownSignal::install();
  fsnav::dds::Participant participant(domain, "bench_pong");
  fsnav::dds::Reader<Observation> ping(participant, kPing);
  fsnav::dds::Writer<Observation> pong(participant, kPong);
  while (!fsnav::ShutdownSignal::requested()) {
    if (!ping.wait(100ms)) continue;
    for (auto& r : ping.take(1)) pong.write(r.data);
  }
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

Figures measure_fsnav(fsnav::dds::Writer<Observation>& writer, fsnav::dds::Reader<Observation>& reader, size_t size,
                      int rounds) {
  fsnav::dds::Sample<Observation> sample;
  std::vector<uint8_t> payload(size, 0x5a);
  fsnav::dds::assign_sequence(sample->rgb, payload);
  std::vector<double> rtts;
  for (int i = -rounds / 10; i < rounds; ++i) {  // the first tenth warms up
    sample->step = i;
    const auto start = std::chrono::steady_clock::now();
    writer.write(sample);
    bool got = false;
    while (!got) {
      if (!reader.wait(2000ms)) throw std::runtime_error("pong did not answer");
      for (auto& r : reader.take(1)) got = got || r.data->step == i;
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (i >= 0) rtts.push_back(us);
  }
  return {percentile(rtts, 0.5), percentile(rtts, 0.99)};
}

// Runs ddsperf ping against a ddsperf pong for `seconds` and returns the median of its
// per-second medians (the first second is warm-up).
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
  return percentile(medians, 0.5);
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
  fsnav::dds::Writer<Observation> writer(participant, kPing);
  fsnav::dds::Reader<Observation> reader(participant, kPong);
  if (!writer.wait_for_readers(1, 10s) || !reader.wait_for_writers(1, 10s)) {
    std::cerr << "pong process did not match\n";
    return 1;
  }
  for (const auto& [size, rounds] : std::vector<std::pair<size_t, int>>{{64 * 1024, 3000}, {1024 * 1024, 300}}) {
    const Figures ours = measure_fsnav(writer, reader, size, rounds);
    const double theirs = measure_ddsperf(domain + 1, size, 4);
    std::printf("size=%zu fsnav_median_us=%.1f fsnav_p99_us=%.1f ddsperf_median_us=%.1f\n", size, ours.median_us,
                ours.p99_us, theirs);
    std::fflush(stdout);
  }
  return 0;
}
