// verification_gate: joins the domain and announces itself; the service logic lands in its library.
#include <chrono>
#include <thread>

#include "fsnav/common/service.hpp"

int main(int argc, char** argv) {
  return fsnav::run_service("verification_gate", argc, argv, [](fsnav::ServiceNode& node) {
    node.run([] { std::this_thread::sleep_for(std::chrono::milliseconds(100)); });
  });
}
