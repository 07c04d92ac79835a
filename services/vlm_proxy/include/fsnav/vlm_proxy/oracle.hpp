#pragma once
// The sim's ground truth for the simulated VLM (docs/oracle.md). The sim backend asks
// through this interface so tests can inject a fake; DdsOracle asks sim_bridge over DDS.
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/common/expected.hpp"
#include "fsnav/common/oracle_kind.hpp"

namespace fsnav::vlm_proxy {

struct OracleQuestion {
  OracleKind kind = fsnav_msg_ORACLE_BEHIND_FRONTIER;
  std::string episode_id;
  int step = 0;
  int floor = 0;
  double x = 0.0;  // the frontier, the detection or the camera
  double y = 0.0;
  double yaw = 0.0;
  double from_x = 0.0;  // the robot, for questions about a direction
  double from_y = 0.0;
  std::string category;
  std::vector<std::pair<double, double>> targets;  // LineOfSight: points seen or not from (x, y)
};

// The most points one LineOfSight question carries (the IDL's bound on OracleQuery.targets).
inline constexpr size_t kMaxSightTargets = 32;

// How an oracle error begins when sim_bridge answered but refused the question (it is
// about an episode that is not running): the request is stale, the backend is healthy.
inline constexpr const char* kOracleRefused = "oracle refused: ";

class Oracle {
 public:
  virtual ~Oracle() = default;
  // The answer object of docs/oracle.md, or why there is none.
  virtual Expected<nlohmann::json, std::string> ask(const OracleQuestion& question,
                                                    std::chrono::steady_clock::time_point deadline) = 0;
};

// Asks sim_bridge over fsnav/sim/oracle_query → oracle_reply. One question at a time
// (the requester is not thread-safe); each waits at most until its deadline.
class DdsOracle final : public Oracle {
 public:
  DdsOracle(const dds::Participant& participant, const std::string& requester_name);
  ~DdsOracle() override;
  Expected<nlohmann::json, std::string> ask(const OracleQuestion& question,
                                            std::chrono::steady_clock::time_point deadline) override;

 private:
  struct Impl;
  std::mutex mutex_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsnav::vlm_proxy
