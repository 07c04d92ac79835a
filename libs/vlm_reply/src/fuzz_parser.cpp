// Fuzz target of the reply parser. Under clang it is a libFuzzer target; otherwise
// FSNAV_FUZZ_REPLAY_DRIVER adds a main() that runs every file of the given corpus
// folders plus a bounded number of seeded mutations of each (byte flips, truncations,
// insertions of JSON punctuation).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fsnav/vlm_reply/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = fsnav::vlm_reply::parse_reply(text);
  if (parsed) {
    // Invariants: the result is an object, and its serialisation parses back to itself.
    if (!parsed->is_object()) std::abort();
    auto again = fsnav::vlm_reply::parse_reply(parsed->dump());
    if (!again || *again != *parsed) std::abort();
  } else if (parsed.error().empty()) {
    std::abort();  // every rejection says why
  }
  return 0;
}

#ifdef FSNAV_FUZZ_REPLAY_DRIVER
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

void run(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
}

std::string mutate(std::string input, std::mt19937& rng) {
  static constexpr char punctuation[] = "{}[]\":,\\`\n0e-tfn ";
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const size_t at = input.empty() ? 0 : rng() % input.size();
    switch (rng() % 4) {
      case 0: if (!input.empty()) input[at] = static_cast<char>(rng()); break;
      case 1: input.resize(at); break;
      case 2: input.insert(at, 1, punctuation[rng() % (sizeof(punctuation) - 1)]); break;
      case 3: input.insert(at, input.substr(0, std::min<size_t>(input.size(), 64))); break;
    }
  }
  return input;
}

}  // namespace

// usage: fuzz_vlm_reply_parser [-mutations=N] [-seed=S] CORPUS_DIR_OR_FILE...
int main(int argc, char** argv) {
  int mutations = 200;
  unsigned seed = 1;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("-mutations=", 0) == 0) {
      mutations = std::stoi(arg.substr(11));
    } else if (arg.rfind("-seed=", 0) == 0) {
      seed = static_cast<unsigned>(std::stoul(arg.substr(6)));
    } else if (std::filesystem::is_directory(arg)) {
      for (const auto& entry : std::filesystem::directory_iterator(arg)) inputs.push_back(entry.path().string());
    } else {
      inputs.push_back(arg);
    }
  }
  std::mt19937 rng(seed);
  size_t runs = 0;
  for (const auto& path : inputs) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << "cannot read " << path << "\n";
      return 2;
    }
    const std::string seed_input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    run(seed_input);
    for (int m = 0; m < mutations; ++m) run(mutate(seed_input, rng));
    runs += 1 + static_cast<size_t>(mutations);
  }
  std::cout << "fuzz replay: " << inputs.size() << " seeds, " << runs << " inputs, no crash\n";
  return inputs.empty() ? 2 : 0;
}
#endif
