#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fsnav/vlm_proxy/openai_backend.hpp"
#include "support/http_stub.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_proxy;
using fsnav::test::HttpStub;
using fsnav::test::StubReply;

namespace {

std::string completion(const std::string& content) {
  return nlohmann::json{{"id", "c1"},
                        {"object", "chat.completion"},
                        {"choices", {{{"index", 0},
                                      {"message", {{"role", "assistant"}, {"content", content}}},
                                      {"finish_reason", "stop"}}}}}
      .dump();
}

OpenAiSettings settings_for(const HttpStub& stub) {
  OpenAiSettings s;
  s.base_url = stub.base_url();
  s.model = "test-model";
  s.api_key = "secret-key";
  s.request_timeout_s = 10.0;
  s.retry_after_cap_s = 1.0;
  s.max_attempts = 2;
  return s;
}

CompleteRequest verify_request() {
  CompleteRequest r;
  r.set_run_id("run");
  r.set_decision_id("d");
  r.set_purpose(PURPOSE_GATE);
  r.set_task(TASK_VERIFY);
  r.set_system_prompt("You verify detections.");
  r.add_parts()->set_text("Is this a bed?");
  auto* image = r.add_parts()->mutable_image();
  image->set_jpeg(std::string("\xff\xd8\xff\xd9", 4));
  image->set_label("crop");
  return r;
}

CallContext within(std::chrono::milliseconds budget) { return {std::chrono::steady_clock::now() + budget, {}}; }

BackendResult call(const HttpStub& stub, std::chrono::milliseconds budget = std::chrono::seconds(5)) {
  OpenAiBackend backend(settings_for(stub));
  return backend.complete(verify_request(), within(budget));
}

}  // namespace

TEST(OpenAiBackend, SendsTheChatCompletionsWireFormat) {
  HttpStub stub([](const std::string&) { return HttpStub::json(200, completion(R"({"is_target":true,"confidence":0.9})")); });
  const BackendResult result = call(stub);
  ASSERT_EQ(result.status, BackendStatus::Ok) << result.message;
  EXPECT_EQ(result.text, R"({"is_target":true,"confidence":0.9})");
  const auto body = nlohmann::json::parse(stub.last_body());
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_EQ(body["stream"], false);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  const auto& content = body["messages"][1]["content"];
  EXPECT_EQ(content[0]["type"], "text");
  EXPECT_EQ(content[2]["type"], "image_url");
  EXPECT_EQ(content[2]["image_url"]["url"], "data:image/jpeg;base64,/9j/2Q==");
  EXPECT_EQ(body["response_format"]["type"], "json_schema");
  EXPECT_EQ(body["response_format"]["json_schema"]["schema"]["required"][0], "is_target");
}

TEST(OpenAiBackend, BadRequestWithNestedErrorBody) {
  HttpStub stub([](const std::string&) {
    return HttpStub::json(400, R"({"error":{"message":"image too large","type":"invalid_request_error"}})");
  });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Error);
  EXPECT_EQ(result.message, "HTTP 400: image too large");
}

TEST(OpenAiBackend, BadRequestWithFlatVllmErrorBody) {
  HttpStub stub([](const std::string&) {
    return HttpStub::json(400, R"({"object":"error","message":"max_tokens too large","type":"BadRequestError","code":400})");
  });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Error);
  EXPECT_EQ(result.message, "HTTP 400: max_tokens too large");
}

TEST(OpenAiBackend, RateLimitedHonoursRetryAfterWithinTheCap) {
  HttpStub stub([n = 0](const std::string&) mutable {
    if (n++ == 0) return HttpStub::json(429, R"({"error":{"message":"slow down"}})", "Retry-After: 0\r\n");
    return HttpStub::json(200, completion(R"({"is_target":false,"confidence":0.6})"));
  });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Ok) << result.message;
  EXPECT_EQ(stub.requests(), 2);
}

TEST(OpenAiBackend, RetryAfterBeyondTheCapFailsWithoutWaiting) {
  HttpStub stub([](const std::string&) {
    return HttpStub::json(429, R"({"error":{"message":"slow down"}})", "Retry-After: 120\r\n");
  });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Error);
  EXPECT_NE(result.message.find("exceeds the cap"), std::string::npos) << result.message;
  EXPECT_EQ(stub.requests(), 1);
}

TEST(OpenAiBackend, ServiceUnavailableIsABackendError) {
  HttpStub stub([](const std::string&) { return HttpStub::json(503, R"({"object":"error","message":"overloaded"})"); });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Error);
  EXPECT_EQ(result.message, "HTTP 503: overloaded");
  EXPECT_EQ(stub.requests(), 2) << "503 is retried once (max_attempts 2)";
}

TEST(OpenAiBackend, HangPastTheDeadlineIsATimeout) {
  HttpStub stub([](const std::string&) {
    StubReply reply = HttpStub::json(200, completion("{}"));
    reply.delay = std::chrono::milliseconds(3000);
    return reply;
  });
  const BackendResult result = call(stub, std::chrono::milliseconds(300));
  EXPECT_EQ(result.status, BackendStatus::Timeout) << result.message;
}

TEST(OpenAiBackend, CancellationAbortsTheTransfer) {
  HttpStub stub([](const std::string&) {
    StubReply reply = HttpStub::json(200, completion("{}"));
    reply.delay = std::chrono::milliseconds(3000);
    return reply;
  });
  OpenAiBackend backend(settings_for(stub));
  const auto started = std::chrono::steady_clock::now();
  const CallContext cancelled_soon{started + std::chrono::seconds(10),
                                   [started] { return std::chrono::steady_clock::now() - started > std::chrono::milliseconds(200); }};
  const BackendResult result = backend.complete(verify_request(), cancelled_soon);
  EXPECT_EQ(result.status, BackendStatus::Cancelled);
}

TEST(OpenAiBackend, TruncatedBodyIsAnError) {
  HttpStub stub([](const std::string&) {
    const std::string body = completion(R"({"is_target":true,"confidence":0.9})");
    return StubReply{"HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: " +
                     std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body.substr(0, body.size() / 2)};
  });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Error);
  EXPECT_NE(result.message.find("truncated"), std::string::npos) << result.message;
}

TEST(OpenAiBackend, NonJsonContentIsDeliveredForTheParserToReject) {
  HttpStub stub([](const std::string&) { return HttpStub::json(200, completion("I think it is a bed.")); });
  const BackendResult result = call(stub);
  EXPECT_EQ(result.status, BackendStatus::Ok);
  EXPECT_EQ(result.text, "I think it is a bed.");
}

TEST(OpenAiBackend, NonJsonBodyAndMissingContentAreErrors) {
  HttpStub html([](const std::string&) {
    return StubReply{"HTTP/1.1 200 OK\r\nContent-Length: 13\r\nConnection: close\r\n\r\n<html></html>"};
  });
  EXPECT_EQ(call(html).message, "HTTP 200 with a body that is not JSON");
  HttpStub empty([](const std::string&) { return HttpStub::json(200, R"({"choices":[]})"); });
  EXPECT_EQ(call(empty).message, "HTTP 200 without choices");
}

TEST(OpenAiBackend, UnreachableServerIsAnError) {
  std::string url;
  {
    HttpStub gone([](const std::string&) { return HttpStub::json(200, "{}"); });
    url = gone.base_url();
  }
  OpenAiSettings s;
  s.base_url = url;
  s.model = "m";
  const BackendResult result = OpenAiBackend(s).complete(verify_request(), within(std::chrono::seconds(2)));
  EXPECT_EQ(result.status, BackendStatus::Error);
  EXPECT_NE(result.message.find("cannot reach"), std::string::npos) << result.message;
}

TEST(OpenAiBackend, ApiKeyFromAnEnvironmentVariableNamedInConfig) {
  ::setenv("FSNAV_TEST_VLM_KEY", "from-env", 1);
  const auto config = fsnav::Config::parse(
      "base_url: http://127.0.0.1:1/v1\nmodel: m\napi_key_env: FSNAV_TEST_VLM_KEY\n", "openai.yaml");
  EXPECT_EQ(OpenAiSettings::from_config(config, ".").api_key, "from-env");
  const auto unset = fsnav::Config::parse("base_url: http://127.0.0.1:1/v1\nmodel: m\napi_key_env: FSNAV_NOT_SET_X\n",
                                          "openai.yaml");
  try {
    OpenAiSettings::from_config(unset, ".");
    FAIL();
  } catch (const fsnav::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("api_key_env"), std::string::npos);
    EXPECT_EQ(std::string(e.what()).find("from-env"), std::string::npos);
  }
}
