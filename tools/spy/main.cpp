// fsnav-spy: list | echo TOPIC | hz TOPIC on a running fsnav domain; record | replay | info
// of recordings (recorder.hpp: JSON lines, mcap_recording.hpp: MCAP); bridge, the Foxglove
// WebSocket server (foxglove_bridge.hpp). The commands are in spy_commands.cpp.
#include "fsnav/common/command_line.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/spy/spy_commands.hpp"

namespace {

const fsnav::Flag kTopic{"--topic", "NAME", "only this topic; repeat for more (default: all)"};
const fsnav::Flag kSeconds{"--seconds", "S", "stop after S seconds (default: at Ctrl-C)"};

const fsnav::Tool kSpy{
    .name = "fsnav-spy",
    .flags = {{"--domain", "N", "DDS domain, 0-230 (default 0)"}},
    .commands =
        {{.name = "list",
          .flags = {{"--json", "", "print JSON"}, {"--wait", "S", "discovery time in seconds (default 1.5)"}},
          .help = "participants, topics, types and QoS"},
         {.name = "echo",
          .operands = {"TOPIC"},
          .flags = {{"--count", "N", "stop after N samples"}, kSeconds},
          .help = "samples as JSON lines (images summarised)"},
         {.name = "hz", .operands = {"TOPIC"}, .flags = {kSeconds}, .help = "the topic's rate, once a second"},
         {.name = "record",
          .flags = {{"--out", "FILE", "FILE.mcap (CDR + IDL schemas) or FILE.jsonl"},
                    kTopic,
                    {"--duration", "S", "stop after S seconds (default: at Ctrl-C)"},
                    {"--compression", "C", "MCAP chunk compression, default zstd", {"zstd", "lz4", "none"}}},
          .required = {"--out"},
          .help = "record the domain's samples"},
         {.name = "replay",
          .operands = {"FILE"},
          .flags = {{"--rate", "X", "speed factor (default 1; 0: as fast as possible)"},
                    kTopic,
                    {"--wait", "S", "longest wait for readers, in seconds"}},
          .help = "publish a recording again"},
         {.name = "info", .operands = {"FILE"}, .help = "a recording's topics, counts and duration"},
         {.name = "bridge",
          .flags = {{"--port", "P", "the WebSocket port"},
                    {"--address", "A", "the address to listen on (default 127.0.0.1)"},
                    {"--queue-mb", "M", "each client's send queue in MB (default 32)"}},
          .required = {"--port"},
          .help = "Foxglove WebSocket server: ws://A:P"}},
    .notes = "Set CYCLONEDDS_URI to the stack's config, e.g. file://$PWD/config/cyclonedds.xml.\n"
             "exit status: 0 done, 1 a failure (an unknown topic, an unreadable recording), 2 a usage error",
};

}  // namespace

int main(int argc, char** argv) {
  return fsnav::run_tool(kSpy, argc, argv, [](const fsnav::CommandLine& line) {
    const fsnav::spy::Options options = fsnav::spy::spy_options(line);
    fsnav::ShutdownSignal::install();
    return fsnav::spy::run_spy_command(options);
  });
}
