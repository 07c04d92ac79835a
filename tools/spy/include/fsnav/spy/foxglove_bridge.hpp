#pragma once
// fsnav-spy bridge: a Foxglove WebSocket server (subprotocol foxglove.websocket.v1) over a
// running domain, so Foxglove or Lichtblick shows the stack live. Every fsnav topic is
// advertised with its `omgidl` schema (the text of idl/fsnav.idl, name fsnav::msg::<Type>)
// and message encoding `cdr`; a subscriber gets each sample's serialized bytes as the stack
// sent them, stamped with the time the bridge received them.
//
// Backpressure: each client has a bounded send queue. A client that reads too slowly loses
// messages (it is told once, with a status message); the bridge's DDS readers never wait for
// it, so the stack's writers never do either.
#include <cstddef>
#include <ostream>
#include <string>

#include "fsnav/common/dds/participant.hpp"

namespace fsnav::spy {

struct BridgeOptions {
  std::string address = "127.0.0.1";  // loopback unless the operator says otherwise
  int port = 8765;                    // 0: any free port (logged)
  size_t client_queue_bytes = 32 << 20;
};

// Serves until SIGINT/SIGTERM; logs where it listens and each client to `log`. Returns the
// exit status. Throws std::runtime_error when it cannot listen there.
int run_bridge(const dds::Participant& participant, const BridgeOptions& options, std::ostream& log);

}  // namespace fsnav::spy
