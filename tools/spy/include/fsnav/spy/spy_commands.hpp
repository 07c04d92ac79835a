#pragma once
// fsnav-spy's commands, run from what its command line holds (main.cpp declares the line).
#include <climits>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/command_line.hpp"

namespace fsnav::spy {

struct Options {
  std::string command;
  std::string operand;  // echo/hz: the topic; replay/info: the recording
  int domain = 0;
  bool json = false;
  long long count = -1;  // echo: stop after this many samples (-1: no limit)
  double seconds = 0;    // echo/hz: stop after this long (0 = until Ctrl-C)
  std::optional<double> wait_s;      // list: discovery time (1.5 s); replay: longest wait for readers
  std::string out;                   // record: the recording to write
  std::vector<std::string> topics;   // record/replay: --topic, repeatable (none: all)
  double duration_s = 0;             // record: stop after this long (0 = until Ctrl-C)
  double rate = 1;                   // replay: speed factor (0 = as fast as possible)
  std::string compression = "zstd";  // record to .mcap: zstd, lz4 or none
  int port = 0;                      // bridge
  std::string address = "127.0.0.1";  // bridge: loopback unless told otherwise
  double queue_mb = 32;               // bridge: each client's send queue
};

// Every value of the line, checked; a bad one is a CommandLineError, before any DDS participant.
Options spy_options(const CommandLine& line);

// Runs the command; returns the exit status.
int run_spy_command(const Options& o);

}  // namespace fsnav::spy
