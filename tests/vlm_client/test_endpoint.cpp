#include <gtest/gtest.h>

#include <fstream>

#include "support/temp_dir.hpp"
#include "fsnav/vlm_client/endpoint.hpp"

using fsnav::vlm_client::ProxyEndpoint;

TEST(ProxyEndpoint, ReadsTheShippedProxyConfig) {
  const std::string dir = std::string(FSNAV_SOURCE_DIR) + "/config";
  const auto e = ProxyEndpoint::load(dir + "/vlm_proxy.yaml");
  EXPECT_EQ(e.listen.rfind("127.0.0.1:", 0), 0u);
  EXPECT_EQ(e.admin_token_file.rfind(dir + "/", 0), 0u);  // relative to the file's folder
}

TEST(ProxyEndpoint, ReadsOnlyItsTwoKeysAndChecksTheAddress) {
  const fsnav::testing::TempDir tmp("vlm-endpoint");
  std::ofstream(tmp.file("p.yaml")) << "admin_token_file: t.token\nbudgets: {anything: 1}\n";
  const auto e = ProxyEndpoint::load(tmp.file("p.yaml"));
  EXPECT_EQ(e.listen, ProxyEndpoint().listen);
  EXPECT_EQ(e.admin_token_file, tmp.file("t.token"));
  std::ofstream(tmp.file("bad.yaml")) << "listen: localhost\nadmin_token_file: t.token\n";
  try {
    ProxyEndpoint::load(tmp.file("bad.yaml"));
    FAIL() << "a listen address without a port was accepted";
  } catch (const fsnav::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("host:port"), std::string::npos);
  }
}

TEST(ProxyEndpoint, TokenFileIsTrimmedAndMustHoldAToken) {
  const fsnav::testing::TempDir tmp("vlm-endpoint-token");
  std::ofstream(tmp.file("ok")) << "  s3cret \n";
  EXPECT_EQ(fsnav::vlm_client::read_token_file(tmp.file("ok")), "s3cret");
  std::ofstream(tmp.file("empty")) << "\n";
  EXPECT_THROW(fsnav::vlm_client::read_token_file(tmp.file("empty")), fsnav::ConfigError);
}
