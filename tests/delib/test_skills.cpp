// Skill specs: the shipped files load; every malformed case falls back to the compiled-in
// entry with its reason; edits are picked up without a restart.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fsnav/deliberator/builtin_skills.hpp"
#include "fsnav/deliberator/knowledge_graph.hpp"
#include "fsnav/deliberator/settings.hpp"
#include "fsnav/deliberator/skill_registry.hpp"

namespace fs = std::filesystem;
using namespace fsnav;
using namespace fsnav::deliberator;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class SkillFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fsnav_skills_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    for (const auto& b : builtin_skills()) fs::copy_file(source(b.name), dir_ / (b.name + ".md"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  static fs::path source(const std::string& name) { return fs::path(FSNAV_SOURCE_DIR) / "skills" / (name + ".md"); }

  // Breaks the frontier skill with `edit`, loads, and returns the logged reason.
  std::string load_broken(const std::string& from, const std::string& to) {
    write(dir_ / "distant_frontier.md", replaced(read(source("distant_frontier")), from, to));
    SkillRegistry registry(dir_);
    const auto problems = registry.load();
    EXPECT_EQ(problems.size(), 1u);
    EXPECT_EQ(registry.by_name("distant_frontier")->source, "built-in");
    EXPECT_EQ(registry.fallbacks_total(), 1u);
    EXPECT_EQ(registry.by_name("rescan")->source, (dir_ / "rescan.md").string());
    return problems.empty() ? "" : problems[0].reason;
  }

  fs::path dir_;
};

TEST(SkillSpecs, ShippedSkillsLoadWithTheirBudgets) {
  SkillRegistry registry(fs::path(FSNAV_SOURCE_DIR) / "skills");
  EXPECT_TRUE(registry.load().empty());
  EXPECT_EQ(registry.fallbacks_now(), 0u);
  const SkillSpec* frontier = registry.for_trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER);
  ASSERT_NE(frontier, nullptr);
  EXPECT_EQ(frontier->name, "distant_frontier");
  EXPECT_EQ(frontier->budget.images_per_call, 2);
  EXPECT_EQ(frontier->task, vlm::TASK_FRONTIER_CHOICE);
  EXPECT_EQ(registry.for_trigger(fsnav_msg_TRIGGER_NO_DISPLACEMENT)->name, "recovery");
  EXPECT_EQ(registry.for_trigger(fsnav_msg_TRIGGER_CONTACT_STALL)->budget.rounds, 3);
  EXPECT_EQ(registry.for_trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION)->name, "rescan");
  EXPECT_EQ(registry.for_trigger(fsnav_msg_TRIGGER_FLOOR_STALL)->purpose, vlm::PURPOSE_FLOOR);
}

TEST(SkillSpecs, EveryBuiltinEntryParses) {
  for (const auto& b : builtin_skills()) {
    auto spec = parse_skill(b.markdown, "built-in " + b.name);
    ASSERT_TRUE(spec) << spec.error();
    EXPECT_EQ(spec->name, b.name);
  }
}

TEST(SkillSpecs, FillPromptReplacesKnownPlaceholders) {
  EXPECT_EQ(fill_prompt("find a {{goal}} in {{ room }}", {{"goal", "bed"}, {"room", "A"}}), "find a bed in A");
}

TEST_F(SkillFolder, BadYamlFallsBack) {
  EXPECT_NE(load_broken("budget:\n", "budget: [unclosed\n").find("distant_frontier.md"), std::string::npos);
}

TEST_F(SkillFolder, UnknownTriggerFallsBack) {
  EXPECT_NE(load_broken("triggers: [distant_frontier]", "triggers: [distant_frontier, door_opened]")
                .find("unknown trigger 'door_opened'"),
            std::string::npos);
}

TEST_F(SkillFolder, RoundsAboveTheCapFallBack) {
  const std::string reason = load_broken("rounds: 3 ", "rounds: 4 ");
  EXPECT_NE(reason.find("rounds"), std::string::npos) << reason;
  EXPECT_NE(reason.find("4"), std::string::npos) << reason;
}

TEST_F(SkillFolder, ImagesPerCallAboveTheCapFallBack) {
  EXPECT_NE(load_broken("images_per_call: 2", "images_per_call: 3").find("images_per_call"), std::string::npos);
}

TEST_F(SkillFolder, MissingSchemaFallsBack) {
  EXPECT_NE(load_broken("reply_schema: |", "reply_schem: |").find("reply_schem"), std::string::npos);
}

TEST_F(SkillFolder, SchemaThatIsNotJsonFallsBack) {
  EXPECT_NE(load_broken(R"({"type":"object","required":["decision"],)", "{not json,").find("not valid JSON"),
            std::string::npos);
}

TEST_F(SkillFolder, MissingPromptSectionFallsBack) {
  EXPECT_NE(load_broken("## image_round", "## picture_round").find("'## image_round' is missing"), std::string::npos);
}

TEST_F(SkillFolder, UnknownPlaceholderFallsBack) {
  EXPECT_NE(load_broken("{{candidates}}", "{{candidate_list}}").find("{{candidate_list}}"), std::string::npos);
}

TEST_F(SkillFolder, MissingFileFallsBack) {
  fs::remove(dir_ / "rescan.md");
  SkillRegistry registry(dir_);
  const auto problems = registry.load();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].skill, "rescan");
  EXPECT_NE(problems[0].reason.find("cannot be read"), std::string::npos);
  EXPECT_EQ(registry.for_trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION)->source, "built-in");
}

TEST_F(SkillFolder, EditsAreReloadedWithoutRestart) {
  SkillRegistry registry(dir_);
  EXPECT_TRUE(registry.load().empty());
  EXPECT_FALSE(registry.reload_if_changed());
  const fs::path file = dir_ / "recovery.md";
  write(file, replaced(read(file), "rounds: 3 ", "rounds: 2 "));
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(2));
  EXPECT_TRUE(registry.reload_if_changed());
  EXPECT_EQ(registry.by_name("recovery")->budget.rounds, 2);
  EXPECT_EQ(registry.loads(), 2u);

  write(file, "not a skill");
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(4));
  EXPECT_TRUE(registry.reload_if_changed());
  EXPECT_EQ(registry.by_name("recovery")->source, "built-in");
  EXPECT_EQ(registry.fallbacks_total(), 1u);
}

TEST(DeliberatorConfig, ShippedFilesLoad) {
  const std::string dir = std::string(FSNAV_SOURCE_DIR) + "/config";
  const auto settings = load_deliberator_settings(Config::load(dir + "/deliberator.yaml"), dir);
  EXPECT_EQ(settings.retrigger_min_steps, 15);
  EXPECT_EQ(settings.rescan.montage_tiles, 8);
  EXPECT_TRUE(settings.frontier.text_commit_needs_view);
  const auto graph = KnowledgeGraph::load(Config::load(settings.knowledge_graph));
  EXPECT_GT(graph.affinity("bed", "bedroom"), 0.9);
  EXPECT_EQ(graph.affinity("bed", "garage"), 0.0);
  for (const std::string goal : {"chair", "bed", "plant", "toilet", "tv_monitor", "sofa"}) EXPECT_TRUE(graph.knows(goal));
  EXPECT_EQ(graph.rooms_for("toilet").front().first, "bathroom");
}

TEST(DeliberatorConfig, WrongValuesStopWithKeyAndValue) {
  const std::string dir = std::string(FSNAV_SOURCE_DIR) + "/config";
  std::string text = read(dir + "/deliberator.yaml");
  try {
    load_deliberator_settings(Config::parse(replaced(text, "per_floor: 2", "per_floor: 5"), "deliberator.yaml"), dir);
    FAIL() << "per_floor 5 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rescan.per_floor"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      load_deliberator_settings(Config::parse(replaced(text, "retrigger_min_steps: 15", "retrigger_min_steps: 5"),
                                              "deliberator.yaml"),
                                dir),
      ConfigError);
  try {
    load_deliberator_settings(
        Config::parse(replaced(text, "text_commit_needs_view: true", "text_commit_needs_view: maybe"), "deliberator.yaml"),
        dir);
    FAIL() << "text_commit_needs_view: maybe accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("frontier.text_commit_needs_view"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("maybe"), std::string::npos) << e.what();
  }
  EXPECT_THROW(KnowledgeGraph::load(Config::parse("source: x\naffinity: {bed: {bedroom: 1.5}}", "kg.yaml")),
               ConfigError);
}

}  // namespace
