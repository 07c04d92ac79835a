// fsnav-ctl: the operator CLI of vlm_proxy (DESIGN.md §1): stats | set-backend NAME [--config FILE]
// | reload. Without --address / --token-file, both come from DIR/vlm_proxy.yaml (--config-dir).
#include <google/protobuf/util/json_util.h>

#include <chrono>
#include <iostream>
#include <string>

#include "fsnav/common/command_line.hpp"
#include "fsnav/vlm_client/client.hpp"
#include "fsnav/vlm_client/endpoint.hpp"

namespace {

const fsnav::Tool kCtl{
    .name = "fsnav-ctl",
    .flags = {{"--address", "HOST:PORT", "the proxy (default: listen in DIR/vlm_proxy.yaml)"},
              {"--token-file", "FILE", "the admin token (default: admin_token_file in DIR/vlm_proxy.yaml)"},
              {"--config-dir", "DIR", "the configuration folder (default config)"},
              {"--timeout", "S", "seconds to wait for the answer (default 10)"}},
    .commands = {{.name = "stats", .help = "budgets, refusals, breaker and latency, as JSON"},
                 {.name = "set-backend",
                  .operands = {"NAME"},
                  .flags = {{"--config", "FILE", "the backend's settings (default: the proxy's)"}},
                  .help = "swap the backend live; in-flight calls finish on the old one"},
                 {.name = "reload", .help = "reread the proxy's config file and switch to its backend"}},
    .notes = "exit status: 0 done, 1 the proxy refused or did not answer, 2 a usage error",
};

template <class Reply>
int print(const fsnav::Expected<Reply, std::string>& reply) {
  if (!reply) {
    std::cerr << "fsnav-ctl: " << reply.error() << "\n";
    return 1;
  }
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.always_print_primitive_fields = true;
  (void)google::protobuf::util::MessageToJsonString(*reply, &json, options);
  std::cout << json;
  return 0;
}

int run(const fsnav::CommandLine& line, double timeout_s) {
  std::string address = line.value_or("--address", "");
  std::string token_file = line.value_or("--token-file", "");
  if (address.empty() || token_file.empty()) {
    const auto endpoint = fsnav::vlm_client::ProxyEndpoint::load(line.value_or("--config-dir", "config") + "/vlm_proxy.yaml");
    if (address.empty()) address = endpoint.listen;
    if (token_file.empty()) token_file = endpoint.admin_token_file;
  }
  fsnav::vlm_client::VlmAdminClient client(address, fsnav::vlm_client::read_token_file(token_file));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  if (line.command() == "stats") return print(client.stats(deadline));
  auto reply = line.command() == "reload" ? client.reload(deadline)
                                          : client.set_backend(line.operands()[0], line.value_or("--config", ""), deadline);
  return print(reply) != 0 ? 1 : (reply->ok() ? 0 : 1);
}

}  // namespace

int main(int argc, char** argv) {
  return fsnav::run_tool(kCtl, argc, argv, [](const fsnav::CommandLine& line) {
    const double timeout_s = line.number("--timeout", fsnav::NumberRange::AboveZero).value_or(10.0);
    try {
      return run(line, timeout_s);
    } catch (const std::exception& e) {
      std::cerr << "fsnav-ctl: " << e.what() << "\n";
      return 1;
    }
  });
}
