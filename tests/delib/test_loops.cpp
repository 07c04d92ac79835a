// Each loop on a scripted scenario with fake ports: what it asks, what it commands, and
// that every failure ends in COMMAND_NONE with its cause.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fsnav/deliberator/deliberator.hpp"
#include "slow_fakes.hpp"

using namespace fsnav;
using namespace fsnav::deliberator;
using fsnav::testing::FakeMemory;
using fsnav::testing::json_reply;
using fsnav::testing::prose_reply;
using fsnav::testing::refusal;
using fsnav::testing::ScriptedModel;

namespace {

using MemoryReply = dds::Sample<fsnav_msg_MemoryReply>;

MemoryReply memory_reply(fsnav_msg_ReplyStatus status) {
  MemoryReply r;
  r->status = status;
  return r;
}

void set_jpeg(MemoryReply& r, uint8_t tag) {
  const std::vector<uint8_t> jpeg{0xff, 0xd8, tag, 0xff, 0xd9};
  dds::assign_sequence(r->jpeg, jpeg);
}

fsnav_msg_KeyframeRef keyframe(uint32_t id, double x, double y, double yaw, const char* room) {
  fsnav_msg_KeyframeRef k{};
  k.keyframe_id = id;
  k.pose = {x, y, 0.0, yaw};
  k.step = static_cast<int32_t>(id * 10);
  dds::assign(k.room_type, room);
  return k;
}

fsnav_msg_FrontierInfo frontier(uint32_t id, double x, double y, float distance, uint32_t discovery) {
  return fsnav_msg_FrontierInfo{id, x, y, 0.5f, distance, discovery};
}

// A house where frontier A (x=8) lies by a kitchen and frontier B (y=7) by a bedroom.
MemoryReply house_memory(const fsnav_msg_MemoryQuery& q) {
  if (q.kind == fsnav_msg_MEMORY_RETRIEVE) {
    MemoryReply r = memory_reply(fsnav_msg_STATUS_OK);
    const bool kitchen = q.x > 5;
    dds::assign(r->room_estimate, kitchen ? "kitchen" : "bedroom");
    r->room_confidence = 0.8f;
    r->coverage = 0.5f;
    fsnav_msg_InstanceSummary instance{};
    dds::assign(instance.category, kitchen ? "oven" : "chest_of_drawers");
    instance.count = 2;
    dds::assign_sequence(r->instances, &instance, 1);
    const fsnav_msg_KeyframeRef k = keyframe(kitchen ? 11 : 12, 1, 1, kitchen ? 0.0 : 1.57, "");
    dds::assign_sequence(r->keyframes, &k, 1);
    return r;
  }
  if (q.kind == fsnav_msg_MEMORY_RECALL_VIEW) {
    MemoryReply r = memory_reply(fsnav_msg_STATUS_OK);
    set_jpeg(r, static_cast<uint8_t>(q.keyframe_id));
    const fsnav_msg_KeyframeRef k = keyframe(q.keyframe_id, 1, 1, 0.3, "");
    dds::assign_sequence(r->keyframes, &k, 1);
    return r;
  }
  if (q.kind == fsnav_msg_MEMORY_MONTAGE) {
    MemoryReply r = memory_reply(fsnav_msg_STATUS_OK);
    set_jpeg(r, 99);
    const std::vector<fsnav_msg_KeyframeRef> tiles{keyframe(3, 0, 0, 0, "hallway"), keyframe(5, 4, 2, 1.0, "kitchen"),
                                                   keyframe(8, -2, 3, 3.1, "")};
    dds::assign_sequence(r->keyframes, tiles);
    return r;
  }
  if (q.kind == fsnav_msg_MEMORY_FLOOR_SUMMARY) {
    MemoryReply r = memory_reply(fsnav_msg_STATUS_OK);
    dds::resize_sequence(r->floors, 2);
    r->floors._buffer[0].floor = 0;
    r->floors._buffer[1].floor = 1;
    const fsnav_msg_Category rooms[1] = {"bedroom"};
    dds::assign_sequence(r->floors._buffer[1].rooms_seen, rooms, 1);
    return r;
  }
  return memory_reply(fsnav_msg_STATUS_INVALID);
}

class Loops : public ::testing::Test {
 protected:
  Loops() : registry_(std::filesystem::path(FSNAV_SOURCE_DIR) / "skills") {
    registry_.load();
    graph_ = KnowledgeGraph::load(Config::parse("source: test\naffinity: {bed: {bedroom: 0.95, kitchen: 0.0}}", "kg"));
    memory_.answer = [](const fsnav_msg_MemoryQuery& q) -> std::optional<MemoryReply> { return house_memory(q); };
  }

  Deliberator& deliberator(EpisodeSettings e = {}) {
    e.episode_id = "ep-1";
    e.run_key = "run/full/ep-1";
    e.goal = "bed";
    deliberator_.emplace(settings_, registry_, graph_, model_, memory_);
    deliberator_->start_episode(e);
    return *deliberator_;
  }

  static dds::Sample<fsnav_msg_Trigger> trigger(fsnav_msg_TriggerKind kind, long step) {
    dds::Sample<fsnav_msg_Trigger> t;
    dds::assign(t->episode_id, "ep-1");
    t->kind = kind;
    t->step = static_cast<int32_t>(step);
    t->pose = {0, 0, 0, 0};
    t->keyframe_id = 42;
    const std::vector<fsnav_msg_FrontierInfo> frontiers{frontier(2, 0, 7, 7.0f, 12), frontier(1, 8, 0, 8.0f, 11)};
    dds::assign_sequence(t->frontiers, frontiers);
    return t;
  }

  // A floor stall on floor 0, as the base lists the floors: this one visited, floor 1 only
  // seen from a stair, and whether the base's floor rule would go there now (`floor_1_open`).
  static dds::Sample<fsnav_msg_Trigger> floor_stall(long step, bool floor_1_open = true) {
    auto t = trigger(fsnav_msg_TRIGGER_FLOOR_STALL, step);
    const std::vector<fsnav_msg_FloorInfo> floors{{0, 40.0f, 2, false, false}, {1, 0.0f, 0, false, floor_1_open}};
    dds::assign_sequence(t->floors, floors);
    return t;
  }

  static int images(const vlm::CompleteRequest& r) {
    int n = 0;
    for (const auto& p : r.parts()) n += p.has_image() ? 1 : 0;
    return n;
  }

  static std::string text(const vlm::CompleteRequest& r) {
    std::string out;
    for (const auto& p : r.parts()) out += p.has_text() ? p.text() : "";
    return out;
  }

  DeliberatorSettings settings_;
  SkillRegistry registry_;
  KnowledgeGraph graph_;
  ScriptedModel model_;
  FakeMemory memory_;
  std::optional<Deliberator> deliberator_;
};

// ------------------------------------------------------------------ distant frontier

// The paper's loop: a commitment from the text round is followed as it is.
TEST_F(Loops, TextOnlyCommitBecomesAPersistentTarget) {
  settings_.frontier.text_commit_needs_view = false;
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"A","reason":"a bedroom"})"));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_NONE);
  // Candidates are the nearest first: A is the bedroom frontier at 7 m.
  EXPECT_DOUBLE_EQ(d.target_x, 0);
  EXPECT_DOUBLE_EQ(d.target_y, 7);
  EXPECT_EQ(d.validity_steps, 80);
  EXPECT_EQ(d.tally.calls, 1u);
  EXPECT_EQ(d.tally.image_calls, 0u);
  EXPECT_DOUBLE_EQ(d.tally.think_s, 2.0);

  ASSERT_EQ(model_.requests.size(), 1u);
  const auto& r = model_.requests[0];
  EXPECT_EQ(images(r), 0);
  EXPECT_EQ(r.task(), vlm::TASK_FRONTIER_CHOICE);
  EXPECT_EQ(r.purpose(), vlm::PURPOSE_DELIBERATION);
  EXPECT_EQ(r.run_id(), "run/full/ep-1");
  EXPECT_EQ(r.context().goal_category(), "bed");
  ASSERT_EQ(r.context().candidates_size(), 2);
  EXPECT_EQ(r.context().candidates(0).label(), "A");
  EXPECT_NE(r.context().candidates(0).description().find("likely bedroom"), std::string::npos);
  EXPECT_NE(r.context().candidates(1).description().find("oven"), std::string::npos);
  EXPECT_NE(text(r).find("bedroom 0.95"), std::string::npos) << text(r);  // the goal's room affinities
  EXPECT_EQ(text(r).find("{{"), std::string::npos) << text(r);
}

// By default a text commitment is looked at first: the chosen candidate's view and the next
// candidate's go into an image round, and only a commitment there sends the robot.
TEST_F(Loops, ATextCommitmentIsLookedAtBeforeItIsFollowed) {
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"B","reason":"a kitchen"})"));
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"B","reason":"the oven is in view"})", 3.1));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_DOUBLE_EQ(d.target_x, 8);
  EXPECT_EQ(d.tally.calls, 2u);
  EXPECT_EQ(d.tally.image_calls, 1u);
  ASSERT_EQ(model_.requests.size(), 2u);
  const auto& look = model_.requests[1];
  ASSERT_EQ(images(look), 2);
  EXPECT_EQ(look.parts(0).image().label(), "candidate B");  // the chosen one first
  EXPECT_EQ(look.parts(1).image().label(), "candidate A");
  EXPECT_NE(text(look).find("B, A, each labelled"), std::string::npos) << text(look);

  // The views do not bear the text out: the base keeps its frontier.
  model_.requests.clear();
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"B"})"));
  model_.replies.push_back(json_reply(R"({"decision":"no_preference","reason":"a wall"})"));
  const Decision declined = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(declined.kind, fsnav_msg_COMMAND_NONE);
  EXPECT_EQ(declined.fallback, fsnav_msg_FALLBACK_DECLINED);
  EXPECT_EQ(declined.tally.image_calls, 1u);
}

// Nothing to look at (no keyframe retrieved for the chosen candidate): the text decides.
TEST_F(Loops, ATextCommitmentWithoutAViewIsFollowed) {
  memory_.answer = [](const fsnav_msg_MemoryQuery& q) -> std::optional<MemoryReply> {
    MemoryReply r = house_memory(q);
    if (q.kind == fsnav_msg_MEMORY_RETRIEVE) dds::resize_sequence(r->keyframes, 0);
    return r;
  };
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"A","reason":"a bedroom"})"));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_DOUBLE_EQ(d.target_y, 7);
  EXPECT_EQ(d.tally.calls, 1u);
  EXPECT_EQ(model_.requests.size(), 1u);

  // A view retrieved but not recalled: nothing could be looked at either.
  memory_.answer = [](const fsnav_msg_MemoryQuery& q) -> std::optional<MemoryReply> {
    if (q.kind == fsnav_msg_MEMORY_RECALL_VIEW) return memory_reply(fsnav_msg_STATUS_INVALID);
    return house_memory(q);
  };
  model_.requests.clear();
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"A","reason":"a bedroom"})"));
  const Decision unrecalled = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(unrecalled.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET) << unrecalled.rationale;
  EXPECT_DOUBLE_EQ(unrecalled.target_y, 7);
  EXPECT_EQ(model_.requests.size(), 1u);
}

TEST_F(Loops, RequestImagesRoundSendsTheRecalledKeyframes) {
  model_.replies.push_back(json_reply(R"({"decision":"request_images","candidates":["B","Z"]})"));
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"B"})", 3.1));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_DOUBLE_EQ(d.target_x, 8);
  EXPECT_EQ(d.tally.calls, 2u);
  EXPECT_EQ(d.tally.image_calls, 1u);
  EXPECT_DOUBLE_EQ(d.tally.think_s, 5.1);
  ASSERT_EQ(model_.requests.size(), 2u);
  const auto& second = model_.requests[1];
  ASSERT_EQ(images(second), 1);  // "Z" is not a candidate: only B's view
  EXPECT_EQ(second.parts(0).image().label(), "candidate B");
  EXPECT_EQ(second.parts(0).image().jpeg()[2], 11);  // B's best keyframe
  EXPECT_NE(text(second).find("B, each labelled"), std::string::npos) << text(second);
}

// A model that sees nothing favouring any candidate leaves the frontier to the base: declined,
// no persistent target, at whichever round it says so.
TEST_F(Loops, NoPreferenceLeavesTheFrontierToTheBase) {
  model_.replies.push_back(json_reply(R"({"decision":"request_images","candidates":["A","B"]})"));
  model_.replies.push_back(json_reply(R"({"decision":"no_preference","reason":"both views show plain walls"})"));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_NONE);
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_DECLINED);
  EXPECT_NE(d.rationale.find("no preference: both views show plain walls"), std::string::npos) << d.rationale;
  EXPECT_EQ(d.tally.calls, 2u);
  EXPECT_EQ(d.tally.image_calls, 1u);

  model_.replies.push_back(json_reply(R"({"decision":"no_preference"})"));
  EXPECT_EQ(deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30)).fallback, fsnav_msg_FALLBACK_DECLINED)
      << "in the text round too";
}

TEST_F(Loops, BudgetRefusalMidLoopFallsBackToTheBase) {
  model_.replies.push_back(json_reply(R"({"decision":"request_images","candidates":["A","B"]})"));
  model_.replies.push_back(refusal(vlm::REFUSAL_IMAGE_BUDGET));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_NONE);
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_BUDGET);
  EXPECT_EQ(d.tally.calls, 1u);  // the refused call was not admitted
  EXPECT_EQ(images(model_.requests[1]), 2);
}

TEST_F(Loops, UnparsableReplyFallsBackToTheBase) {
  model_.replies.push_back(prose_reply("I think the second corridor looks promising."));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_NONE);
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_UNPARSABLE);
  EXPECT_EQ(d.tally.calls, 1u);
}

TEST_F(Loops, ReplyOutsideTheSchemaIsUnparsable) {
  model_.replies.push_back(json_reply(R"({"decision":"maybe"})"));
  EXPECT_EQ(deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30)).fallback,
            fsnav_msg_FALLBACK_UNPARSABLE);
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"Q"})"));
  EXPECT_EQ(deliberator_->handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 60)).fallback,
            fsnav_msg_FALLBACK_UNPARSABLE);
}

TEST_F(Loops, OutagesAndTimeoutsHaveTheirCauses) {
  model_.replies.push_back(refusal(vlm::REFUSAL_BACKEND_ERROR));
  EXPECT_EQ(deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30)).fallback, fsnav_msg_FALLBACK_OUTAGE);
  model_.replies.push_back(refusal(vlm::REFUSAL_TIMEOUT, 60));
  const Decision d = deliberator_->handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 50));
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_TIMEOUT);
  EXPECT_EQ(d.tally.calls, 1u);  // admitted, then timed out: it counts
  model_.replies.push_back(refusal(vlm::REFUSAL_BREAKER_OPEN));
  EXPECT_EQ(deliberator_->handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 70)).fallback, fsnav_msg_FALLBACK_BREAKER);
  EXPECT_EQ(deliberator_->fallbacks(fsnav_msg_FALLBACK_OUTAGE), 1u);
}

TEST_F(Loops, ReTriggerWithinFifteenStepsCostsNoCall) {
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"A"})"));
  deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  const size_t asked = model_.requests.size();
  const Decision d = deliberator_->handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 44));
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_BUDGET);
  EXPECT_EQ(model_.requests.size(), asked);
}

TEST_F(Loops, MemoryAbsentFallsBackWithEmptyMemory) {
  memory_.answer = nullptr;
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.fallback, fsnav_msg_FALLBACK_EMPTY_MEMORY);
  EXPECT_TRUE(model_.requests.empty());
}

TEST_F(Loops, SemanticGridOffGivesDescriptionsWithoutRooms) {
  memory_.answer = [](const fsnav_msg_MemoryQuery&) -> std::optional<MemoryReply> {
    return memory_reply(fsnav_msg_STATUS_DISABLED);
  };
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"B"})"));
  EpisodeSettings e;
  e.semantic_grid = false;
  EXPECT_EQ(deliberator(e).handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30)).kind,
            fsnav_msg_COMMAND_PERSISTENT_TARGET);
  const std::string description = model_.requests[0].context().candidates(0).description();
  EXPECT_NE(description.find("no semantic memory"), std::string::npos);
  EXPECT_EQ(description.find("bedroom"), std::string::npos);
}

TEST_F(Loops, OneShotSendsEveryCandidatesViewInOneCall) {
  model_.replies.push_back(json_reply(R"({"decision":"commit","choice":"B"})"));
  EpisodeSettings e;
  e.evidence = fsnav_msg_EVIDENCE_ONE_SHOT;
  const Decision d = deliberator(e).handle(*trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 30));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_EQ(d.tally.calls, 1u);
  EXPECT_EQ(d.tally.image_calls, 1u);
  EXPECT_EQ(images(model_.requests[0]), 2);
}

// ------------------------------------------------------------------ rescan

TEST_F(Loops, RescanThatYieldsAGoalTargetsTheKeyframePose) {
  model_.replies.push_back(json_reply(R"({"found":true,"view":2,"reason":"an open door"})"));
  const Decision d = deliberator().handle(*trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, 100));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_DOUBLE_EQ(d.target_x, 4);
  EXPECT_DOUBLE_EQ(d.target_y, 2);
  EXPECT_EQ(d.validity_steps, 100);
  EXPECT_EQ(d.tally.image_calls, 1u);
  const auto& r = model_.requests[0];
  EXPECT_EQ(r.task(), vlm::TASK_RESCAN);
  EXPECT_EQ(images(r), 1);  // one montage image
  ASSERT_EQ(r.context().candidates_size(), 3);
  EXPECT_EQ(r.context().candidates(1).label(), "view 2");
  EXPECT_DOUBLE_EQ(r.context().candidates(1).yaw(), 1.0);
  EXPECT_NE(text(r).find("view 2: seen at step 50, in a room that looked like a kitchen"), std::string::npos) << text(r);
}

TEST_F(Loops, RescanIsCappedPerFloorAndDeclinesCleanly) {
  model_.replies.push_back(json_reply(R"({"found":false,"reason":"walls only"})"));
  model_.replies.push_back(json_reply(R"({"found":true,"view":7})"));
  EXPECT_EQ(deliberator().handle(*trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, 100)).fallback,
            fsnav_msg_FALLBACK_DECLINED);
  EXPECT_EQ(deliberator_->handle(*trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, 120)).fallback,
            fsnav_msg_FALLBACK_UNPARSABLE);  // view 7 of a 3-tile montage
  EXPECT_EQ(deliberator_->handle(*trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, 140)).fallback,
            fsnav_msg_FALLBACK_BUDGET);
  EXPECT_EQ(model_.requests.size(), 2u);
}

TEST_F(Loops, RescanOffInTheAblationMakesNoCall) {
  EpisodeSettings e;
  e.rescan = false;
  EXPECT_EQ(deliberator(e).handle(*trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, 100)).kind, fsnav_msg_COMMAND_NONE);
  EXPECT_TRUE(model_.requests.empty());
}

// ------------------------------------------------------------------ recovery

TEST_F(Loops, RecoveryEscapesThenRetriesWithNegativesThenDisablesTheRegion) {
  auto& d = deliberator();
  model_.replies.push_back(json_reply(R"({"heading_deg":90,"reason":"open to the left"})"));
  const Decision first = d.handle(*trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 20));
  EXPECT_EQ(first.kind, fsnav_msg_COMMAND_ESCAPE_MACRO);
  EXPECT_NEAR(first.heading_rad, std::numbers::pi / 2, 1e-6);
  const std::vector<fsnav_msg_ActionKind> macro{fsnav_msg_ACTION_TURN_LEFT, fsnav_msg_ACTION_TURN_LEFT,
                                                fsnav_msg_ACTION_TURN_LEFT, fsnav_msg_ACTION_MOVE_FORWARD,
                                                fsnav_msg_ACTION_MOVE_FORWARD, fsnav_msg_ACTION_MOVE_FORWARD,
                                                fsnav_msg_ACTION_MOVE_FORWARD};
  EXPECT_EQ(first.macro, macro);
  EXPECT_EQ(images(model_.requests[0]), 1);  // the current view
  EXPECT_EQ(model_.requests[0].parts(0).image().jpeg()[2], 42);

  // Still stuck 20 steps later at the same place: round 2 lists the tried heading.
  model_.replies.push_back(json_reply(R"({"heading_deg":-60})"));
  const Decision second = d.handle(*trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 40));
  EXPECT_EQ(second.kind, fsnav_msg_COMMAND_ESCAPE_MACRO);
  ASSERT_EQ(model_.requests[1].context().tried_headings_rad_size(), 1);
  EXPECT_NEAR(model_.requests[1].context().tried_headings_rad(0), std::numbers::pi / 2, 1e-6);
  EXPECT_NE(text(model_.requests[1]).find("90°"), std::string::npos);
  EXPECT_NE(text(model_.requests[1]).find("round 2 of 3"), std::string::npos);

  model_.replies.push_back(json_reply(R"({"heading_deg":180})"));
  EXPECT_EQ(d.handle(*trigger(fsnav_msg_TRIGGER_NO_DISPLACEMENT, 60)).kind, fsnav_msg_COMMAND_ESCAPE_MACRO);
  EXPECT_EQ(model_.requests[2].context().tried_headings_rad_size(), 2);

  const Decision exhausted = d.handle(*trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 80));
  EXPECT_EQ(exhausted.kind, fsnav_msg_COMMAND_DISABLE_REGION);
  EXPECT_FLOAT_EQ(exhausted.region_radius_m, 1.0f);
  EXPECT_EQ(exhausted.tally.calls, 0u);
  EXPECT_EQ(model_.requests.size(), 3u);
}

TEST_F(Loops, RecoveryStartsAFreshStallElsewhere) {
  auto& d = deliberator();
  model_.replies.push_back(json_reply(R"({"heading_deg":30})"));
  model_.replies.push_back(json_reply(R"({"heading_deg":30})"));
  d.handle(*trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 20));
  auto moved = trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 40);
  moved->pose.x = 3.0;
  d.handle(*moved);
  EXPECT_EQ(model_.requests[1].context().tried_headings_rad_size(), 0);
}

TEST_F(Loops, RecoveryWithoutTheCurrentViewFallsBack) {
  memory_.answer = [](const fsnav_msg_MemoryQuery&) -> std::optional<MemoryReply> {
    return memory_reply(fsnav_msg_STATUS_EMPTY);
  };
  EXPECT_EQ(deliberator().handle(*trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 20)).fallback,
            fsnav_msg_FALLBACK_EMPTY_MEMORY);
  EXPECT_TRUE(model_.requests.empty());
}

// ------------------------------------------------------------------ floor change

TEST_F(Loops, FloorChangeIsOneTextCallOnTheFloorPurpose) {
  model_.replies.push_back(json_reply(R"({"move":"up","stair":"S1","reason":"bedrooms upstairs"})"));
  const Decision d = deliberator().handle(*floor_stall(200));
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_CHANGE_FLOOR);
  EXPECT_EQ(d.target_floor, 1);
  const auto& r = model_.requests[0];
  EXPECT_EQ(r.purpose(), vlm::PURPOSE_FLOOR);
  EXPECT_EQ(images(r), 0);
  ASSERT_EQ(r.context().candidates_size(), 1) << "the stairs to the other floors";
  EXPECT_EQ(r.context().candidates(0).label(), "S1");
  EXPECT_NE(r.context().candidates(0).description().find("bedroom"), std::string::npos);
  EXPECT_NE(r.context().candidates(0).description().find("go up"), std::string::npos);
  EXPECT_EQ(r.context().floor_description().rfind("floor 0: ", 0), 0u) << "the current floor's summary, for stay";
  EXPECT_NE(r.context().floor_description().find("rooms seen"), std::string::npos);
}

TEST_F(Loops, FloorChangeToTheSameOrUnknownFloorIsRejected) {
  model_.replies.push_back(json_reply(R"({"move":"up","stair":"S5"})"));
  EXPECT_EQ(deliberator().handle(*floor_stall(200)).fallback, fsnav_msg_FALLBACK_UNPARSABLE);
  model_.replies.push_back(json_reply(R"({"move":"down","stair":"S1"})"));
  EXPECT_EQ(deliberator_->handle(*floor_stall(220)).fallback, fsnav_msg_FALLBACK_UNPARSABLE)
      << "S1 leads up";
  model_.replies.push_back(json_reply(R"({"move":"stay"})"));
  EXPECT_EQ(deliberator_->handle(*floor_stall(240)).fallback, fsnav_msg_FALLBACK_DECLINED);
}

TEST_F(Loops, FloorChangeOffersOnlyTheFloorsTheBaseWouldGoTo) {
  // Floor 1 visited and left while the current floor still shows a cue: the base would not go
  // back, so it is no choice, though the model still reads what it holds.
  auto stalled = floor_stall(200, false);
  stalled->floors._buffer[1].explored_m2 = 30.0f;
  stalled->floors._buffer[1].frontier_count = 4;
  EXPECT_EQ(deliberator().handle(*stalled).fallback, fsnav_msg_FALLBACK_EMPTY_MEMORY);
  EXPECT_TRUE(model_.requests.empty()) << "no call with nothing to choose";

  // With a third floor open (not visited), that one is the only stair offered.
  const std::vector<fsnav_msg_FloorInfo> three{{0, 40.0f, 2, false, false}, {1, 30.0f, 4, false, false}, {2, 0.0f, 0, false, true}};
  dds::assign_sequence(stalled->floors, three);
  stalled->step = 220;
  model_.replies.push_back(json_reply(R"({"move":"up","stair":"S1"})"));
  const Decision d = deliberator_->handle(*stalled);
  EXPECT_EQ(d.kind, fsnav_msg_COMMAND_CHANGE_FLOOR);
  EXPECT_EQ(d.target_floor, 2) << "S1 is the stair toward floor 2, not floor 1";
  ASSERT_EQ(model_.requests.size(), 1u);
  ASSERT_EQ(model_.requests[0].context().candidates_size(), 1);
  EXPECT_EQ(model_.requests[0].context().candidates(0).floor(), 2);
  EXPECT_NE(text(model_.requests[0]).find("not a choice now:\n- floor 1: 30 m² explored"), std::string::npos)
      << text(model_.requests[0]);
}

TEST_F(Loops, DecisionBecomesACommandSample) {
  Decision d;
  d.kind = fsnav_msg_COMMAND_ESCAPE_MACRO;
  d.macro = {fsnav_msg_ACTION_TURN_LEFT, fsnav_msg_ACTION_MOVE_FORWARD};
  d.tally = {2, 1, 4.5};
  d.rationale = "why";
  dds::Sample<fsnav_msg_Command> c;
  to_message(d, "ep-1", 17, *c);
  EXPECT_STREQ(c->episode_id, "ep-1");
  EXPECT_EQ(c->step, 17);
  EXPECT_EQ(c->macro._length, 2u);
  EXPECT_EQ(c->calls, 2u);
  EXPECT_EQ(c->image_calls, 1u);
  EXPECT_DOUBLE_EQ(c->think_s, 4.5);
  EXPECT_STREQ(c->rationale, "why");
}

}  // namespace
