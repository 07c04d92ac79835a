#pragma once
// The deliberator's DDS adapter: fsnav/delib/trigger -> fsnav/delib/command through the
// skills' loops, with the memory over DDS and the model through the vlm_proxy (DESIGN.md §1,
// §4). It follows the newest episode spec and reloads the skills when their files change.
#include <memory>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/deliberator/settings.hpp"

namespace fsnav::deliberator {

class DeliberatorNode {
 public:
  // Loads the skills and the knowledge graph named by `settings`; throws on a bad file.
  DeliberatorNode(dds::Participant& participant, DeliberatorSettings settings);
  ~DeliberatorNode();
  DeliberatorNode(const DeliberatorNode&) = delete;
  DeliberatorNode& operator=(const DeliberatorNode&) = delete;

  // Answers whatever triggers arrived, waiting at most 100 ms; reloads changed skills every
  // reload_check_s.
  void poll();

 private:
  struct Io;  // the skills, ports, deliberator, DDS entities and the waitset wired to them
  std::unique_ptr<Io> io_;
};

}  // namespace fsnav::deliberator
