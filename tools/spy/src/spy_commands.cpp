#include "fsnav/spy/spy_commands.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>

#include "fsnav/spy/foxglove_bridge.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/spy/mcap_reader.hpp"
#include "fsnav/spy/mcap_recording.hpp"
#include "fsnav/spy/recorder.hpp"
#include "fsnav/spy/spy.hpp"

namespace fsnav::spy {

Options spy_options(const CommandLine& line) {
  Options o;
  o.command = line.command();
  if (!line.operands().empty()) o.operand = line.operands()[0];
  o.domain = static_cast<int>(line.integer("--domain", 0, 230).value_or(0));
  o.json = line.has("--json");
  o.count = line.integer("--count", 0, LLONG_MAX).value_or(-1);
  o.seconds = line.number("--seconds", NumberRange::ZeroOrMore).value_or(0);
  o.wait_s = line.number("--wait", NumberRange::ZeroOrMore);
  o.out = line.value_or("--out", "");
  o.topics = line.values("--topic");
  o.duration_s = line.number("--duration", NumberRange::ZeroOrMore).value_or(0);
  o.rate = line.number("--rate", NumberRange::ZeroOrMore).value_or(1);
  o.compression = line.value_or("--compression", o.compression);
  o.port = static_cast<int>(line.integer("--port", 0, 65535).value_or(0));
  o.address = line.value_or("--address", o.address);
  o.queue_mb = line.number("--queue-mb", NumberRange::AboveZero).value_or(o.queue_mb);
  return o;
}

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// By its magic; a file named .mcap without it goes to the MCAP reader too, which names the problem.
bool is_mcap(std::istream& in, const std::string& path) {
  const bool named_mcap = path.size() > 5 && path.compare(path.size() - 5, 5, ".mcap") == 0;
  return mcap::starts_with_magic(in) || named_mcap;
}

bool expired(Clock::time_point start, double seconds) {
  return seconds > 0 && Clock::now() - start >= std::chrono::duration<double>(seconds);
}

int echo(Tap& tap, const Options& o) {
  const auto start = Clock::now();
  long printed = 0;
  while (!fsnav::ShutdownSignal::requested() && !expired(start, o.seconds) && (o.count < 0 || printed < o.count)) {
    if (!tap.wait(100ms)) continue;
    for (const auto& sample : tap.take()) {
      std::cout << sample.dump() << "\n";
      if (++printed == o.count) break;
    }
    std::cout.flush();
  }
  return 0;
}

int hz(Tap& tap, const Options& o) {
  const auto start = Clock::now();
  auto window_start = start;
  long in_window = 0;
  while (!fsnav::ShutdownSignal::requested() && !expired(start, o.seconds)) {
    if (tap.wait(100ms)) in_window += static_cast<long>(tap.take().size());
    const double elapsed = std::chrono::duration<double>(Clock::now() - window_start).count();
    if (elapsed >= 1.0) {
      std::cout << o.operand << ": " << in_window / elapsed << " Hz\n" << std::flush;
      window_start = Clock::now();
      in_window = 0;
    }
  }
  return 0;
}

int record(const fsnav::dds::Participant& participant, const Options& o) {
  const auto known = known_topics();
  for (const auto& topic : o.topics)  // before the file is created
    if (std::find(known.begin(), known.end(), topic) == known.end())
      throw std::invalid_argument("'" + topic + "' is not an fsnav topic");
  const auto format = format_of(o.out);
  const RecordOptions options{o.topics, o.duration_s,
                                          mcap::compression_from_name(o.compression == "none" ? "" : o.compression)};
  std::ofstream out(o.out, std::ios::binary);
  if (!out) {
    std::cerr << "fsnav-spy: cannot write '" << o.out << "'\n";
    return 1;
  }
  const auto counts = format == RecordingFormat::Mcap ? record_mcap(participant, options, out)
                                                                  : record(participant, options, out);
  size_t total = 0;
  for (const auto& [topic, n] : counts) total += n;
  std::cout << "fsnav-spy record: " << total << " samples to " << o.out << ": " << counts_text(counts)
            << "\n";
  return out ? 0 : 1;
}

int replay(const fsnav::dds::Participant& participant, const Options& o) {
  std::ifstream in(o.operand, std::ios::binary);
  if (!in) {
    std::cerr << "fsnav-spy: cannot read '" << o.operand << "'\n";
    return 1;
  }
  ReplayOptions options{o.rate, o.topics};
  if (o.wait_s) options.discovery = std::chrono::milliseconds(static_cast<long>(*o.wait_s * 1000));
  if (is_mcap(in, o.operand)) {
    const auto summary = replay_mcap(participant, in, options, std::cerr);
    std::cout << "fsnav-spy replay: " << counts_text(summary.published) << "; " << summary.malformed
              << " malformed messages or chunks skipped"
              << (summary.torn_tail ? ", the file ends mid-record (not closed by its recorder)" : "") << "\n";
    return summary.malformed == 0 ? 0 : 1;
  }
  const auto summary = replay(participant, in, options, std::cerr);
  std::cout << "fsnav-spy replay: " << counts_text(summary.published) << "; " << summary.malformed
            << " malformed lines skipped" << (summary.torn_tail ? ", torn last line ignored" : "") << "\n";
  return summary.malformed == 0 ? 0 : 1;
}

int info(const Options& o) {
  std::ifstream in(o.operand, std::ios::binary);
  if (!in) {
    std::cerr << "fsnav-spy: cannot read '" << o.operand << "'\n";
    return 1;
  }
  if (is_mcap(in, o.operand)) {
    print_mcap_info(o.operand, inspect_mcap(in, std::cerr), std::cout);
    return 0;
  }
  const auto info = inspect(in, std::cerr);
  std::cout << o.operand << ": domain " << info.header.domain << ", started " << info.header.started_utc << ", "
            << info.duration_s << " s\n";
  for (const auto& [topic, n] : info.samples) std::cout << "  " << topic << " " << n << "\n";
  std::cout << "malformed lines: " << info.malformed << (info.torn_tail ? " (and a torn last line)" : "") << "\n";
  return 0;
}

// The recording commands; their errors (an unknown topic, an unreadable header) end the command.
int recording_command(const Options& o) {
  try {
    if (o.command == "info") return info(o);
    fsnav::dds::Participant participant(o.domain, "fsnav-spy");
    return o.command == "record" ? record(participant, o) : replay(participant, o);
  } catch (const std::invalid_argument& e) {
    std::cerr << "fsnav-spy: " << e.what() << "\n";
    return 1;
  } catch (const RecordingError& e) {
    std::cerr << "fsnav-spy: " << o.operand << ": " << e.what() << "\n";
    return 1;
  } catch (const mcap::McapError& e) {
    std::cerr << "fsnav-spy: " << (o.command == "record" ? o.out : o.operand) << ": " << e.what() << "\n";
    return 1;
  }
}

int bridge(const Options& o) {
  try {
    fsnav::dds::Participant participant(o.domain, "fsnav-spy");
    const auto queue_bytes = static_cast<size_t>(o.queue_mb * (1 << 20));
    return run_bridge(participant, {o.address, o.port, queue_bytes}, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "fsnav-spy bridge: " << e.what() << "\n";
    return 1;
  }
}


}  // namespace

int run_spy_command(const Options& o) {
  if (o.command == "bridge") return bridge(o);
  if (o.command == "record" || o.command == "replay" || o.command == "info") return recording_command(o);
  fsnav::dds::Participant participant(o.domain, "fsnav-spy");
  if (o.command == "list") {
    const auto discovery = std::chrono::milliseconds(static_cast<long>(o.wait_s.value_or(1.5) * 1000));
    const auto snapshot = discover(participant, discovery);
    if (o.json)
      std::cout << snapshot_json(snapshot).dump(2) << "\n";
    else
      print_snapshot(snapshot, std::cout);
    return 0;
  }
  auto tap = open_tap(participant, o.operand);
  if (!tap) {
    std::cerr << "fsnav-spy: '" << o.operand << "' is not an fsnav topic; known topics:\n";
    for (const auto& name : known_topics()) std::cerr << "  " << name << "\n";
    return 1;
  }
  return o.command == "echo" ? echo(*tap, o) : hz(*tap, o);
}

}  // namespace fsnav::spy
