// The standard service flags: each parsed, a service's own flags kept for it, unknown ones
// refused, bad values named with what is allowed.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "fsnav/common/service.hpp"

namespace {

const std::vector<fsnav::Flag> kOwnFlags{{"--episode-log-dir", "DIR", "episode logs"}};

fsnav::ServiceOptions parse(std::vector<std::string> args) {
  args.insert(args.begin(), "svc");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return fsnav::parse_service_args("svc", static_cast<int>(argv.size()), argv.data(), kOwnFlags);
}

std::string error_of(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ServiceArgs, StandardFlagsAreParsedAndTheOwnFlagsKeptForTheService) {
  const auto o = parse({"--domain", "42", "--config-dir", "/etc/fsnav", "--log-level", "debug", "--log-dir", "/tmp/l",
                        "--vlm-address", "127.0.0.1:50123", "--episode-log-dir", "/tmp/e"});
  EXPECT_EQ(o.name, "svc");
  EXPECT_EQ(o.domain, 42);
  EXPECT_EQ(o.config_dir, "/etc/fsnav");
  EXPECT_EQ(o.log_level, "debug");
  EXPECT_EQ(o.log_dir, "/tmp/l");
  EXPECT_EQ(o.vlm_address, "127.0.0.1:50123");
  EXPECT_EQ(o.command_line.value("--episode-log-dir"), "/tmp/e");
}

TEST(ServiceArgs, AFlagOfNoOneIsRefusedWithTheFlagsAllowed) {
  const std::string message = error_of({"--domain", "3", "--bogus-flag"});
  EXPECT_NE(message.find("'--bogus-flag'"), std::string::npos) << message;
  EXPECT_NE(message.find("--vlm-address HOST:PORT, --episode-log-dir DIR, --help"), std::string::npos) << message;
}

TEST(ServiceArgs, WithoutVlmAddressTheConfigsAddressStands) { EXPECT_EQ(parse({}).vlm_address, ""); }

TEST(ServiceArgs, BadValuesAreNamedWithWhatIsAllowed) {
  for (const std::string bad : {"50051", "localhost", "host:", ":50051", "host:port", "host:70000", "host:123456"}) {
    const std::string message = error_of({"--vlm-address", bad});
    EXPECT_NE(message.find("--vlm-address '" + bad + "'"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("HOST:PORT"), std::string::npos) << message;
  }
  EXPECT_NE(error_of({"--domain", "231"}).find("[0, 230]"), std::string::npos);
  EXPECT_NE(error_of({"--vlm-address"}).find("needs a value"), std::string::npos);
}

}  // namespace
