// fsnav-spy: list | echo TOPIC | hz TOPIC on a running fsnav domain.
#include <chrono>
#include <iostream>
#include <string>

#include "fsnav/common/shutdown.hpp"
#include "spy.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string command;
  std::string topic;
  int domain = 0;
  bool json = false;
  long count = -1;     // echo: stop after this many samples
  double seconds = 0;  // echo/hz: stop after this long (0 = until Ctrl-C)
  double wait_s = 1.5; // list: discovery time
};

int usage() {
  std::cerr << "usage: fsnav-spy [--domain N] list [--json] [--wait S]\n"
               "       fsnav-spy [--domain N] echo TOPIC [--count N] [--seconds S]\n"
               "       fsnav-spy [--domain N] hz TOPIC [--seconds S]\n"
               "(set CYCLONEDDS_URI to the stack's config, e.g. file://$PWD/config/cyclonedds.xml)\n";
  return 2;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&] {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--domain") o.domain = std::stoi(next());
    else if (arg == "--json") o.json = true;
    else if (arg == "--count") o.count = std::stol(next());
    else if (arg == "--seconds") o.seconds = std::stod(next());
    else if (arg == "--wait") o.wait_s = std::stod(next());
    else if (o.command.empty()) o.command = arg;
    else if (o.topic.empty()) o.topic = arg;
    else throw std::invalid_argument("unexpected argument '" + arg + "'");
  }
  return o;
}

bool expired(Clock::time_point start, double seconds) {
  return seconds > 0 && Clock::now() - start >= std::chrono::duration<double>(seconds);
}

int echo(fsnav::spy::Tap& tap, const Options& o) {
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

int hz(fsnav::spy::Tap& tap, const Options& o) {
  const auto start = Clock::now();
  auto window_start = start;
  long in_window = 0;
  while (!fsnav::ShutdownSignal::requested() && !expired(start, o.seconds)) {
    if (tap.wait(100ms)) in_window += static_cast<long>(tap.take().size());
    const double elapsed = std::chrono::duration<double>(Clock::now() - window_start).count();
    if (elapsed >= 1.0) {
      std::cout << o.topic << ": " << in_window / elapsed << " Hz\n" << std::flush;
      window_start = Clock::now();
      in_window = 0;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fsnav::ShutdownSignal::install();
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "fsnav-spy: " << e.what() << "\n";
    return usage();
  }
  if (o.command.empty()) return usage();
  fsnav::dds::Participant participant(o.domain, "fsnav-spy");
  if (o.command == "list") {
    const auto snapshot = fsnav::spy::discover(participant, std::chrono::milliseconds(long(o.wait_s * 1000)));
    if (o.json)
      std::cout << fsnav::spy::snapshot_json(snapshot).dump(2) << "\n";
    else
      fsnav::spy::print_snapshot(snapshot, std::cout);
    return 0;
  }
  if (o.command != "echo" && o.command != "hz") return usage();
  auto tap = fsnav::spy::open_tap(participant, o.topic);
  if (!tap) {
    std::cerr << "fsnav-spy: '" << o.topic << "' is not an fsnav topic; known topics:\n";
    for (const auto& name : fsnav::spy::known_topics()) std::cerr << "  " << name << "\n";
    return 1;
  }
  return o.command == "echo" ? echo(*tap, o) : hz(*tap, o);
}
