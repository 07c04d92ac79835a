// Live backend swap during an evaluation (issue 9): a stack whose vlm_proxy starts on the
// `sim` backend, a real `fsnav-eval run --attach` on a few short episodes under `full`, and
// after its first episode result a real `fsnav-ctl set-backend openai` onto an
// OpenAI-compatible stub server answering every task with a reply that fits its schema.
// The run must finish with every record and no error, later calls must reach the new
// backend without a failed call, and no process may be left behind.
#include <nlohmann/json.hpp>

#include "chaos_stack.hpp"
#include "fsnav/common/process.hpp"
#include "http_stub.hpp"

namespace fsnav_chaos {
namespace {

constexpr int kDomain = 27;
constexpr size_t kEpisodes = 3;

// A schema-valid answer per task (the task is the response_format schema's name); empty
// for a task it does not know.
std::string stub_answer(const std::string& task) {
  if (task == "frontier_choice") return R"({"decision":"commit","choice":"A","reason":"stub"})";
  if (task == "verify") return R"({"is_target":true,"confidence":0.9})";
  if (task == "escape_heading") return R"({"heading_deg":90,"reason":"stub"})";
  if (task == "rescan") return R"({"found":false,"reason":"stub"})";
  if (task == "floor_change") return R"({"move":"stay"})";
  return "";
}

class BackendSwap : public ChaosStack {
 protected:
  void start_stack() {
    // The fixture gives the proxy a port of its own (listen and proxy_address in the config).
    ASSERT_NO_FATAL_FAILURE(start(kDomain, [&](const fs::path& config) {
      edit_config(config / "vlm_proxy.yaml", "base_url: *[^ #\n]+", "base_url: " + stub_.base_url());
      edit_config(config / "vlm_sim.yaml", "sleep: *true", "sleep: false");  // modelled time only: fast
      edit_config(config / "eval.yaml", "max_steps: *[0-9]+", "max_steps: 150");
      edit_config(config / "eval.yaml", "gnuplot: *[^ #\n]+", "gnuplot: \"\"");
      edit_config(config / "eval.yaml", "map_command: *\\[[^\n]*\\]", "map_command: []");
    }));
    write_episode_file();
  }

  // The nearest episodes (the fixture sorts them farthest first) as an fsnav-episodes/1 file.
  void write_episode_file() {
    std::ofstream out(dir_ / "episodes.jsonl");
    for (size_t i = episodes_.size() - kEpisodes; i < episodes_.size(); ++i) {
      const auto& e = episodes_[i];
      out << nlohmann::json{{"format", "fsnav-episodes/1"}, {"episode_id", e.episode_id}, {"building", e.building},
                            {"goal_category", e.goal_category}, {"floor", e.floor}, {"start_m", {e.x, e.y}},
                            {"start_yaw_rad", e.yaw}}
                 .dump()
          << "\n";
    }
  }

  fsnav::Process start_eval() {
    return fsnav::Process({fsnav::sibling_executable("fsnav-eval"),
                           {"run", "--attach", std::to_string(kDomain), "--buildings", (dir_ / "buildings").string(),
                            "--episodes", (dir_ / "episodes.jsonl").string(), "--arms", "full", "--out",
                            (dir_ / "eval").string(), "--config-dir", (dir_ / "config").string(), "--timeout-s", "120"},
                           {},
                           (dir_ / "eval.log").string(),
                           (dir_ / "eval.log").string()});
  }

  // Runs the real fsnav-ctl against the test stack's proxy; its exit status, stdout in `out`.
  int ctl(const std::vector<std::string>& words, std::string& out) {
    std::vector<std::string> args{"--config-dir", (dir_ / "config").string()};
    args.insert(args.end(), words.begin(), words.end());
    fs::remove(dir_ / "ctl.out");  // Process appends
    fsnav::Process p({fsnav::sibling_executable("fsnav-ctl"), args, {}, (dir_ / "ctl.out").string(),
                      (dir_ / "ctl.err").string()});
    const auto status = p.wait(20000ms);
    out = read_text(dir_ / "ctl.out");
    return status.value_or(-1);
  }

  size_t result_lines() const {
    std::ifstream in(dir_ / "eval" / "episodes.jsonl");
    size_t lines = 0;
    for (std::string line; std::getline(in, line);) lines += line.empty() ? 0 : 1;
    return lines;
  }

  // The second backend: an OpenAI-compatible server; requests it cannot answer get a 400.
  fsnav::test::StubReply openai_stub(const std::string& body) {
    const auto request = nlohmann::json::parse(body, nullptr, false);
    const std::string task =
        request.is_discarded() ? "" : request.value("/response_format/json_schema/name"_json_pointer, "");
    const std::string answer = stub_answer(task);
    if (answer.empty()) {
      ++unanswerable_;
      return fsnav::test::HttpStub::json(400, R"({"error":{"message":"the stub knows no task ')" + task + "'\"}}");
    }
    const nlohmann::json reply = {
        {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", answer}}}}}}};
    return fsnav::test::HttpStub::json(200, reply.dump());
  }

  std::atomic<int> unanswerable_{0};
  fsnav::test::HttpStub stub_{[this](const std::string& body) { return openai_stub(body); }};
};

// Calls the proxy recorded on `backend`: the sum of its latency histograms.
uint64_t calls_on(const nlohmann::json& stats, const std::string& backend) {
  uint64_t calls = 0;
  for (const auto& histogram : stats.value("latency", nlohmann::json::array())) {
    if (histogram.value("backend", "") != backend) continue;
    for (const auto& count : histogram.value("counts", nlohmann::json::array()))
      calls += std::stoull(count.is_string() ? count.get<std::string>() : count.dump());  // uint64 is a JSON string
  }
  return calls;
}

TEST_F(BackendSwap, SwapToAnotherBackendDuringAnEvaluationKeepsTheRunAndRoutesLaterCalls) {
  ASSERT_NO_FATAL_FAILURE(start_stack());
  fsnav::Process eval = start_eval();

  // Swap once the first episode is recorded, while the others still have to run.
  const auto until = std::chrono::steady_clock::now() + 120000ms;
  while (result_lines() == 0 && eval.running() && std::chrono::steady_clock::now() < until) {
    launcher_->supervise();
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_GE(result_lines(), 1u) << "no first result; " << read_text(dir_ / "eval.log");
  ASSERT_LT(result_lines(), kEpisodes) << "the run ended before the swap";
  std::string before_text, swap_text, after_text;
  ASSERT_EQ(ctl({"stats"}, before_text), 0) << read_text(dir_ / "ctl.err");
  ASSERT_EQ(ctl({"set-backend", "openai"}, swap_text), 0) << swap_text << read_text(dir_ / "ctl.err");
  const int stub_requests_at_swap = stub_.requests();

  const auto status = eval.wait(150000ms);
  ASSERT_TRUE(status.has_value()) << "fsnav-eval did not finish";
  EXPECT_EQ(*status, 0) << read_text(dir_ / "eval.log");

  // Every episode × arm exactly once, none an error line.
  const auto records = fsnav::eval::load_results((dir_ / "eval" / "episodes.jsonl").string()).records;
  std::map<std::string, int> per_key;
  for (const auto& r : records) {
    ++per_key[r.key()];
    EXPECT_TRUE(r.ok()) << r.key() << ": " << r.error;
  }
  EXPECT_EQ(per_key.size(), kEpisodes);
  for (const auto& [key, count] : per_key) EXPECT_EQ(count, 1) << key;

  // Later calls went to the new backend, and none failed there.
  ASSERT_EQ(ctl({"stats"}, after_text), 0) << read_text(dir_ / "ctl.err");
  const auto before = nlohmann::json::parse(before_text);
  const auto after = nlohmann::json::parse(after_text);
  EXPECT_EQ(before.value("backend", ""), "sim");
  EXPECT_GT(calls_on(before, "sim"), 0u) << "the first episode made no model call: nothing was swapped mid-run";
  EXPECT_EQ(calls_on(before, "openai"), 0u);
  EXPECT_EQ(after.value("backend", ""), "openai");
  EXPECT_EQ(after.value("swaps", nlohmann::json()).dump(), "\"1\"");
  EXPECT_GT(calls_on(after, "openai"), 0u) << "no call reached the new backend after the swap";
  EXPECT_GT(stub_.requests(), stub_requests_at_swap);
  EXPECT_EQ(after.at("breakerState").value("openai", ""), "closed");
  const auto refusals = after.value("refusals", nlohmann::json::object());
  EXPECT_FALSE(refusals.contains("REFUSAL_BACKEND_ERROR")) << refusals.dump();
  EXPECT_FALSE(refusals.contains("REFUSAL_TIMEOUT")) << refusals.dump();
  EXPECT_EQ(unanswerable_.load(), 0);
}

}  // namespace
}  // namespace fsnav_chaos
