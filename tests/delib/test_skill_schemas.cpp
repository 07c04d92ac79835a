// One source per reply schema: skills/<name>.md. The deliberator's built-in entry and the
// proxy's default for the skill's task (vlm_reply::reply_schema) are made from it at build
// time; this checks that each one is the same JSON as the file's, so a copy that drifts
// (a hand edit, a wrong task in reply_schema(), a stale generated header) fails here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fsnav/deliberator/builtin_skills.hpp"
#include "fsnav/deliberator/skill.hpp"
#include "fsnav/vlm_reply/schemas.hpp"

namespace fs = std::filesystem;
using namespace fsnav;
using namespace fsnav::deliberator;

namespace {

const fs::path kSkills = fs::path(FSNAV_SOURCE_DIR) / "skills";

SkillSpec load_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  auto spec = parse_skill(text.str(), path.string());
  if (!spec) ADD_FAILURE() << spec.error();
  return spec ? *spec : SkillSpec{};
}

}  // namespace

TEST(SkillSchemas, EverySkillFileHasABuiltinEntryAndBack) {
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(kSkills)) {
    if (entry.path().extension() == ".md") files.insert(entry.path().stem().string());
  }
  std::set<std::string> builtins;
  for (const auto& b : builtin_skills()) builtins.insert(b.name);
  EXPECT_EQ(files, builtins);
}

TEST(SkillSchemas, BuiltinEntriesHaveTheSkillFilesSchemas) {
  for (const auto& b : builtin_skills()) {
    const SkillSpec file = load_file(kSkills / (b.name + ".md"));
    auto builtin = parse_skill(b.markdown, "built-in " + b.name);
    ASSERT_TRUE(builtin) << builtin.error();
    EXPECT_EQ(builtin->reply_schema, file.reply_schema) << b.name << ": built-in " << builtin->reply_schema.dump()
                                                        << "\n  skills/" << b.name << ".md " << file.reply_schema.dump();
    EXPECT_EQ(builtin->task, file.task) << b.name;
  }
}

TEST(SkillSchemas, ProxyDefaultsAreTheSkillFilesSchemas) {
  std::set<vlm::Task> tasks;
  for (const auto& b : builtin_skills()) {
    const SkillSpec file = load_file(kSkills / (b.name + ".md"));
    ASSERT_NE(file.task, vlm::TASK_UNSPECIFIED) << b.name;
    tasks.insert(file.task);
    const auto proxy = nlohmann::json::parse(vlm_reply::reply_schema(file.task), nullptr, false);
    EXPECT_EQ(proxy, file.reply_schema) << b.name << ": reply_schema(" << vlm_reply::task_name(file.task) << ") "
                                        << proxy.dump() << "\n  skills/" << b.name << ".md "
                                        << file.reply_schema.dump();
  }
  EXPECT_EQ(tasks.size(), builtin_skills().size()) << "two skills share a task";
  EXPECT_FALSE(tasks.count(vlm::TASK_VERIFY)) << "verify is the gate's, written once in schemas.hpp";
}
