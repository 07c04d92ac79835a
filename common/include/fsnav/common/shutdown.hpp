#pragma once
// Clean shutdown on SIGINT/SIGTERM: the handler only sets a flag that loops poll.
namespace fsnav {

class ShutdownSignal {
 public:
  // Installs the handlers (idempotent).
  static void install();
  static bool requested();
  // Lets tests and in-process callers ask for shutdown without a signal.
  static void request();
};

}  // namespace fsnav
