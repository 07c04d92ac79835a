#pragma once
// Standard base64 (RFC 4648, with padding): octet sequences in recordings, images in
// OpenAI-style data URLs.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fsnav {

std::string base64_encode(const uint8_t* data, size_t size);
// nullopt when `text` is not canonical padded base64.
std::optional<std::vector<uint8_t>> base64_decode(std::string_view text);

}  // namespace fsnav
