// The proxy over real gRPC on loopback, in one process: client mapping, admin token,
// health, server-side cancellation, and hot swap under load.
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "support/temp_dir.hpp"
#include "fake_backend.hpp"
#include "fsnav/common/wait.hpp"
#include "fsnav/vlm_proxy/server.hpp"
#include "fsnav/vlm_client/client.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_proxy;
using fsnav::vlm_client::VlmAdminClient;
using fsnav::vlm_client::VlmClient;
using fsnav::test::FakeBackend;
using fsnav::test::request;

namespace {

std::chrono::steady_clock::time_point in(std::chrono::milliseconds d) { return std::chrono::steady_clock::now() + d; }

struct ServerTest : ::testing::Test {
  ServerTest() {
    std::ofstream(dir + "/token") << "t0ken\n";
    std::ofstream(dir + "/calls.jsonl") << R"({"run_id":"r","decision_id":"d","task":"verify","text":"{\"is_target\":false,\"confidence\":0.7}"})"
                                        << "\n";
    std::ofstream(dir + "/vlm_proxy.yaml") << R"(listen: 127.0.0.1:0
admin_token_file: token
backend: replay
budgets: {deliberation_calls: 20, deliberation_image_calls: 10, gate_calls: 100000, floor_calls: 2, decision_limit_s: 180}
breaker: {failure_threshold: 3, cooldown_s: 30}
latency_buckets_s: [1, 2, 4]
backends:
  replay: {log: calls.jsonl}
)";
    settings = std::make_unique<ProxySettings>(ProxySettings::load(dir + "/vlm_proxy.yaml"));
    ProxyOptions options;
    options.limits = settings->limits;
    proxy = std::make_unique<VlmProxy>(options, first, clock);
    admin = std::make_unique<ProxyAdmin>(*proxy, *settings, BackendDeps{nullptr, dir});
    server = std::make_unique<VlmServer>(*proxy, *admin, "127.0.0.1:0", 30.0);
    address = "127.0.0.1:" + std::to_string(server->port());
  }

  fsnav::testing::TempDir tmp{"vlm-server"};  // first: removed after everything that uses it
  std::string dir = tmp.str();
  fsnav::WallClock clock;
  std::shared_ptr<FakeBackend> first = std::make_shared<FakeBackend>("sim");
  std::unique_ptr<ProxySettings> settings;
  std::unique_ptr<VlmProxy> proxy;
  std::unique_ptr<ProxyAdmin> admin;
  std::unique_ptr<VlmServer> server;
  std::string address;
};

}  // namespace

TEST_F(ServerTest, CompleteOverGrpc) {
  VlmClient client(address);
  const auto reply = client.complete(request(PURPOSE_GATE, TASK_VERIFY, true), in(std::chrono::seconds(5)));
  EXPECT_EQ(reply.refusal(), REFUSAL_NONE) << reply.message();
  EXPECT_TRUE(reply.parsed());
  const auto counters = client.run_counters("run", in(std::chrono::seconds(5)));
  ASSERT_TRUE(counters);
  EXPECT_EQ(counters->gate_calls(), 1u);
}

TEST_F(ServerTest, ASecondProxyOnATakenPortFailsToStart) {
  // Two stacks on one machine must not share a port (gRPC would allow it by SO_REUSEPORT).
  try {
    VlmServer second(*proxy, *admin, address, 30.0);
    ADD_FAILURE() << "a second server started on " << address;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on " + address), std::string::npos) << e.what();
  }
}

TEST_F(ServerTest, ClientMapsTransportFailuresToRefusals) {
  first->hold = std::chrono::milliseconds(400);
  VlmClient client(address);
  EXPECT_EQ(client.complete(request(PURPOSE_GATE, TASK_VERIFY, true), in(std::chrono::milliseconds(50))).refusal(),
            REFUSAL_TIMEOUT);
  VlmClient nobody("127.0.0.1:1");
  const auto lost = nobody.complete(request(PURPOSE_GATE, TASK_VERIFY, true), in(std::chrono::milliseconds(500)));
  EXPECT_TRUE(lost.refusal() == REFUSAL_BACKEND_ERROR || lost.refusal() == REFUSAL_TIMEOUT) << lost.message();
  EXPECT_NE(lost.refusal(), REFUSAL_NONE);
}

TEST_F(ServerTest, ClientDeadlineCancelsTheBackendCall) {
  first->wait_for_cancel = true;
  VlmClient client(address);
  // 1 s: on a loaded machine a shorter deadline can pass before the server runs the handler at all.
  EXPECT_EQ(client.complete(request(PURPOSE_GATE, TASK_VERIFY, true), in(std::chrono::milliseconds(1000))).refusal(),
            REFUSAL_TIMEOUT);
  // Longer than the fake's own 10 s give-up: a loaded machine may deliver the cancellation late,
  // but a handler that never sees it fails the test.
  EXPECT_TRUE(fsnav::wait_until([&] { return first->saw_cancel.load(); }, std::chrono::milliseconds(12000)))
      << "the handler saw IsCancelled() and stopped (backend calls: " << first->calls << ")";
}

TEST_F(ServerTest, AdminNeedsTheToken) {
  VlmAdminClient wrong(address, "guess");
  const auto denied = wrong.stats(in(std::chrono::seconds(5)));
  ASSERT_FALSE(denied);
  EXPECT_NE(denied.error().find("wrong admin token"), std::string::npos);
  EXPECT_FALSE(wrong.set_backend("replay", "", in(std::chrono::seconds(5))));
  EXPECT_FALSE(wrong.reload(in(std::chrono::seconds(5))));
  EXPECT_EQ(proxy->stats().swaps(), 0u);

  VlmAdminClient right(address, "t0ken");
  const auto stats = right.stats(in(std::chrono::seconds(5)));
  ASSERT_TRUE(stats) << stats.error();
  EXPECT_EQ(stats->backend(), "sim");
}

TEST_F(ServerTest, SetBackendAndReloadSwitchBackends) {
  VlmAdminClient admin_client(address, "t0ken");
  const auto swapped = admin_client.set_backend("replay", "", in(std::chrono::seconds(5)));
  ASSERT_TRUE(swapped);
  EXPECT_TRUE(swapped->ok()) << swapped->message();
  VlmClient client(address);
  auto r = request(PURPOSE_GATE, TASK_VERIFY, true, "r", "d");
  const auto replayed = client.complete(r, in(std::chrono::seconds(5)));
  EXPECT_EQ(replayed.backend(), "replay");
  EXPECT_EQ(nlohmann::json::parse(replayed.json())["is_target"], false);
  const auto failed = admin_client.set_backend("openai", "", in(std::chrono::seconds(5)));
  ASSERT_TRUE(failed);
  EXPECT_FALSE(failed->ok());
  EXPECT_EQ(failed->backend(), "replay");
  const auto reloaded = admin_client.reload(in(std::chrono::seconds(5)));
  ASSERT_TRUE(reloaded);
  EXPECT_TRUE(reloaded->ok()) << reloaded->message();
  EXPECT_EQ(proxy->stats().swaps(), 2u);
}

TEST_F(ServerTest, HealthServiceReportsServing) {
  auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  grpc::CompletionQueue queue;
  grpc::Slice empty_request("", 0);
  grpc::ByteBuffer request_bytes(&empty_request, 1);  // HealthCheckRequest{service: ""}
  auto call = stub.PrepareUnaryCall(&context, "/grpc.health.v1.Health/Check", request_bytes, &queue);
  call->StartCall();
  grpc::ByteBuffer response;
  grpc::Status status;
  call->Finish(&response, &status, reinterpret_cast<void*>(1));
  void* tag = nullptr;
  bool ok = false;
  ASSERT_TRUE(queue.Next(&tag, &ok));
  ASSERT_TRUE(status.ok()) << status.error_message();
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(response.Dump(&slices).ok());
  std::string bytes;
  for (const auto& s : slices) bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  EXPECT_EQ(bytes, std::string("\x08\x01", 2)) << "HealthCheckResponse{status: SERVING}";
  queue.Shutdown();
  while (queue.Next(&tag, &ok)) {
  }
}

TEST_F(ServerTest, SwapUnderLoadFailsNoCall) {
  auto second = std::make_shared<FakeBackend>("openai");
  first->hold = second->hold = std::chrono::milliseconds(2);  // calls are in flight when swaps land
  std::atomic<bool> stop{false};
  std::atomic<int> answered{0}, failed{0};
  std::vector<std::thread> callers;
  for (int t = 0; t < 3; ++t) {
    callers.emplace_back([&, t] {
      VlmClient client(address);
      for (int i = 0; !stop; ++i) {
        const auto reply = client.complete(
            request(PURPOSE_GATE, TASK_VERIFY, true, "run-" + std::to_string(t)), in(std::chrono::seconds(5)));
        (reply.refusal() == REFUSAL_NONE && reply.parsed() ? answered : failed)++;
      }
    });
  }
  // At least 40 swaps, and on until both backends have answered calls: on a loaded machine the
  // callers' first calls may come after 40 quick swaps.
  uint64_t swaps = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (swaps < 40 || ((first->calls == 0 || second->calls == 0) && std::chrono::steady_clock::now() < give_up)) {
    proxy->swap(swaps % 2 == 0 ? std::static_pointer_cast<Backend>(second) : first);
    ++swaps;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  stop = true;
  for (auto& t : callers) t.join();
  EXPECT_EQ(failed.load(), 0);
  EXPECT_GT(answered.load(), 0);
  EXPECT_GT(first->calls.load(), 0);
  EXPECT_GT(second->calls.load(), 0);
  EXPECT_EQ(proxy->stats().swaps(), swaps);
}
