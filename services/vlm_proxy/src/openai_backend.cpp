#include "fsnav/vlm_proxy/openai_backend.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "fsnav/common/base64.hpp"
#include "fsnav/vlm_reply/schemas.hpp"

namespace fsnav::vlm_proxy {

namespace {

std::string base64_of(const std::string& bytes) {
  return base64_encode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

// The message of either error-body shape: {"error":{"message":...}} (OpenAI, llama.cpp),
// {"object":"error","message":...} (vLLM), {"error":"..."} (Ollama); else a body excerpt.
std::string error_message(const std::string& body) {
  const auto json = nlohmann::json::parse(body, nullptr, false);
  if (json.is_object()) {
    const auto& error = json.contains("error") ? json["error"] : nlohmann::json();
    if (error.is_object() && error.contains("message") && error["message"].is_string()) return error["message"];
    if (error.is_string()) return error;
    if (json.contains("message") && json["message"].is_string()) return json["message"];
  }
  return body.substr(0, 200);
}

struct Transfer {
  std::string body;
  double retry_after_s = -1.0;
  const CallContext* context = nullptr;
};

size_t on_body(char* data, size_t size, size_t count, void* user) {
  static_cast<Transfer*>(user)->body.append(data, size * count);
  return size * count;
}

size_t on_header(char* data, size_t size, size_t count, void* user) {
  std::string line(data, size * count);
  std::string lowered = line;
  std::transform(lowered.begin(), lowered.end(), lowered.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lowered.rfind("retry-after:", 0) == 0) {
    // Only the delay-seconds form; an HTTP-date is treated as absent.
    try {
      size_t used = 0;
      const std::string value = line.substr(12);
      const double seconds = std::stod(value, &used);
      if (seconds >= 0) static_cast<Transfer*>(user)->retry_after_s = seconds;
    } catch (const std::exception&) {
    }
  }
  return size * count;
}

// Aborts the transfer when the client cancels (the gRPC handler would run on otherwise).
int on_progress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  return static_cast<Transfer*>(user)->context->is_cancelled() ? 1 : 0;
}

void init_curl_once() {
  static std::once_flag once;  // curl_global_init is not thread-safe
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

struct Attempt {
  CURLcode code = CURLE_OK;
  long http_status = 0;
  Transfer transfer;
  std::string curl_error;
};

Attempt post(const OpenAiSettings& s, const std::string& body, const CallContext& context, double timeout_s) {
  Attempt attempt;
  attempt.transfer.context = &context;
  CURL* curl = curl_easy_init();
  if (!curl) {
    attempt.code = CURLE_FAILED_INIT;
    return attempt;
  }
  char error_buffer[CURL_ERROR_SIZE] = {0};
  curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
  if (!s.api_key.empty()) headers = curl_slist_append(headers, ("Authorization: Bearer " + s.api_key).c_str());
  const std::string url = s.base_url + "/chat/completions";
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.c_str());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, on_body);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &attempt.transfer);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, on_header);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &attempt.transfer);
  curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
  curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, on_progress);
  curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &attempt.transfer);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error_buffer);
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, std::max(1L, static_cast<long>(timeout_s * 1000)));
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                   std::max(1L, static_cast<long>(std::min(timeout_s, s.connect_timeout_s) * 1000)));
  attempt.code = curl_easy_perform(curl);
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &attempt.http_status);
  attempt.curl_error = error_buffer[0] ? error_buffer : curl_easy_strerror(attempt.code);
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return attempt;
}

BackendResult from_curl_error(const Attempt& attempt) {
  switch (attempt.code) {
    case CURLE_OPERATION_TIMEDOUT:
      return {BackendStatus::Timeout, "", 0.0, "no reply before the deadline (" + attempt.curl_error + ")"};
    case CURLE_ABORTED_BY_CALLBACK:
      return {BackendStatus::Cancelled, "", 0.0, "cancelled by the client"};
    case CURLE_PARTIAL_FILE:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING:
      return {BackendStatus::Error, "", 0.0, "truncated or empty HTTP reply: " + attempt.curl_error};
    case CURLE_COULDNT_CONNECT:
    case CURLE_COULDNT_RESOLVE_HOST:
      return {BackendStatus::Error, "", 0.0, "cannot reach the model server: " + attempt.curl_error};
    default:
      return {BackendStatus::Error, "", 0.0, "curl: " + attempt.curl_error};
  }
}

void sleep_unless_cancelled(const CallContext& context, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
  while (std::chrono::steady_clock::now() < until && !context.is_cancelled()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

HttpOutcome interpret_http_reply(long http_status, const std::string& body, double retry_after_s) {
  if (http_status == 200) {
    const auto json = nlohmann::json::parse(body, nullptr, false);
    if (json.is_discarded()) return {BackendStatus::Error, "", "HTTP 200 with a body that is not JSON"};
    const auto choices = json.value("choices", nlohmann::json());
    if (!choices.is_array() || choices.empty() || !choices[0].is_object()) {
      return {BackendStatus::Error, "", "HTTP 200 without choices"};
    }
    const auto message = choices[0].value("message", nlohmann::json());
    if (!message.is_object() || !message.contains("content") || !message["content"].is_string()) {
      return {BackendStatus::Error, "", "HTTP 200 without choices[0].message.content"};
    }
    return {BackendStatus::Ok, message["content"].get<std::string>(), ""};
  }
  const std::string what = "HTTP " + std::to_string(http_status) + ": " + error_message(body);
  if (http_status == 408 || http_status == 504) return {BackendStatus::Timeout, "", what};
  if (http_status == 429 || http_status == 503) return {BackendStatus::Error, "", what, true, retry_after_s};
  return {BackendStatus::Error, "", what};
}

OpenAiBackend::OpenAiBackend(OpenAiSettings settings) : settings_(std::move(settings)) { init_curl_once(); }

std::string OpenAiBackend::request_body(const vlm::CompleteRequest& request) const {
  nlohmann::json content = nlohmann::json::array();
  for (const auto& part : request.parts()) {
    if (part.has_image()) {
      if (!part.image().label().empty()) content.push_back({{"type", "text"}, {"text", part.image().label() + ":"}});
      content.push_back({{"type", "image_url"},
                         {"image_url", {{"url", "data:image/jpeg;base64," + base64_of(part.image().jpeg())}}}});
    } else {
      content.push_back({{"type", "text"}, {"text", part.text()}});
    }
  }
  nlohmann::json messages = nlohmann::json::array();
  if (!request.system_prompt().empty()) messages.push_back({{"role", "system"}, {"content", request.system_prompt()}});
  messages.push_back({{"role", "user"}, {"content", content}});
  nlohmann::json body = {{"model", settings_.model},
                         {"messages", messages},
                         {"stream", false},
                         {"temperature", settings_.temperature},
                         {"max_tokens", request.max_tokens() > 0 ? request.max_tokens() : settings_.default_max_tokens}};
  const std::string schema_text =
      request.reply_schema_json().empty() ? std::string(vlm_reply::reply_schema(request.task())) : request.reply_schema_json();
  const auto schema = nlohmann::json::parse(schema_text, nullptr, false);
  if (settings_.json_schema && schema.is_object()) {
    body["response_format"] = {{"type", "json_schema"},
                               {"json_schema", {{"name", std::string(vlm_reply::task_name(request.task()))}, {"schema", schema}}}};
  }
  return body.dump();
}

BackendResult OpenAiBackend::complete(const vlm::CompleteRequest& request, const CallContext& context) {
  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  const std::string body = request_body(request);
  BackendResult result;
  for (int attempt_no = 1;; ++attempt_no) {
    const double left = std::min(context.seconds_left(), settings_.request_timeout_s);
    if (left <= 0.0) return {BackendStatus::Timeout, "", elapsed(), "no time left before the deadline"};
    const Attempt attempt = post(settings_, body, context, left);
    if (attempt.code != CURLE_OK) {
      result = from_curl_error(attempt);
      result.latency_s = elapsed();
      return result;
    }
    const HttpOutcome outcome = interpret_http_reply(attempt.http_status, attempt.transfer.body,
                                                     attempt.transfer.retry_after_s);
    const double wait_s = std::max(0.0, outcome.retry_after_s);
    const bool may_retry = outcome.retryable && attempt_no < settings_.max_attempts &&
                           wait_s <= settings_.retry_after_cap_s && wait_s < context.seconds_left();
    if (!may_retry) {
      std::string message = outcome.message;
      if (outcome.retryable && wait_s > settings_.retry_after_cap_s) {
        message += " (Retry-After " + std::to_string(wait_s) + " s exceeds the cap)";
      }
      return {outcome.status, outcome.text, elapsed(), message};
    }
    sleep_unless_cancelled(context, wait_s);
    if (context.is_cancelled()) return {BackendStatus::Cancelled, "", elapsed(), "cancelled by the client"};
  }
}

}  // namespace fsnav::vlm_proxy
