// base64 against RFC 4648's test vectors; decoding refuses what is not canonical padded base64.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fsnav/common/base64.hpp"

namespace {

std::string encode(const std::string& text) {
  return fsnav::base64_encode(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

TEST(Base64, Rfc4648TestVectorsRoundTrip) {
  const std::vector<std::pair<std::string, std::string>> vectors{
      {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="},
      {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(encode(plain), coded) << plain;
    const auto back = fsnav::base64_decode(coded);
    ASSERT_TRUE(back) << coded;
    EXPECT_EQ(std::string(back->begin(), back->end()), plain);
  }
  const std::vector<uint8_t> all_bytes = [] {
    std::vector<uint8_t> v;
    for (int i = 0; i < 256; ++i) v.push_back(static_cast<uint8_t>(i));
    return v;
  }();
  EXPECT_EQ(fsnav::base64_decode(fsnav::base64_encode(all_bytes.data(), all_bytes.size())), all_bytes);
}

TEST(Base64, MalformedTextIsRefused) {
  for (const std::string bad : {"Zg=", "Zg", "Z===", "Zm9v!", "Zm 9v", "=Zm9", "Zm9vYg=a"}) {
    EXPECT_FALSE(fsnav::base64_decode(bad)) << bad;
  }
}

}  // namespace
