#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fsnav/vlm_proxy/sim_backend.hpp"
#include "fsnav/vlm_reply/parser.hpp"
#include "fsnav/vlm_reply/schemas.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_proxy;

namespace {

// Ground truth by hand: what lies behind each frontier point, and the other kinds.
class FakeOracle final : public Oracle {
 public:
  std::map<std::pair<double, double>, nlohmann::json> behind;  // frontier (x, y) -> answer
  // Robot at yaw 0: 0 and 30° lie inside a 79° view, 90° and 180° outside it.
  nlohmann::json headings = {{"headings_rad", {0.0, 0.5235988, 1.5707963, 3.1415926}},
                             {"clearance_m", {0.2, 2.0, 3.0, 1.0}}};
  bool is_goal = true;
  std::map<std::pair<double, double>, bool> passage;  // camera (x, y) -> shows a passage
  std::vector<int> goal_floors{1};
  std::set<std::pair<double, double>> hidden;  // points a wall hides from every camera
  bool fail = false;
  int questions = 0;
  int sight_questions = 0;

  fsnav::Expected<nlohmann::json, std::string> ask(const OracleQuestion& q,
                                                   std::chrono::steady_clock::time_point) override {
    ++questions;
    if (fail) return fsnav::unexpected(std::string("no sim_bridge serves the oracle"));
    switch (q.kind) {
      case fsnav_msg_ORACLE_BEHIND_FRONTIER: return behind.at({q.x, q.y});
      case fsnav_msg_ORACLE_IS_GOAL_INSTANCE: return nlohmann::json{{"is_goal", is_goal}};
      case fsnav_msg_ORACLE_FREE_HEADINGS: return headings;
      case fsnav_msg_ORACLE_KEYFRAME_PASSAGE: return nlohmann::json{{"shows_passage", passage[{q.x, q.y}]}, {"kind", "door"}};
      case fsnav_msg_ORACLE_GOAL_FLOOR: return nlohmann::json{{"goal_floors", goal_floors}, {"robot_floor", 0}};
      case fsnav_msg_ORACLE_LINE_OF_SIGHT: {
        ++sight_questions;
        nlohmann::json in_sight = nlohmann::json::array();
        for (const auto& point : q.targets) in_sight.push_back(!hidden.count(point));
        return nlohmann::json{{"in_sight", in_sight}};
      }
    }
    return fsnav::unexpected(std::string("unknown kind"));
  }
};

SimSettings perfect() {
  SimSettings s;
  s.text_accuracy = 1.0;
  s.image_accuracy = 1.0;
  s.dilution_per_image = 0.0;
  s.min_accuracy = 0.5;
  s.affinity["bed"] = {"bedroom"};
  return s;
}

nlohmann::json within(bool three, bool six) { return {{"goal_within_m", {{"3", three}, {"6", six}}}}; }

CompleteRequest frontier_request(const std::vector<std::tuple<std::string, double, std::string>>& candidates) {
  CompleteRequest r;
  r.set_run_id("run");
  r.set_decision_id("d1");
  r.set_purpose(PURPOSE_DELIBERATION);
  r.set_task(TASK_FRONTIER_CHOICE);
  r.add_parts()->set_text("Which frontier?");
  auto* ctx = r.mutable_context();
  ctx->set_episode_id("ep");
  ctx->set_goal_category("bed");
  for (const auto& [label, x, description] : candidates) {
    auto* c = ctx->add_candidates();
    c->set_label(label);
    c->set_x(x);
    c->set_y(0.0);
    c->set_description(description);
  }
  return r;
}

void add_view(CompleteRequest& r, const std::string& label, double x, double y, double yaw) {
  auto* image = r.add_parts()->mutable_image();
  image->set_jpeg("\xff\xd8\xff\xd9");
  image->set_label(label);
  image->set_x(x);
  image->set_y(y);
  image->set_yaw(yaw);
}

nlohmann::json answer(SimBackend& sim, const CompleteRequest& r) {
  const CallContext ctx{std::chrono::steady_clock::now() + std::chrono::seconds(5), {}};
  const BackendResult result = sim.complete(r, ctx);
  EXPECT_EQ(result.status, BackendStatus::Ok) << result.message;
  auto parsed = fsnav::vlm_reply::parse_reply(result.text);
  EXPECT_TRUE(parsed) << result.text;
  return parsed ? *parsed : nlohmann::json();
}

}  // namespace

TEST(SimBackend, TextRoundCommitsWhenDescriptionsDifferInGoalRelevantContent) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  SimBackend sim(perfect(), oracle);
  const auto reply = answer(sim, frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a bedroom with a wardrobe"}}));
  EXPECT_EQ(reply["decision"], "commit");
  EXPECT_EQ(reply["choice"], "B");
}

TEST(SimBackend, TextRoundAsksForViewsWhenDescriptionsDoNotSeparate) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  SimBackend sim(perfect(), oracle);
  // The truth says B, but nothing in the text says so: the model must ask, whatever the truth.
  const auto reply = answer(sim, frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a corridor"}, {"C", 3.0, "x"}}));
  EXPECT_EQ(reply["decision"], "request_images");
  EXPECT_EQ(reply["candidates"], nlohmann::json::array({"A", "B"}));
  EXPECT_EQ(oracle->questions, 0) << "a text round that cannot decide needs no ground truth";
}

TEST(SimBackend, ImageRoundIsAsGoodAsWhatTheViewCovers) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  SimBackend sim(perfect(), oracle);
  auto covering = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a corridor"}});
  add_view(covering, "candidate A", 0.0, 0.0, 0.0);  // looks along +x: covers both points
  EXPECT_EQ(answer(sim, covering)["choice"], "B");

  // A view that looks away covers nothing: the model has only the (uninformative) text, and
  // says it has no preference rather than guessing.
  auto away = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a corridor"}});
  add_view(away, "candidate A", 0.0, 0.0, 3.14159);
  EXPECT_EQ(answer(sim, away)["decision"], "no_preference");
}

// Views that show no way to the goal set no candidate apart, shown or not: a guess would send
// the robot to a frontier nothing speaks for.
TEST(SimBackend, ImageRoundWithNothingTowardTheGoalHasNoPreference) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(false, false);
  oracle->behind[{3.0, 0.0}] = within(false, false);
  SimBackend sim(perfect(), oracle);
  auto request = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a corridor"}, {"C", 3.0, "a hallway"}});
  add_view(request, "candidate A", 0.0, 0.0, 0.0);
  add_view(request, "candidate B", 0.0, 0.0, 0.0);
  const auto reply = answer(sim, request);
  EXPECT_EQ(reply["decision"], "no_preference");
  EXPECT_FALSE(reply.contains("choice"));
  EXPECT_FALSE(fsnav::vlm_reply::check_task_reply(TASK_FRONTIER_CHOICE, reply)) << "a reply the proxy accepts";

  oracle->behind[{3.0, 0.0}] = within(false, true);  // C's region holds the goal, and the view shows it
  EXPECT_EQ(answer(sim, request)["choice"], "C");
}

// The evidence is what the image shows: a candidate behind a wall gets no credit from a view
// whose field of view and range hold it.
TEST(SimBackend, AViewWithAWallBetweenGetsNoImageCredit) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, true);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  SimBackend sim(perfect(), oracle);
  auto request = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a corridor"}});
  add_view(request, "candidate A", 0.0, 0.0, 0.0);  // both points inside the field of view and range
  EXPECT_EQ(answer(sim, request)["choice"], "B");
  EXPECT_EQ(oracle->sight_questions, 1) << "one line-of-sight question per image, for all its candidates";

  oracle->hidden.insert({2.0, 0.0});  // a wall between the camera and B
  EXPECT_EQ(answer(sim, request)["choice"], "A") << "B is not in the image: its truth must not decide";
}

TEST(SimBackend, AccuracyFallsWithImagesInOneCall) {
  SimSettings s = perfect();
  s.image_accuracy = 0.9;
  s.dilution_per_image = 0.05;
  s.min_accuracy = 0.5;
  SimBackend sim(s, std::make_shared<FakeOracle>());
  EXPECT_DOUBLE_EQ(sim.image_call_accuracy(1), 0.9);
  EXPECT_DOUBLE_EQ(sim.image_call_accuracy(3), 0.8);
  EXPECT_DOUBLE_EQ(sim.image_call_accuracy(20), 0.5);
}

TEST(SimBackend, VerifyEscapeRescanAndFloorAnswerFromTheOracle) {
  auto oracle = std::make_shared<FakeOracle>();
  SimBackend sim(perfect(), oracle);
  CompleteRequest verify = frontier_request({{"det", 1.0, ""}});
  verify.set_task(TASK_VERIFY);
  add_view(verify, "crop", 0.0, 0.0, 0.0);
  EXPECT_EQ(answer(sim, verify)["is_target"], true);
  oracle->is_goal = false;
  EXPECT_EQ(answer(sim, verify)["is_target"], false);

  CompleteRequest escape = frontier_request({});
  escape.set_task(TASK_ESCAPE_HEADING);
  add_view(escape, "front", 0.0, 0.0, 0.0);
  EXPECT_EQ(answer(sim, escape)["heading_deg"], 30);  // the clearest direction the image shows
  escape.mutable_context()->add_tried_headings_rad(0.5235988);
  // Nothing open left in view: a direction the image cannot show, not the ground truth's best.
  const auto blind = answer(sim, escape)["heading_deg"];
  EXPECT_TRUE(blind == 90 || blind == 180) << blind;

  CompleteRequest rescan = frontier_request({});
  rescan.set_task(TASK_RESCAN);
  add_view(rescan, "view 1", 0.0, 0.0, 0.0);
  add_view(rescan, "view 2", 5.0, 0.0, 0.0);
  oracle->passage[{5.0, 0.0}] = true;
  auto found = answer(sim, rescan);
  EXPECT_EQ(found["found"], true);
  EXPECT_EQ(found["view"], 2);

  CompleteRequest floor = frontier_request({{"S1", 0.0, "kitchen"}, {"S2", 0.0, "two bedrooms"}});
  floor.set_task(TASK_FLOOR_CHANGE);
  floor.mutable_context()->mutable_candidates(1)->set_floor(1);
  auto change = answer(sim, floor);
  EXPECT_EQ(change["move"], "up");
  EXPECT_EQ(change["stair"], "S2");
}

// The floor choice weighs every option's summary, the current floor's included: on the goal's
// floor a floor below searched without a sign of the goal keeps the robot here, and a floor
// below whose summary names goal-relevant content misleads it.
TEST(SimBackend, FloorChoiceReadsTheSummariesOfEveryOption) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->goal_floors = {1};
  SimBackend sim(perfect(), oracle);
  const auto on_floor_one = [](const std::string& here, const std::string& below) {
    CompleteRequest floor = frontier_request({{"S1", 0.0, "go down to floor 0: " + below}});
    floor.set_task(TASK_FLOOR_CHANGE);
    floor.mutable_context()->set_floor(1);
    floor.mutable_context()->mutable_candidates(0)->set_floor(0);
    floor.mutable_context()->set_floor_description("floor 1: " + here);
    return floor;
  };
  const std::string part = "40 m² explored, 6 frontiers left, explored fraction part; rooms seen: hallway;";
  const std::string searched = "120 m² explored, 0 frontiers left, explored fraction most; rooms seen: kitchen;";
  EXPECT_EQ(answer(sim, on_floor_one(part, searched))["move"], "stay");
  const auto misled = answer(sim, on_floor_one(part, "explored fraction part; rooms seen: bedroom;"));
  EXPECT_EQ(misled["move"], "down");
  EXPECT_EQ(misled["stair"], "S1");

  // Off the goal's floor, a searched floor here and an unvisited floor above: up.
  CompleteRequest below = frontier_request({{"S1", 0.0, "go up to floor 1: not visited yet, explored fraction none;"}});
  below.set_task(TASK_FLOOR_CHANGE);
  below.mutable_context()->set_floor(0);
  below.mutable_context()->mutable_candidates(0)->set_floor(1);
  below.mutable_context()->set_floor_description("floor 0: " + searched);
  const auto up = answer(sim, below);
  EXPECT_EQ(up["move"], "up");
  EXPECT_EQ(up["stair"], "S1");
}

TEST(SimBackend, FaultsAndOracleFailures) {
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  const auto request = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a bedroom"}});
  const CallContext ctx{std::chrono::steady_clock::now() + std::chrono::seconds(5), {}};

  SimSettings errors = perfect();
  errors.error_rate = 1.0;
  EXPECT_EQ(SimBackend(errors, oracle).complete(request, ctx).status, BackendStatus::Error);

  SimSettings hangs = perfect();
  hangs.timeout_rate = 1.0;
  hangs.timeout_s = 60.0;
  const auto hung = SimBackend(hangs, oracle).complete(request, ctx);
  EXPECT_EQ(hung.status, BackendStatus::Timeout);
  EXPECT_DOUBLE_EQ(hung.latency_s, 60.0);

  SimSettings garbled = perfect();
  garbled.malformed_rate = 1.0;
  const auto bad = SimBackend(garbled, oracle).complete(request, ctx);
  EXPECT_EQ(bad.status, BackendStatus::Ok);
  EXPECT_FALSE(fsnav::vlm_reply::parse_reply(bad.text));

  SimSettings fenced = perfect();
  fenced.fence_rate = 1.0;
  const auto wrapped = SimBackend(fenced, oracle).complete(request, ctx);
  EXPECT_EQ(wrapped.text.rfind("```json", 0), 0u);
  EXPECT_TRUE(fsnav::vlm_reply::parse_reply(wrapped.text));

  oracle->fail = true;
  const auto lost = SimBackend(perfect(), oracle).complete(request, ctx);
  EXPECT_EQ(lost.status, BackendStatus::Error);
  EXPECT_NE(lost.message.find("oracle"), std::string::npos);
}

TEST(SimBackend, LatencyIsModelledAndGrowsWithImages) {
  SimSettings s = perfect();
  s.jitter_s = 0.0;
  auto oracle = std::make_shared<FakeOracle>();
  SimBackend sim(s, oracle);
  CompleteRequest verify = frontier_request({{"det", 1.0, ""}});
  verify.set_task(TASK_VERIFY);
  const CallContext ctx{std::chrono::steady_clock::now() + std::chrono::seconds(5), {}};
  add_view(verify, "crop", 0.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(sim.complete(verify, ctx).latency_s, s.text_call_s + s.per_image_s);
  add_view(verify, "crop 2", 0.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(sim.complete(verify, ctx).latency_s, s.text_call_s + 2 * s.per_image_s);
}

TEST(SimBackend, SameRequestSameAnswer) {
  SimSettings s = perfect();
  s.text_accuracy = 0.5;
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  SimBackend sim(s, oracle);
  const auto request = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a bedroom"}});
  const auto first = answer(sim, request);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(answer(sim, request), first);
}

// The run id names an evaluation run, not the question: the same episode evaluated twice (or
// in another shard) must get the same answers, latency and faults included.
// A backend whose answers are coin flips with jittered latency, so a seed change shows, over
// frontiers A at x 1 (no goal behind) and B at x 2 (the goal within 3 m).
SimBackend coin_flip_backend() {
  SimSettings s = perfect();
  s.text_accuracy = 0.5;
  s.image_accuracy = 0.5;
  s.jitter_s = 0.5;
  auto oracle = std::make_shared<FakeOracle>();
  oracle->behind[{1.0, 0.0}] = within(false, false);
  oracle->behind[{2.0, 0.0}] = within(true, true);
  return SimBackend(s, oracle);
}

TEST(SimBackend, SameQuestionInAnotherRunSameAnswer) {
  SimBackend sim = coin_flip_backend();
  const CallContext ctx{std::chrono::steady_clock::now() + std::chrono::seconds(5), {}};
  for (int step = 0; step < 10; ++step) {
    auto request = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a bedroom"}});
    request.mutable_context()->set_step(step);
    request.set_run_id("eval-1a2703f6d6e-32136-s0");
    const BackendResult first = sim.complete(request, ctx);
    request.set_run_id("eval-1a2703f6c78-32143-s1");
    const BackendResult second = sim.complete(request, ctx);
    EXPECT_EQ(second.text, first.text) << "step " << step;
    EXPECT_EQ(second.latency_s, first.latency_s) << "step " << step;
  }
}

// The sim model reads a view's pose, not its pixels: the same views compressed another way
// (another DCT, another thumbnail scaler, another libjpeg-turbo) get the same answer, latency
// and faults included. Another pose is another question.
TEST(SimBackend, SameViewsOtherwiseCompressedSameAnswer) {
  SimBackend sim = coin_flip_backend();
  const CallContext ctx{std::chrono::steady_clock::now() + std::chrono::seconds(5), {}};
  int other_pose_differs = 0;
  for (int step = 0; step < 20; ++step) {
    auto request = frontier_request({{"A", 1.0, "a hallway"}, {"B", 2.0, "a hallway"}});
    request.mutable_context()->set_step(step);
    add_view(request, "candidate A", 0.0, 0.0, 0.0);
    add_view(request, "candidate B", 0.0, 0.0, 0.0);
    const BackendResult first = sim.complete(request, ctx);
    request.mutable_parts(1)->mutable_image()->set_jpeg(std::string("\xff\xd8\x01\x02\xff\xd9", 6));
    const BackendResult recompressed = sim.complete(request, ctx);
    EXPECT_EQ(recompressed.text, first.text) << "step " << step;
    EXPECT_EQ(recompressed.latency_s, first.latency_s) << "step " << step;
    request.mutable_parts(1)->mutable_image()->set_yaw(0.1);
    other_pose_differs += sim.complete(request, ctx).latency_s != first.latency_s;
  }
  EXPECT_GT(other_pose_differs, 10) << "a view's pose is part of the question";
}

TEST(SimBackend, ReadsEveryParameterFromConfig) {
  const auto config = fsnav::Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/vlm_sim.yaml");
  const SimSettings s = SimSettings::from_config(config);
  EXPECT_GT(s.text_call_s, 0.0);
  EXPECT_FALSE(s.affinity.at("bed").empty());
  const auto typo = fsnav::Config::parse("seed: 1\nlatncy: {}\n", "bad_sim.yaml");
  try {
    SimSettings::from_config(typo);
    FAIL() << "a typo must stop the process";
  } catch (const fsnav::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("latncy"), std::string::npos) << e.what();
  }
}
