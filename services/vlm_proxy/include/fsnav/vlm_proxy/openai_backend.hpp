#pragma once
// An OpenAI-compatible /v1/chat/completions backend (vLLM, Ollama, llama.cpp server)
// over libcurl (DESIGN.md §7): JPEG images as base64 data URLs, response_format
// json_schema, "stream": false; errors mapped by HTTP status and curl code.
#include <string>

#include "fsnav/common/config.hpp"
#include "fsnav/vlm_proxy/backend.hpp"

namespace fsnav::vlm_proxy {

struct OpenAiSettings {
  std::string base_url;        // e.g. http://127.0.0.1:8000/v1
  std::string model;
  std::string api_key;         // read from api_key_file or the env var api_key_env; never logged
  double request_timeout_s = 60.0;  // upper bound per HTTP attempt (vLLM queues without limit)
  double connect_timeout_s = 2.0;
  double retry_after_cap_s = 5.0;   // a longer Retry-After is not waited for
  int max_attempts = 2;             // attempts on 429 / 503
  double temperature = 0.0;
  int default_max_tokens = 256;
  bool json_schema = true;          // send response_format json_schema

  // Reads the settings; relative api_key_file paths are resolved against `base_dir`.
  static OpenAiSettings from_config(const Config& config, const std::string& base_dir);
};

class OpenAiBackend final : public Backend {
 public:
  explicit OpenAiBackend(OpenAiSettings settings);
  const std::string& name() const override { return name_; }
  BackendResult complete(const vlm::CompleteRequest& request, const CallContext& context) override;

  // The request body sent for `request` (exposed for tests).
  std::string request_body(const vlm::CompleteRequest& request) const;

 private:
  std::string name_ = "openai";
  OpenAiSettings settings_;
};

// What an HTTP reply means, independent of the transport (exposed for tests).
// `retry_after_s` < 0 when the header is absent or not a number of seconds.
struct HttpOutcome {
  BackendStatus status;
  std::string text;
  std::string message;
  bool retryable = false;
  double retry_after_s = -1.0;
};
HttpOutcome interpret_http_reply(long http_status, const std::string& body, double retry_after_s);

}  // namespace fsnav::vlm_proxy
