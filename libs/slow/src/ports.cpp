#include "fsnav/slow/ports.hpp"

namespace fsnav::slow {

std::string proxy_run_key(const std::string& run_id, const std::string& arm, const std::string& episode_id) {
  return run_id + "/" + arm + "/" + episode_id;
}

}  // namespace fsnav::slow
