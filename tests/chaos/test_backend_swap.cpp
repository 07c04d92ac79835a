// Live backend swap during an evaluation (issue 9): a stack whose vlm_proxy starts on the
// `sim` backend, a real `fsnav-eval run --attach` on a few short episodes under `full`, and
// after its first episode result a real `fsnav-ctl set-backend openai` onto an
// OpenAI-compatible stub server answering every task with a reply that fits its schema.
// The run must finish with every record and no error, later calls must reach the new
// backend without a failed call, and no process may be left behind.
#include <nlohmann/json.hpp>

#include "chaos_stack.hpp"
#include "fsnav/common/process.hpp"
#include "support/openai_task_stub.hpp"

namespace fsnav_chaos {
namespace {

constexpr int kDomain = 27;
constexpr size_t kEpisodes = 3;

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
      edit_config(config / "eval.yaml", "map3d_command: *\\[[^\n]*\\]", "map3d_command: []");
    }));
    write_episode_file();
  }

  // The nearest episodes (the fixture sorts them farthest first).
  void write_episode_file() {
    fsnav::testing::write_episodes_file(dir_ / "episodes.jsonl",
                                        {episodes_.end() - kEpisodes, episodes_.end()});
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

  // The second backend: an OpenAI-compatible server answering every task.
  fsnav::test::OpenAiTaskStub stub_;
};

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
  EXPECT_GT(fsnav::test::calls_on(before, "sim"), 0u) << "the first episode made no model call: nothing was swapped mid-run";
  EXPECT_EQ(fsnav::test::calls_on(before, "openai"), 0u);
  EXPECT_EQ(after.value("backend", ""), "openai");
  EXPECT_EQ(after.value("swaps", nlohmann::json()).dump(), "\"1\"");
  EXPECT_GT(fsnav::test::calls_on(after, "openai"), 0u) << "no call reached the new backend after the swap";
  EXPECT_GT(stub_.requests(), stub_requests_at_swap);
  EXPECT_EQ(after.at("breakerState").value("openai", ""), "closed");
  const auto refusals = after.value("refusals", nlohmann::json::object());
  EXPECT_FALSE(refusals.contains("REFUSAL_BACKEND_ERROR")) << refusals.dump();
  EXPECT_FALSE(refusals.contains("REFUSAL_TIMEOUT")) << refusals.dump();
  EXPECT_EQ(stub_.unanswerable(), 0);
}

}  // namespace
}  // namespace fsnav_chaos
