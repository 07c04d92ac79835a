// fsnav-ctl: the operator CLI of vlm_proxy (DESIGN.md §1).
//   fsnav-ctl [--address HOST:PORT] [--token-file FILE] [--config-dir DIR] [--timeout S] COMMAND
//   COMMAND: stats | set-backend NAME [--config FILE] | reload
// Without --address / --token-file, both come from DIR/vlm_proxy.yaml (DIR defaults to "config").
#include <google/protobuf/util/json_util.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/vlm_client/client.hpp"
#include "fsnav/vlm_client/endpoint.hpp"

namespace {

constexpr const char* kUsage =
    "usage: fsnav-ctl [--address HOST:PORT] [--token-file FILE] [--config-dir DIR] [--timeout S]\n"
    "                 stats | set-backend NAME [--config FILE] | reload\n";

struct Command {
  std::string address;
  std::string token_file;
  std::string config_dir = "config";
  double timeout_s = 10.0;
  std::vector<std::string> words;  // the command and its arguments
  std::string backend_config;
};

std::optional<Command> parse(int argc, char** argv) {
  Command c;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--address" && has_value) c.address = argv[++i];
    else if (arg == "--token-file" && has_value) c.token_file = argv[++i];
    else if (arg == "--config-dir" && has_value) c.config_dir = argv[++i];
    else if (arg == "--config" && has_value) c.backend_config = argv[++i];
    else if (arg == "--timeout" && has_value) c.timeout_s = std::stod(argv[++i]);
    else if (arg.rfind("--", 0) == 0) return std::nullopt;
    else c.words.push_back(arg);
  }
  if (c.words.empty()) return std::nullopt;
  const std::string& verb = c.words[0];
  const bool valid = (verb == "stats" && c.words.size() == 1) || (verb == "reload" && c.words.size() == 1) ||
                     (verb == "set-backend" && c.words.size() == 2);
  if (!valid) return std::nullopt;
  return c;
}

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

int run(Command c) {
  if (c.address.empty() || c.token_file.empty()) {
    const auto endpoint = fsnav::vlm_client::ProxyEndpoint::load(c.config_dir + "/vlm_proxy.yaml");
    if (c.address.empty()) c.address = endpoint.listen;
    if (c.token_file.empty()) c.token_file = endpoint.admin_token_file;
  }
  fsnav::vlm_client::VlmAdminClient client(c.address, fsnav::vlm_client::read_token_file(c.token_file));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(c.timeout_s * 1000));
  const std::string& verb = c.words[0];
  if (verb == "stats") return print(client.stats(deadline));
  if (verb == "reload") {
    auto reply = client.reload(deadline);
    return print(reply) != 0 ? 1 : (reply->ok() ? 0 : 1);
  }
  auto reply = client.set_backend(c.words[1], c.backend_config, deadline);
  return print(reply) != 0 ? 1 : (reply->ok() ? 0 : 1);
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<Command> command;
  try {
    command = parse(argc, argv);
  } catch (const std::exception&) {
    command.reset();
  }
  if (!command) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    return run(*command);
  } catch (const std::exception& e) {
    std::cerr << "fsnav-ctl: " << e.what() << "\n";
    return 1;
  }
}
