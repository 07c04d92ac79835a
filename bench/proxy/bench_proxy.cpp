// bench_proxy: the latency vlm_proxy adds over calling the sim backend in-process, and
// calls per second through gRPC on loopback. The oracle is an in-process fake so the
// figures are the proxy's own cost (DDS oracle round trips are measured by ddsperf).
//   bench_proxy [--calls N] [--threads T] [--image-bytes B]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "fsnav/vlm_proxy/server.hpp"
#include "fsnav/vlm_proxy/sim_backend.hpp"
#include "fsnav/vlm_client/client.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_proxy;
using fsnav::vlm_client::VlmClient;
using Clock = std::chrono::steady_clock;

namespace {

class InstantOracle final : public Oracle {
 public:
  fsnav::Expected<nlohmann::json, std::string> ask(const OracleQuestion&, Clock::time_point) override {
    return nlohmann::json{{"is_goal", true}, {"nearest_instance_m", 0.2}, {"nearest_category", "bed"}};
  }
};

CompleteRequest verify_request(int i, size_t image_bytes) {
  CompleteRequest r;
  r.set_run_id("bench-" + std::to_string(i % 64));
  r.set_decision_id("d" + std::to_string(i));
  r.set_purpose(PURPOSE_GATE);
  r.set_task(TASK_VERIFY);
  r.add_parts()->set_text("Is the object in the box a bed? Answer as JSON.");
  r.add_parts()->mutable_image()->set_jpeg(std::string(image_bytes, '\x55'));
  r.mutable_context()->set_goal_category("bed");
  return r;
}

struct Figures {
  double median_us, p99_us;
};

Figures percentiles(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[std::min(us.size() - 1, us.size() * 99 / 100)]};
}

template <class Call>
Figures time_calls(int n, Call&& call) {
  std::vector<double> us;
  us.reserve(n);
  for (int i = 0; i < n; ++i) {
    const auto start = Clock::now();
    call(i);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  return percentiles(std::move(us));
}

std::string make_config_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("fsnav_bench_proxy_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "token") << "bench\n";
  std::ofstream(dir / "calls.jsonl") << "";
  std::ofstream(dir / "vlm_proxy.yaml") << "listen: 127.0.0.1:0\nadmin_token_file: token\nbackend: replay\n"
                                           "budgets: {deliberation_calls: 20, deliberation_image_calls: 10, "
                                           "gate_calls: 100000000, floor_calls: 2, decision_limit_s: 180}\n"
                                           "breaker: {failure_threshold: 3, cooldown_s: 30}\n"
                                           "latency_buckets_s: [1, 2, 4]\nbackends:\n  replay: {log: calls.jsonl}\n";
  return dir.string();
}

}  // namespace

int main(int argc, char** argv) {
  int calls = 3000;
  int threads = 4;
  size_t image_bytes = 16 * 1024;  // a 224x224 JPEG thumbnail
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--calls") calls = std::stoi(argv[i + 1]);
    else if (flag == "--threads") threads = std::stoi(argv[i + 1]);
    else if (flag == "--image-bytes") image_bytes = std::stoul(argv[i + 1]);
  }
  spdlog::set_level(spdlog::level::warn);
  SimSettings sim_settings;
  sim_settings.fence_rate = 0.2;
  auto sim = std::make_shared<SimBackend>(sim_settings, std::make_shared<InstantOracle>());
  std::vector<CompleteRequest> requests;
  for (int i = 0; i < calls; ++i) requests.push_back(verify_request(i, image_bytes));
  const CallContext context{Clock::now() + std::chrono::hours(1), {}};

  const Figures direct = time_calls(calls, [&](int i) { sim->complete(requests[i], context); });

  const std::string dir = make_config_dir();
  const ProxySettings settings = ProxySettings::load(dir + "/vlm_proxy.yaml");
  fsnav::WallClock wall;
  ProxyOptions options;
  options.limits = settings.limits;
  VlmProxy proxy(options, sim, wall);
  const Figures core = time_calls(calls, [&](int i) { proxy.complete(requests[i], context); });

  ProxyAdmin admin(proxy, settings, {nullptr, dir});
  VlmServer server(proxy, admin, "127.0.0.1:0", 30.0);
  const std::string address = "127.0.0.1:" + std::to_string(server.port());
  VlmClient client(address);
  for (int i = 0; i < 50; ++i) client.complete(requests[i], Clock::now() + std::chrono::seconds(5));  // warm-up
  const Figures grpc = time_calls(calls, [&](int i) {
    client.complete(requests[i], Clock::now() + std::chrono::seconds(5));
  });

  std::atomic<int> done{0};
  const auto start = Clock::now();
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      VlmClient own(address);
      for (int i = t; i < calls; i += threads) {
        own.complete(requests[i], Clock::now() + std::chrono::seconds(5));
        ++done;
      }
    });
  }
  for (auto& w : workers) w.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  server.shutdown();

  std::printf("bench_proxy: %d verify calls, %zu-byte image each\n", calls, image_bytes);
  std::printf("  sim backend in-process      median %8.1f us   p99 %8.1f us\n", direct.median_us, direct.p99_us);
  std::printf("  VlmProxy::complete (no RPC) median %8.1f us   p99 %8.1f us\n", core.median_us, core.p99_us);
  std::printf("  gRPC loopback, 1 client     median %8.1f us   p99 %8.1f us\n", grpc.median_us, grpc.p99_us);
  std::printf("  added by the proxy          median %8.1f us   p99 %8.1f us\n", grpc.median_us - direct.median_us,
              grpc.p99_us - direct.p99_us);
  std::printf("  throughput, %d clients      %8.0f calls/s\n", threads, done.load() / seconds);
  std::filesystem::remove_all(dir);
  return 0;
}
