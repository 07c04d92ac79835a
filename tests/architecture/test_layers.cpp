// The layers of docs/architecture.md ("Layers"), checked on the source tree: idl → common →
// libs → services and tools. A file of services/<a>/ includes no header of services/<b>/, a
// file of tools/<a>/ none of a service or of tools/<b>/, libs/ and common/ include no service
// or tool header, and common/ includes no library of libs/. Every services/*/main.cpp is at
// most 80 lines and no source file of services/, tools/, libs/ or common/ is over 500 lines.
// Each failure names the file and the line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

// A part of the tree: "common", or a folder of libs/, services/ or tools/ ("services/deliberator").
struct Part {
  std::string layer;  // common, libs, services, tools; empty outside them
  std::string name;   // the folder under the layer; empty for common
  std::string label() const { return name.empty() ? layer : layer + "/" + name; }
  bool operator==(const Part&) const = default;
};

Part part_of(const fs::path& relative) {
  auto it = relative.begin();
  if (it == relative.end()) return {};
  const std::string layer = it->string();
  if (layer == "common") return {"common", ""};
  if (layer != "libs" && layer != "services" && layer != "tools") return {};
  if (++it == relative.end()) return {};
  const fs::path name = *it;
  if (++it == relative.end()) return {};  // a file of the layer folder itself (CMakeLists.txt)
  return {layer, name.string()};
}

bool is_source(const fs::path& p) { return p.extension() == ".cpp" || p.extension() == ".hpp"; }

// What the include rules need to know about a tree.
class Tree {
 public:
  explicit Tree(fs::path root) : root_(std::move(root)) {
    for (const char* layer : {"common", "libs", "services", "tools"}) {
      if (!fs::is_directory(root_ / layer)) continue;
      for (const auto& entry : fs::recursive_directory_iterator(root_ / layer)) {
        if (!entry.is_regular_file() || !is_source(entry.path())) continue;
        sources_.push_back(fs::relative(entry.path(), root_));
      }
    }
    std::sort(sources_.begin(), sources_.end());
    for (const auto& file : sources_) {
      const Part part = part_of(file);
      const std::vector<fs::path> parts(file.begin(), file.end());
      // <part>/include/fsnav/<root>/...: the part exports the include root fsnav/<root>/.
      const std::size_t base = part.layer == "common" ? 1 : 2;
      if (parts.size() > base + 2 && parts[base] == "include" && parts[base + 1] == "fsnav")
        roots_.emplace(parts[base + 2].string(), part);
      // A header in the part's own folder (none today): the folder itself would be the include
      // directory its CMake target exports.
      if (part.layer != "common" && parts.size() == base + 1 && file.extension() == ".hpp")
        flat_headers_.emplace(file.filename().string(), part);
    }
  }

  const fs::path& root() const { return root_; }
  const std::vector<fs::path>& sources() const { return sources_; }
  const std::multimap<std::string, Part>& roots() const { return roots_; }

  // The part whose header `header` (as written in the #include) names, included from `from`;
  // nullopt for a header outside the four layers (the standard library, generated code).
  std::optional<Part> owner(const fs::path& from, const std::string& header) const {
    const fs::path beside = (root_ / from).parent_path() / header;
    if (fs::exists(beside)) {
      const fs::path relative = fs::relative(fs::weakly_canonical(beside), fs::weakly_canonical(root_));
      const Part part = part_of(relative);
      if (!part.layer.empty()) return part;
      return std::nullopt;
    }
    static const std::regex rooted(R"(^fsnav/([A-Za-z0-9_]+)/)");
    std::smatch m;
    if (std::regex_search(header, m, rooted)) {
      const auto it = roots_.find(m[1].str());
      if (it != roots_.end()) return it->second;
      return std::nullopt;
    }
    const auto it = flat_headers_.find(header);
    if (it != flat_headers_.end()) return it->second;
    return std::nullopt;
  }

 private:
  fs::path root_;
  std::vector<fs::path> sources_;
  std::multimap<std::string, Part> roots_;         // include root → the part exporting it
  std::multimap<std::string, Part> flat_headers_;  // header file name → the part exporting it
};

// Why `from` may not include a header of `to`, or empty when it may.
std::string forbidden(const Part& from, const Part& to) {
  if (from == to) return {};
  if (from.layer == "services" && to.layer == "services")
    return "a service includes another service's header (shared code belongs in libs/)";
  if (from.layer == "tools" && to.layer == "services") return "a tool includes a service's header";
  if (from.layer == "tools" && to.layer == "tools")
    return "a tool includes another tool's header (shared code belongs in libs/)";
  if ((from.layer == "libs" || from.layer == "common") && (to.layer == "services" || to.layer == "tools"))
    return from.layer + "/ includes a " + (to.layer == "services" ? "service's" : "tool's") + " header";
  if (from.layer == "common" && to.layer == "libs") return "common/ includes a header of libs/";
  return {};
}

// Every include of the tree that breaks a layer rule: "<file>:<line>: <rule>: #include ... (of <part>)".
std::vector<std::string> include_violations(const Tree& tree) {
  static const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<std::string> out;
  for (const auto& file : tree.sources()) {
    const Part from = part_of(file);
    std::ifstream in(tree.root() / file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      std::smatch m;
      if (line.find('#') == std::string::npos || !std::regex_search(line, m, include)) continue;
      const auto to = tree.owner(file, m[2].str());
      if (!to) continue;
      const std::string why = forbidden(from, *to);
      if (!why.empty())
        out.push_back(file.string() + ":" + std::to_string(number) + ": " + why + ": #include " + m[1].str() +
                      m[2].str() + (m[1].str() == "<" ? ">" : "\"") + " (of " + to->label() + ")");
    }
  }
  return out;
}

int line_count(const fs::path& file) {
  std::ifstream in(file);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

// Every file over its limit: services/*/main.cpp over 80 lines, any source file over 500.
std::vector<std::string> length_violations(const Tree& tree) {
  std::vector<std::string> out;
  for (const auto& file : tree.sources()) {
    const Part part = part_of(file);
    const int lines = line_count(tree.root() / file);
    const bool service_main = part.layer == "services" && file.parent_path() == fs::path("services") / part.name &&
                              file.filename() == "main.cpp";
    if (service_main && lines > 80)
      out.push_back(file.string() + ":" + std::to_string(lines) + ": a service's main.cpp is " + std::to_string(lines) +
                    " lines (at most 80: the logic belongs in the service's library)");
    else if (lines > 500)
      out.push_back(file.string() + ":" + std::to_string(lines) + ": " + std::to_string(lines) +
                    " lines (a source file has at most 500)");
  }
  return out;
}

// One name per part (docs/architecture.md "Layers"): a folder X of libs/ or services/, and of
// tools/ when it has headers, exports only the include root fsnav/X/, declares only namespaces
// fsnav::X (and those nested in it), and its CMakeLists.txt's libraries are fsnav_X and
// fsnav_X_<more>.
std::vector<std::string> naming_violations(const Tree& tree) {
  static const std::regex declared(R"(^\s*namespace\s+fsnav::([A-Za-z0-9_]+))");
  static const std::regex library(R"(add_library\s*\(\s*([A-Za-z0-9_]+))");
  std::vector<std::string> out;
  for (const auto& [root, part] : tree.roots())
    if (part.layer != "common" && root != part.name)
      out.push_back(part.label() + ": exports the include root fsnav/" + root + "/ (its name is fsnav/" + part.name +
                    "/)");
  for (const auto& file : tree.sources()) {
    const Part part = part_of(file);
    if (part.layer != "libs" && part.layer != "services") continue;
    std::ifstream in(tree.root() / file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      std::smatch m;
      if (std::regex_search(line, m, declared) && m[1].str() != part.name)
        out.push_back(file.string() + ":" + std::to_string(number) + ": namespace fsnav::" + m[1].str() +
                      " (the part's is fsnav::" + part.name + ")");
    }
  }
  for (const char* layer : {"libs", "services"}) {
    if (!fs::is_directory(tree.root() / layer)) continue;
    for (const auto& folder : fs::directory_iterator(tree.root() / layer)) {
      const fs::path lists = folder.path() / "CMakeLists.txt";
      if (!folder.is_directory() || !fs::exists(lists)) continue;
      const std::string name = folder.path().filename().string();
      std::ifstream in(lists);
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      for (std::sregex_iterator it(text.begin(), text.end(), library), end; it != end; ++it) {
        const std::string target = (*it)[1].str();
        if (target != "fsnav_" + name && target.rfind("fsnav_" + name + "_", 0) != 0)
          out.push_back(std::string(layer) + "/" + name + "/CMakeLists.txt: library " + target + " (the part's is fsnav_" +
                        name + ")");
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string listed(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += "  " + l + "\n";
  return out;
}

bool has_root(const Tree& tree, const std::string& root, const std::string& part) {
  const auto [first, last] = tree.roots().equal_range(root);
  return std::any_of(first, last, [&](const auto& kv) { return kv.second.label() == part; });
}

const Tree& source_tree() {
  static const Tree tree(FSNAV_SOURCE_DIR);
  return tree;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

}  // namespace

// The walk finds the tree's include roots, so the checks below have something to check.
TEST(Layers, FindsTheIncludeRootOfEveryPart) {
  const Tree& tree = source_tree();
  EXPECT_GT(tree.sources().size(), 100u);
  EXPECT_TRUE(has_root(tree, "common", "common"));
  for (const auto& part : {"libs/slow", "libs/vlm_client", "libs/launch", "services/deliberator",
                           "services/verification_gate", "services/reactive_base", "services/sim_bridge",
                           "services/vlm_proxy", "services/memory_store", "tools/eval", "tools/spy", "tools/map"}) {
    const std::string folder = fs::path(part).filename().string();
    EXPECT_TRUE(has_root(tree, folder, part)) << "fsnav/" << folder << "/ of " << part;
  }
  // Each include root belongs to one part.
  for (auto it = tree.roots().begin(); it != tree.roots().end(); it = tree.roots().upper_bound(it->first)) {
    const auto [first, last] = tree.roots().equal_range(it->first);
    for (auto other = first; other != last; ++other)
      EXPECT_EQ(other->second.label(), first->second.label()) << "fsnav/" << it->first << "/ is exported twice";
  }
}

TEST(Layers, NoPartIncludesAHeaderItsLayerMayNot) {
  const auto violations = include_violations(source_tree());
  EXPECT_TRUE(violations.empty()) << violations.size() << " includes break docs/architecture.md \"Layers\":\n"
                                  << listed(violations);
}

TEST(Layers, EveryPartHasOneName) {
  const auto violations = naming_violations(source_tree());
  EXPECT_TRUE(violations.empty()) << violations.size() << " names break docs/architecture.md's one naming scheme:\n"
                                  << listed(violations);
}

TEST(Layers, MainsAreThinAndSourceFilesShort) {
  const auto violations = length_violations(source_tree());
  EXPECT_TRUE(violations.empty()) << violations.size() << " files are too long:\n" << listed(violations);
}

// The checks themselves, on a small tree with one breach of each rule.
TEST(Layers, NamesTheFileAndLineOfEachBreach) {
  fsnav::testing::TempDir dir;
  const fs::path root = dir.path();
  write(root / "common/include/fsnav/common/log.hpp", "#pragma once\n");
  write(root / "common/src/log.cpp", "#include \"fsnav/common/log.hpp\"\n#include \"fsnav/json/json.hpp\"\n");
  write(root / "libs/json/include/fsnav/json/json.hpp", "#pragma once\n#include \"fsnav/common/log.hpp\"\n");
  write(root / "libs/json/src/json.cpp", "#include \"fsnav/json/json.hpp\"\n\n#include <fsnav/a/a.hpp>\n");
  write(root / "services/a/include/fsnav/a/a.hpp", "#pragma once\n#include \"fsnav/json/json.hpp\"\n");
  write(root / "services/a/src/a.cpp", "#include \"fsnav/a/a.hpp\"\n#include \"private.hpp\"\n");
  write(root / "services/a/src/private.hpp", "#pragma once\n");
  write(root / "services/b/include/fsnav/b/b.hpp", "#pragma once\n");
  write(root / "services/b/src/b.cpp",
        "#include \"fsnav/b/b.hpp\"\n#include <vector>\n  #  include \"fsnav/a/a.hpp\"\n"
        "#include \"../../a/src/private.hpp\"\n");
  write(root / "tools/launch/launcher.hpp", "#pragma once\n");
  write(root / "tools/u/include/fsnav/u/u.hpp", "#pragma once\n");
  write(root / "tools/t/main.cpp",
        "#include \"fsnav/b/b.hpp\"\n#include \"launcher.hpp\"\n#include \"fsnav/u/u.hpp\"\n#include \"fsnav/json/json.hpp\"\n");
  write(root / "services/b/main.cpp", std::string(81, '\n'));
  write(root / "services/a/main.cpp", std::string(80, '\n'));
  write(root / "libs/json/src/long.cpp", std::string(501, '\n'));
  write(root / "common/src/full.cpp", std::string(500, '\n'));

  const Tree tree(root);
  const auto includes = include_violations(tree);
  const std::vector<std::string> expected_includes{
      "common/src/log.cpp:2: common/ includes a header of libs/: #include \"fsnav/json/json.hpp\" (of libs/json)",
      "libs/json/src/json.cpp:3: libs/ includes a service's header: #include <fsnav/a/a.hpp> (of services/a)",
      "services/b/src/b.cpp:3: a service includes another service's header (shared code belongs in libs/): "
      "#include \"fsnav/a/a.hpp\" (of services/a)",
      "services/b/src/b.cpp:4: a service includes another service's header (shared code belongs in libs/): "
      "#include \"../../a/src/private.hpp\" (of services/a)",
      "tools/t/main.cpp:1: a tool includes a service's header: #include \"fsnav/b/b.hpp\" (of services/b)",
      "tools/t/main.cpp:2: a tool includes another tool's header (shared code belongs in libs/): "
      "#include \"launcher.hpp\" (of tools/launch)",
      "tools/t/main.cpp:3: a tool includes another tool's header (shared code belongs in libs/): "
      "#include \"fsnav/u/u.hpp\" (of tools/u)",
  };
  EXPECT_EQ(includes, expected_includes) << listed(includes);

  write(root / "services/b/CMakeLists.txt", "add_library(fsnav_b STATIC src/b.cpp)\nadd_library(fsnav_bee STATIC x.cpp)\n");
  write(root / "services/b/include/fsnav/bee/old.hpp", "#pragma once\nnamespace fsnav::bee {}\n");
  write(root / "services/a/src/ns.cpp", "namespace fsnav::a::detail {}\nnamespace fsnav::b {}\n");
  const Tree named(root);
  const std::vector<std::string> expected_names{
      "services/a/src/ns.cpp:2: namespace fsnav::b (the part's is fsnav::a)",
      "services/b/CMakeLists.txt: library fsnav_bee (the part's is fsnav_b)",
      "services/b/include/fsnav/bee/old.hpp:2: namespace fsnav::bee (the part's is fsnav::b)",
      "services/b: exports the include root fsnav/bee/ (its name is fsnav/b/)",
  };
  EXPECT_EQ(naming_violations(named), expected_names) << listed(naming_violations(named));

  const auto lengths = length_violations(tree);
  const std::vector<std::string> expected_lengths{
      "libs/json/src/long.cpp:501: 501 lines (a source file has at most 500)",
      "services/b/main.cpp:81: a service's main.cpp is 81 lines (at most 80: the logic belongs in the service's "
      "library)",
  };
  EXPECT_EQ(lengths, expected_lengths) << listed(lengths);
}
