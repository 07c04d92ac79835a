#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/temp_dir.hpp"
#include "fake_backend.hpp"
#include "fsnav/vlm_proxy/admin.hpp"
#include "fsnav/vlm_proxy/proxy.hpp"
#include "fsnav/vlm_proxy/proxy_settings.hpp"
#include "fsnav/vlm_proxy/replay_backend.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_proxy;
using fsnav::vlm_client::read_token_file;
using fsnav::test::FakeBackend;
using fsnav::test::request;
using fsnav::test::seconds;

namespace {

ProxyOptions options() {
  ProxyOptions o;
  o.limits.gate_calls = 3;
  o.limits.floor_calls = 1;
  o.breaker = {3, 30.0};
  return o;
}

}  // namespace

TEST(Proxy, AnswersParsesAndCounts) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("sim", "```json\n{\"is_target\": true, \"confidence\": 0.9}\n```");
  VlmProxy proxy(options(), backend, clock);
  const CompleteReply reply = proxy.complete(request(PURPOSE_GATE, TASK_VERIFY, true), seconds(5));
  EXPECT_EQ(reply.refusal(), REFUSAL_NONE);
  EXPECT_TRUE(reply.parsed()) << reply.message();
  EXPECT_EQ(nlohmann::json::parse(reply.json())["is_target"], true);
  EXPECT_EQ(reply.backend(), "sim");
  EXPECT_EQ(reply.counters().gate_calls(), 1u);
  EXPECT_EQ(reply.counters().calls(), 0u);
}

TEST(Proxy, UnparsableOrOffSchemaRepliesAreReturnedUnparsed) {
  fsnav::ManualClock clock;
  VlmProxy prose(options(), std::make_shared<FakeBackend>("sim", "It is a bed, I think."), clock);
  const auto a = prose.complete(request(PURPOSE_GATE, TASK_VERIFY, true), seconds(5));
  EXPECT_EQ(a.refusal(), REFUSAL_NONE);
  EXPECT_FALSE(a.parsed());
  EXPECT_EQ(a.text(), "It is a bed, I think.");
  EXPECT_EQ(a.message(), "unparsable reply: no JSON object in the reply");
  VlmProxy off(options(), std::make_shared<FakeBackend>("sim", R"({"heading_deg": 90})"), clock);
  const auto b = off.complete(request(PURPOSE_GATE, TASK_VERIFY, true), seconds(5));
  EXPECT_FALSE(b.parsed());
  EXPECT_EQ(b.message(), "reply does not fit the verify schema: $: missing required \"is_target\"");
}

TEST(Proxy, MalformedRequestsAreRefusedWithoutSpendingBudget) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("sim");
  VlmProxy proxy(options(), backend, clock);
  auto no_run = request(PURPOSE_DELIBERATION, TASK_VERIFY, false, "");
  auto no_purpose = request(PURPOSE_UNSPECIFIED, TASK_VERIFY, false);
  auto no_task = request(PURPOSE_DELIBERATION, TASK_UNSPECIFIED, false);
  auto no_parts = request(PURPOSE_DELIBERATION, TASK_VERIFY, false);
  no_parts.clear_parts();
  auto empty_image = request(PURPOSE_DELIBERATION, TASK_VERIFY, false);
  empty_image.add_parts()->mutable_image();
  auto bad_enum = request(PURPOSE_DELIBERATION, TASK_VERIFY, false);
  bad_enum.set_purpose(static_cast<Purpose>(42));
  for (const auto& bad : {no_run, no_purpose, no_task, no_parts, empty_image, bad_enum}) {
    const auto reply = proxy.complete(bad, seconds(5));
    EXPECT_EQ(reply.refusal(), REFUSAL_INVALID_REQUEST);
    EXPECT_FALSE(reply.message().empty());
  }
  EXPECT_EQ(backend->calls.load(), 0);
  EXPECT_EQ(proxy.run_counters("run").calls(), 0u);
}

TEST(Proxy, BudgetRefusalsAreTyped) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("sim", R"({"found": false})");
  VlmProxy proxy(options(), backend, clock);
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(proxy.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, true, "run", "d" + std::to_string(i)),
                             seconds(5)).refusal(), REFUSAL_NONE);
  }
  EXPECT_EQ(proxy.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, true), seconds(5)).refusal(),
            REFUSAL_IMAGE_BUDGET);
  for (int i = 0; i < 10; ++i) proxy.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, false), seconds(5));
  const auto spent = proxy.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, false), seconds(5));
  EXPECT_EQ(spent.refusal(), REFUSAL_CALL_BUDGET);
  EXPECT_EQ(spent.counters().calls(), 20u);
  EXPECT_EQ(spent.counters().image_calls(), 10u);
  EXPECT_EQ(backend->calls.load(), 20);
  EXPECT_EQ(proxy.complete(request(PURPOSE_FLOOR, TASK_FLOOR_CHANGE, false), seconds(5)).refusal(), REFUSAL_NONE);
  EXPECT_EQ(proxy.complete(request(PURPOSE_FLOOR, TASK_FLOOR_CHANGE, false), seconds(5)).refusal(),
            REFUSAL_PURPOSE_CAP);
  const StatsReply stats = proxy.stats();
  EXPECT_EQ(stats.refusals().at("REFUSAL_IMAGE_BUDGET"), 1u);
  EXPECT_EQ(stats.refusals().at("REFUSAL_CALL_BUDGET"), 1u);
  EXPECT_EQ(stats.refusals().at("REFUSAL_PURPOSE_CAP"), 1u);
  EXPECT_EQ(stats.calls(), 21u);
}

TEST(Proxy, BreakerOpensOnFailuresAndProbesAfterCooldown) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("openai");
  backend->status = BackendStatus::Timeout;
  VlmProxy proxy(options(), backend, clock);
  const auto gate = [&] { return proxy.complete(request(PURPOSE_DELIBERATION, TASK_VERIFY, true), seconds(5)); };
  EXPECT_EQ(gate().refusal(), REFUSAL_TIMEOUT);
  backend->status = BackendStatus::Error;
  EXPECT_EQ(gate().refusal(), REFUSAL_BACKEND_ERROR);
  EXPECT_EQ(gate().refusal(), REFUSAL_BACKEND_ERROR);
  EXPECT_EQ(proxy.stats().breaker_state().at("openai"), "open");
  const int calls_when_opened = backend->calls.load();
  EXPECT_EQ(gate().refusal(), REFUSAL_BREAKER_OPEN);
  EXPECT_EQ(backend->calls.load(), calls_when_opened) << "an open breaker keeps calls off the backend";
  EXPECT_EQ(proxy.run_counters("run").calls(), 3u) << "a refused call is not counted";
  clock.advance(30.0);
  backend->status = BackendStatus::Ok;
  EXPECT_EQ(gate().refusal(), REFUSAL_NONE);
  EXPECT_EQ(proxy.stats().breaker_state().at("openai"), "closed");
}

TEST(Proxy, StaleRequestsTheBackendRejectsLeaveTheBreakerClosed) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("sim");
  backend->status = BackendStatus::Rejected;  // e.g. the oracle says the episode already ended
  VlmProxy proxy(options(), backend, clock);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(proxy.complete(request(PURPOSE_DELIBERATION, TASK_VERIFY, true), seconds(5)).refusal(),
              REFUSAL_INVALID_REQUEST);
  }
  EXPECT_EQ(proxy.stats().breaker_state().at("sim"), "closed");
  backend->status = BackendStatus::Ok;
  EXPECT_EQ(proxy.complete(request(PURPOSE_DELIBERATION, TASK_VERIFY, true), seconds(5)).refusal(), REFUSAL_NONE);
}

TEST(Proxy, WatchdogDisablesTheRunAfterALongDecision) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("sim", R"({"found": false})");
  backend->latency_s = 100.0;  // modelled seconds per call
  VlmProxy proxy(options(), backend, clock);
  auto call = [&](Purpose p, const char* decision) {
    return proxy.complete(request(p, TASK_RESCAN, false, "run", decision), seconds(5));
  };
  EXPECT_EQ(call(PURPOSE_DELIBERATION, "d1").refusal(), REFUSAL_NONE);
  EXPECT_LT(backend->last_seconds_left, 5.1);
  const auto second = call(PURPOSE_DELIBERATION, "d1");  // 200 s in one decision
  EXPECT_EQ(second.refusal(), REFUSAL_NONE);
  EXPECT_TRUE(second.counters().disabled());
  EXPECT_DOUBLE_EQ(second.counters().think_s(), 200.0);
  EXPECT_EQ(call(PURPOSE_DELIBERATION, "d2").refusal(), REFUSAL_WATCHDOG);
  EXPECT_EQ(call(PURPOSE_GATE, "g1").refusal(), REFUSAL_WATCHDOG);
  EXPECT_EQ(backend->calls.load(), 2);
}

TEST(Proxy, BackendDeadlineIsTheEarlierOfClientAndWatchdog) {
  fsnav::ManualClock clock;
  auto backend = std::make_shared<FakeBackend>("sim", R"({"found": false})");
  backend->latency_s = 170.0;
  VlmProxy proxy(options(), backend, clock);
  proxy.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, false), seconds(1000));
  proxy.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, false), seconds(1000));
  EXPECT_LT(backend->last_seconds_left, 10.1) << "only 10 s of the decision's 180 s were left";
}

TEST(Proxy, SwapInstallsTheNewBackendAndKeepsBreakersPerBackend) {
  fsnav::ManualClock clock;
  auto failing = std::make_shared<FakeBackend>("openai");
  failing->status = BackendStatus::Error;
  VlmProxy proxy(options(), failing, clock);
  for (int i = 0; i < 3; ++i) proxy.complete(request(PURPOSE_GATE, TASK_VERIFY, true, "r" + std::to_string(i)), seconds(5));
  EXPECT_EQ(proxy.swap(std::make_shared<FakeBackend>("sim")), "openai");
  const auto reply = proxy.complete(request(PURPOSE_GATE, TASK_VERIFY, true, "r9"), seconds(5));
  EXPECT_EQ(reply.refusal(), REFUSAL_NONE);
  EXPECT_EQ(reply.backend(), "sim");
  const auto stats = proxy.stats();
  EXPECT_EQ(stats.swaps(), 1u);
  EXPECT_EQ(stats.breaker_state().at("openai"), "open");
  EXPECT_EQ(stats.breaker_state().at("sim"), "closed");
  ASSERT_FALSE(stats.latency().empty());
  EXPECT_EQ(stats.latency(0).counts_size(), stats.latency(0).bounds_s_size() + 1);
}

TEST(Replay, RecordedCallsReplayInOrderPerKey) {
  const fsnav::testing::TempDir tmp("vlm-replay");
  const std::string dir = tmp.str();
  const std::string log = dir + "/calls.jsonl";
  std::filesystem::remove(log);
  {
    fsnav::ManualClock clock;
    ProxyOptions o = options();
    o.record_path = log;
    VlmProxy recording(o, std::make_shared<FakeBackend>("sim", R"({"found": true, "view": 2})"), clock);
    recording.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, true, "run", "d1"), seconds(5));
    recording.complete(request(PURPOSE_DELIBERATION, TASK_RESCAN, true, "run", "d1"), seconds(5));
  }
  ReplayBackend replay(log);
  EXPECT_EQ(replay.remaining(), 2u);
  const auto r = request(PURPOSE_DELIBERATION, TASK_RESCAN, true, "run", "d1");
  EXPECT_EQ(replay.complete(r, seconds(1)).text, R"({"found": true, "view": 2})");
  EXPECT_EQ(replay.complete(r, seconds(1)).status, BackendStatus::Ok);
  const auto none = replay.complete(r, seconds(1));
  EXPECT_EQ(none.status, BackendStatus::Error);
  EXPECT_EQ(none.message, "no recorded reply for run run, decision d1, task rescan");
}

TEST(Replay, MalformedLogNamesFileAndLine) {
  const fsnav::testing::TempDir tmp("vlm-replay-bad");
  const std::string log = tmp.file("bad.jsonl");
  std::ofstream(log) << R"({"run_id":"r","decision_id":"d","task":"verify","text":"{}"})" << "\n"
                     << R"({"run_id":"r","decision_id":"d","task":"verify"})" << "\n";
  try {
    ReplayBackend replay(log);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "replay log " + log + ":2: \"text\" must be a string");
  }
  EXPECT_THROW(ReplayBackend("/nonexistent/replay.jsonl"), std::runtime_error);
}

TEST(ProxySettings, ShippedConfigLoads) {
  const auto s = ProxySettings::load(std::string(FSNAV_SOURCE_DIR) + "/config/vlm_proxy.yaml");
  EXPECT_EQ(s.limits.deliberation_calls, 20u);
  EXPECT_EQ(s.limits.deliberation_image_calls, 10u);
  EXPECT_DOUBLE_EQ(s.limits.decision_limit_s, 180.0);
  EXPECT_EQ(s.listen.rfind("127.0.0.1:", 0), 0u);
  EXPECT_EQ(s.backend, "sim");
}

TEST(ProxySettings, MalformedConfigIsRejectedNamingKeyValueAndAllowed) {
  const std::string good = R"(listen: 127.0.0.1:0
admin_token_file: token
backend: replay
budgets: {deliberation_calls: 20, deliberation_image_calls: 10, gate_calls: 5, floor_calls: 2, decision_limit_s: 180}
breaker: {failure_threshold: 3, cooldown_s: 30}
latency_buckets_s: [1, 2, 4]
backends:
  replay: {log: calls.jsonl}
)";
  EXPECT_NO_THROW(ProxySettings::parse(good, "p.yaml", "."));
  auto error_of = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    try {
      ProxySettings::parse(text, "p.yaml", ".");
    } catch (const fsnav::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string backend = error_of("backend: replay", "backend: gpt");
  EXPECT_NE(backend.find("p.yaml: key 'backend'"), std::string::npos) << backend;
  EXPECT_NE(backend.find("gpt"), std::string::npos) << backend;
  EXPECT_NE(backend.find("sim, openai, replay"), std::string::npos) << backend;
  const std::string images = error_of("deliberation_image_calls: 10", "deliberation_image_calls: 30");
  EXPECT_NE(images.find("budgets.deliberation_image_calls"), std::string::npos) << images;
  EXPECT_NE(images.find("30"), std::string::npos) << images;
  EXPECT_NE(error_of("[1, 2, 4]", "[1, 4, 2]").find("strictly increasing"), std::string::npos);
  EXPECT_NE(error_of("listen: 127.0.0.1:0", "listen: localhost").find("host:port"), std::string::npos);
  EXPECT_NE(error_of("cooldown_s: 30", "cooldwn_s: 30").find("cooldwn_s"), std::string::npos);
  EXPECT_NE(error_of("replay: {log: calls.jsonl}", "replay: {log: calls.jsonl}\n  gemini: {}").find("gemini"),
            std::string::npos);
}

TEST(ProxySettings, TokenFileIsCreatedOnceAndRead) {
  const fsnav::testing::TempDir tmp("vlm-token");
  const std::string path = tmp.file("sub/admin.token");
  std::filesystem::remove(path);
  EXPECT_TRUE(ensure_token_file(path));
  const std::string token = read_token_file(path);
  EXPECT_EQ(token.size(), 32u);
  EXPECT_FALSE(ensure_token_file(path));
  EXPECT_EQ(read_token_file(path), token);
  EXPECT_EQ(std::filesystem::status(path).permissions() & std::filesystem::perms::group_read,
            std::filesystem::perms::none);
  EXPECT_THROW(read_token_file(path + ".missing"), fsnav::ConfigError);
}

TEST(ProxyAdmin, FailedSwapKeepsTheRunningBackend) {
  const fsnav::testing::TempDir tmp("vlm-admin");
  const std::string dir = tmp.str();
  std::ofstream(dir + "/token") << "s3cret\n";
  std::ofstream(dir + "/calls.jsonl") << "";
  std::ofstream(dir + "/vlm_proxy.yaml") << R"(listen: 127.0.0.1:0
admin_token_file: token
backend: replay
budgets: {deliberation_calls: 20, deliberation_image_calls: 10, gate_calls: 5, floor_calls: 2, decision_limit_s: 180}
breaker: {failure_threshold: 3, cooldown_s: 30}
latency_buckets_s: [1, 2, 4]
backends:
  replay: {log: calls.jsonl}
  openai: {base_url: "ftp://nowhere", model: m}
)";
  const auto settings = ProxySettings::load(dir + "/vlm_proxy.yaml");
  fsnav::ManualClock clock;
  VlmProxy proxy(options(), std::make_shared<ReplayBackend>(dir + "/calls.jsonl"), clock);
  ProxyAdmin admin(proxy, settings, {nullptr, dir});
  EXPECT_TRUE(admin.token_ok("s3cret"));
  EXPECT_FALSE(admin.token_ok("s3cre"));
  EXPECT_FALSE(admin.token_ok(""));
  const auto bad_url = admin.set_backend("openai", "");
  EXPECT_FALSE(bad_url.ok);
  EXPECT_NE(bad_url.message.find("base_url"), std::string::npos) << bad_url.message;
  EXPECT_EQ(bad_url.backend, "replay");
  const auto no_oracle = admin.set_backend("sim", "");
  EXPECT_FALSE(no_oracle.ok);
  EXPECT_FALSE(admin.set_backend("gemini", "").ok);
  EXPECT_EQ(proxy.backend_name(), "replay");
  const auto reloaded = admin.reload();
  EXPECT_TRUE(reloaded.ok) << reloaded.message;
  EXPECT_EQ(proxy.stats().swaps(), 1u);
}
