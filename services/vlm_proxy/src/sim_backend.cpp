#include "fsnav/vlm_proxy/sim_backend.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

namespace fsnav::vlm_proxy {

namespace {

// FNV-1a: a seed that depends only on the request, so answers do not depend on the
// order in which concurrent calls arrive.
uint64_t fnv1a(uint64_t hash, std::string_view bytes) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

bool chance(std::mt19937_64& rng, double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }

double uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

size_t pick(std::mt19937_64& rng, size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); }

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

double wrap_pi(double angle) {
  while (angle > std::numbers::pi) angle -= 2 * std::numbers::pi;
  while (angle <= -std::numbers::pi) angle += 2 * std::numbers::pi;
  return angle;
}

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

using Candidate = vlm::TaskContext::Candidate;

// The number at the end of a label ("view 3" → 3), else the position (1-based).
int view_number(const std::string& label, int position) {
  size_t digits = label.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(label[digits - 1]))) --digits;
  if (digits == label.size()) return position;
  return std::stoi(label.substr(digits, 9));
}

// One view a rescan looks at: its number in the reply and where it was taken.
struct RescanView {
  int number;
  int floor;
  double x, y, yaw;
};

// A montage is one image whose tiles' poses travel in TaskContext.candidates ("view N");
// separate images carry their own poses.
std::vector<RescanView> rescan_views(const vlm::CompleteRequest& request) {
  std::vector<RescanView> views;
  for (const auto& tile : request.context().candidates()) {
    const int position = static_cast<int>(views.size()) + 1;
    views.push_back({view_number(tile.label(), position), tile.floor(), tile.x(), tile.y(), tile.yaw()});
  }
  if (!views.empty()) return views;
  for (const auto& part : request.parts()) {
    if (!part.has_image()) continue;
    const auto& image = part.image();
    const int position = static_cast<int>(views.size()) + 1;
    views.push_back({view_number(image.label(), position), image.floor(), image.x(), image.y(), image.yaw()});
  }
  return views;
}

// The escape prompt's "open": no obstacle within about one metre that way.
constexpr double kOpenClearanceM = 1.0;

// The heading of the first image (the view an escape question shows), else `fallback`.
double first_image_yaw(const vlm::CompleteRequest& request, double fallback) {
  for (const auto& part : request.parts())
    if (part.has_image()) return part.image().yaw();
  return fallback;
}

// A model asked about nothing answers in prose: the reply is unparsable, as it would be.
constexpr const char* kNothingToAnswer = "I cannot answer: the request lists nothing to choose from.";

}  // namespace

struct SimBackend::Answer {
  nlohmann::json reply;  // null when the model answers in prose (`prose`)
  std::string prose;
  std::string error;     // the oracle failed: a backend error
};

SimBackend::SimBackend(SimSettings settings, std::shared_ptr<Oracle> oracle)
    : settings_(std::move(settings)), oracle_(std::move(oracle)) {}

double SimBackend::image_call_accuracy(int images) const {
  const double diluted = settings_.image_accuracy - settings_.dilution_per_image * std::max(0, images - 1);
  return std::max(settings_.min_accuracy, diluted);
}

bool SimBackend::goal_relevant(const std::string& goal, const std::string& description) const {
  const std::string text = lower(description);
  std::string spaced = goal;
  std::replace(spaced.begin(), spaced.end(), '_', ' ');
  if (!goal.empty() && (text.find(goal) != std::string::npos || text.find(spaced) != std::string::npos)) return true;
  const auto terms = settings_.affinity.find(goal);
  if (terms == settings_.affinity.end()) return false;
  return std::any_of(terms->second.begin(), terms->second.end(),
                     [&](const std::string& term) { return text.find(term) != std::string::npos; });
}

Expected<nlohmann::json, std::string> SimBackend::ask(OracleQuestion question, const vlm::CompleteRequest& request,
                                                      const CallContext& context) const {
  question.episode_id = request.context().episode_id();
  question.step = request.context().step();
  const double wait_s = std::max(0.0, std::min(settings_.oracle_timeout_s, context.seconds_left()));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(wait_s));
  return oracle_->ask(question, deadline);
}

double SimBackend::half_fov() const { return settings_.view_hfov_deg * std::numbers::pi / 360.0; }

Expected<std::vector<bool>, std::string> SimBackend::candidates_shown(const vlm::CompleteRequest& request,
                                                                      const CallContext& context) const {
  const auto& cands = request.context().candidates();
  std::vector<bool> shown(static_cast<size_t>(cands.size()), false);
  for (const auto& part : request.parts()) {
    if (!part.has_image()) continue;
    const auto& view = part.image();
    // Inside the field of view and range: then the building decides whether a wall is in between.
    OracleQuestion q{fsnav_msg_ORACLE_LINE_OF_SIGHT, "", 0, view.floor(), view.x(), view.y(), view.yaw(), 0.0, 0.0, "", {}};
    std::vector<size_t> asked;
    for (int i = 0; i < cands.size() && asked.size() < kMaxSightTargets; ++i) {
      const Candidate& c = cands[i];
      const double dx = c.x() - view.x(), dy = c.y() - view.y();
      if (shown[static_cast<size_t>(i)] || view.floor() != c.floor() || std::hypot(dx, dy) > settings_.view_range_m ||
          std::abs(wrap_pi(std::atan2(dy, dx) - view.yaw())) > half_fov()) {
        continue;
      }
      asked.push_back(static_cast<size_t>(i));
      q.targets.emplace_back(c.x(), c.y());
    }
    if (asked.empty()) continue;
    auto answer = ask(q, request, context);
    if (!answer) return unexpected(answer.error());
    const auto in_sight = answer->value("in_sight", nlohmann::json::array());
    if (!in_sight.is_array() || in_sight.size() != asked.size()) {
      return unexpected(std::string("oracle answered line of sight for ") + std::to_string(in_sight.size()) + " of " +
                        std::to_string(asked.size()) + " points");
    }
    for (size_t k = 0; k < asked.size(); ++k)
      if (in_sight[k].is_boolean() && in_sight[k].get<bool>()) shown[asked[k]] = true;
  }
  return shown;
}

SimBackend::Answer SimBackend::frontier_choice(const vlm::CompleteRequest& request, std::mt19937_64& rng,
                                               const CallContext& context) const {
  const auto& ctx = request.context();
  const auto& cands = ctx.candidates();
  if (cands.empty()) return {nullptr, kNothingToAnswer, ""};
  auto commit = [](const std::string& label, const std::string& reason) {
    return Answer{{{"decision", "commit"}, {"choice", label}, {"reason", reason}}, "", ""};
  };
  if (cands.size() == 1) return commit(cands[0].label(), "the only candidate");

  // What the oracle says lies behind a candidate: 2 goal within 3 m, 1 within 6 m, else 0.
  auto truth = [&](const Candidate& c) -> Expected<double, std::string> {
    OracleQuestion q{fsnav_msg_ORACLE_BEHIND_FRONTIER, "", 0, c.floor(), c.x(), c.y(), 0.0, ctx.robot_x(), ctx.robot_y(), "", {}};
    auto answer = ask(q, request, context);
    if (!answer) return unexpected(answer.error());
    const auto within = answer->value("goal_within_m", nlohmann::json::object());
    if (within.value("3", false)) return 2.0;
    return within.value("6", false) ? 1.0 : 0.0;
  };

  const int images = image_count(request);
  if (images == 0) {
    std::vector<int> relevant;
    for (int i = 0; i < cands.size(); ++i) {
      if (goal_relevant(ctx.goal_category(), cands[i].description())) relevant.push_back(i);
    }
    // Text separates candidates only when some descriptions are goal-relevant and some are not.
    if (relevant.empty() || relevant.size() == static_cast<size_t>(cands.size())) {
      nlohmann::json named = nlohmann::json::array({cands[0].label(), cands[1].label()});
      return {{{"decision", "request_images"}, {"candidates", named},
               {"reason", "the descriptions do not tell the candidates apart"}}, "", ""};
    }
    int best = relevant.front();
    double best_value = -1.0;
    for (int i : relevant) {
      auto value = truth(cands[i]);
      if (!value) return {nullptr, "", value.error()};
      if (*value > best_value) best = i, best_value = *value;
    }
    if (!chance(rng, settings_.text_accuracy)) {
      int other = static_cast<int>(pick(rng, cands.size() - 1));
      best = other >= best ? other + 1 : other;
    }
    return commit(cands[best].label(), "its description fits a " + ctx.goal_category());
  }

  const double accuracy = image_call_accuracy(images);
  auto shown = candidates_shown(request, context);
  if (!shown) return {nullptr, "", shown.error()};
  int best = 0;
  double best_score = -1.0;
  for (int i = 0; i < cands.size(); ++i) {
    double score = goal_relevant(ctx.goal_category(), cands[i].description()) ? 0.75 : 0.25;
    if ((*shown)[static_cast<size_t>(i)]) {
      auto value = truth(cands[i]);
      if (!value) return {nullptr, "", value.error()};
      score = *value;
      if (!chance(rng, accuracy)) score = std::fmod(score + 1.0 + static_cast<double>(pick(rng, 2)), 3.0);
    }
    if (score > best_score) best = i, best_score = score;
  }
  // Nothing read as leading to the goal: the views and descriptions do not set any candidate
  // apart, and the model says so rather than guessing (the skill's no_preference).
  if (best_score < 1.0) {
    return {{{"decision", "no_preference"}, {"reason", "no view or description favours a candidate"}}, "", ""};
  }
  return commit(cands[best].label(), "the view shows the way to the goal");
}

SimBackend::Answer SimBackend::verify(const vlm::CompleteRequest& request, std::mt19937_64& rng,
                                      const CallContext& context) const {
  const auto& ctx = request.context();
  OracleQuestion q{fsnav_msg_ORACLE_IS_GOAL_INSTANCE, "", 0, ctx.floor(), ctx.robot_x(), ctx.robot_y(), 0.0, 0.0, 0.0,
                   ctx.goal_category(), {}};
  if (!ctx.candidates().empty()) {
    const auto& d = ctx.candidates(0);
    q.floor = d.floor(), q.x = d.x(), q.y = d.y();
  }
  auto answer = ask(q, request, context);
  if (!answer) return {nullptr, "", answer.error()};
  const bool truth = answer->value("is_goal", false);
  const int images = image_count(request);
  const double accuracy = images > 0 ? image_call_accuracy(images) : settings_.verify_text_accuracy;
  const bool correct = chance(rng, accuracy);
  // A right answer tends to come with higher confidence than a wrong one.
  const double confidence = correct ? uniform(rng, 0.7, 0.95) : uniform(rng, 0.5, 0.75);
  return {{{"is_target", correct ? truth : !truth}, {"confidence", std::round(confidence * 100) / 100}}, "", ""};
}

SimBackend::Answer SimBackend::escape_heading(const vlm::CompleteRequest& request, std::mt19937_64& rng,
                                              const CallContext& context) const {
  const auto& ctx = request.context();
  OracleQuestion q{fsnav_msg_ORACLE_FREE_HEADINGS, "", 0, ctx.floor(), ctx.robot_x(), ctx.robot_y(), ctx.robot_yaw(),
                   0.0, 0.0, "", {}};
  auto answer = ask(q, request, context);
  if (!answer) return {nullptr, "", answer.error()};
  const auto headings = answer->value("headings_rad", std::vector<double>{});
  const auto clearance = answer->value("clearance_m", std::vector<double>{});
  if (headings.empty() || headings.size() != clearance.size()) return {nullptr, "", "oracle gave no free headings"};

  // Tried directions (world frame) are negatives: nothing within 20° of one is proposed again.
  std::vector<size_t> allowed;
  for (size_t i = 0; i < headings.size(); ++i) {
    const bool tried = std::any_of(ctx.tried_headings_rad().begin(), ctx.tried_headings_rad().end(),
                                   [&](double t) { return std::abs(wrap_pi(headings[i] - t)) < 20.0 * std::numbers::pi / 180.0; });
    if (!tried) allowed.push_back(i);
  }
  if (allowed.empty()) for (size_t i = 0; i < headings.size(); ++i) allowed.push_back(i);
  // Without images the model cannot see which way is open: any untried direction.
  const int images = image_count(request);
  size_t chosen = allowed[pick(rng, allowed.size())];
  if (images > 0 && chance(rng, image_call_accuracy(images))) {
    // The image shows only the headings inside its field of view: the clearest of those when it
    // is open; when nothing in view is open, a direction it cannot see (the prompt allows that).
    const double view_yaw = first_image_yaw(request, ctx.robot_yaw());
    std::vector<size_t> seen, unseen;
    for (size_t i : allowed) (std::abs(wrap_pi(headings[i] - view_yaw)) <= half_fov() ? seen : unseen).push_back(i);
    const auto clearer = [&](size_t a, size_t b) { return clearance[a] < clearance[b]; };
    if (!seen.empty() && clearance[*std::max_element(seen.begin(), seen.end(), clearer)] >= kOpenClearanceM) {
      chosen = *std::max_element(seen.begin(), seen.end(), clearer);
    } else if (!unseen.empty()) {
      chosen = unseen[pick(rng, unseen.size())];
    }
  }
  const double relative = std::round(degrees(wrap_pi(headings[chosen] - ctx.robot_yaw())));
  return {{{"heading_deg", relative}, {"reason", clearance[chosen] >= kOpenClearanceM ? "open space that way" : "least blocked"}},
          "",
          ""};
}

SimBackend::Answer SimBackend::rescan(const vlm::CompleteRequest& request, std::mt19937_64& rng,
                                      const CallContext& context) const {
  if (image_count(request) == 0) return {{{"found", false}, {"reason", "no views were given"}}, "", ""};
  const std::vector<RescanView> views = rescan_views(request);
  // Every view packed into the call dilutes, tiles of a montage as much as separate images.
  const double p_detect = image_call_accuracy(static_cast<int>(views.size()));
  for (const RescanView& view : views) {
    OracleQuestion q{fsnav_msg_ORACLE_KEYFRAME_PASSAGE, "", 0, view.floor, view.x, view.y, view.yaw, 0.0, 0.0, "", {}};
    auto answer = ask(q, request, context);
    if (!answer) return {nullptr, "", answer.error()};
    if (answer->value("shows_passage", false) && chance(rng, p_detect)) {
      return {{{"found", true}, {"view", view.number},
               {"reason", "a " + answer->value("kind", std::string("passage")) + " leads on"}}, "", ""};
    }
  }
  if (chance(rng, settings_.rescan_false_alarm)) {
    return {{{"found", true}, {"view", views[pick(rng, views.size())].number}, {"reason", "an opening, maybe"}}, "", ""};
  }
  return {{{"found", false}, {"reason", "no overlooked passage"}}, "", ""};
}

// How a floor's summary reads for the goal: it names goal-relevant content (+1), says nothing
// either way (0: not visited, or only part explored), or says the floor was mostly or wholly
// searched without a sign of the goal (-1).
int SimBackend::floor_evidence(const std::string& goal, const std::string& summary) const {
  if (goal_relevant(goal, summary)) return 1;
  const bool searched = summary.find("explored fraction all") != std::string::npos ||
                        summary.find("explored fraction most") != std::string::npos;
  return searched ? -1 : 0;
}

// The floor choice reads the summaries of every option, the current floor ("stay") included.
// The right option (the floor the oracle says holds the goal) is chosen with the text accuracy
// when its summary reads better for the goal than every other option's, by chance when it
// ties with the best, and with the complement when another reads better (the evidence
// misleads). A wrong answer is the best-reading wrong option.
SimBackend::Answer SimBackend::floor_change(const vlm::CompleteRequest& request, std::mt19937_64& rng,
                                            const CallContext& context) const {
  const auto& ctx = request.context();
  OracleQuestion q{fsnav_msg_ORACLE_GOAL_FLOOR, "", 0, ctx.floor(), 0.0, 0.0, 0.0, 0.0, 0.0, ctx.goal_category(), {}};
  auto answer = ask(q, request, context);
  if (!answer) return {nullptr, "", answer.error()};
  const auto goal_floors = answer->value("goal_floors", std::vector<int>{});
  const auto holds_goal = [&](int floor) {
    return std::find(goal_floors.begin(), goal_floors.end(), floor) != goal_floors.end();
  };

  // Option 0 stays; the others are the stairs to the other floors ("S1", ...), each with its floor.
  struct Option {
    const Candidate* stair;  // nullptr: stay
    int evidence;
  };
  std::vector<Option> options{{nullptr, floor_evidence(ctx.goal_category(), ctx.floor_description())}};
  int right = holds_goal(ctx.floor()) ? 0 : -1;
  for (const auto& c : ctx.candidates()) {
    if (c.floor() == ctx.floor()) continue;
    if (right < 0 && holds_goal(c.floor())) right = static_cast<int>(options.size());
    options.push_back({&c, floor_evidence(ctx.goal_category(), c.description())});
  }
  const auto reply = [&](const Option& o) -> Answer {
    if (!o.stair) return {{{"move", "stay"}}, "", ""};
    return {{{"move", o.stair->floor() > ctx.floor() ? "up" : "down"}, {"stair", o.stair->label()}}, "", ""};
  };
  if (right < 0) right = 0;  // the goal on no floor the robot knows of: staying is as right as it gets
  int best_other = -2;
  for (size_t k = 0; k < options.size(); ++k)
    if (static_cast<int>(k) != right) best_other = std::max(best_other, options[k].evidence);
  if (best_other == -2) return reply(options[0]);  // one floor known: nothing to choose
  const int lead = options[static_cast<size_t>(right)].evidence - best_other;
  const double p_right = lead > 0 ? settings_.text_accuracy : lead == 0 ? settings_.min_accuracy : 1.0 - settings_.text_accuracy;
  if (chance(rng, p_right)) return reply(options[static_cast<size_t>(right)]);
  std::vector<size_t> wrong;
  for (size_t k = 0; k < options.size(); ++k)
    if (static_cast<int>(k) != right && options[k].evidence == best_other) wrong.push_back(k);
  return reply(options[wrong[pick(rng, wrong.size())]]);
}

SimBackend::Answer SimBackend::answer(const vlm::CompleteRequest& request, std::mt19937_64& rng,
                                      const CallContext& context) const {
  switch (request.task()) {
    case vlm::TASK_FRONTIER_CHOICE: return frontier_choice(request, rng, context);
    case vlm::TASK_VERIFY: return verify(request, rng, context);
    case vlm::TASK_ESCAPE_HEADING: return escape_heading(request, rng, context);
    case vlm::TASK_RESCAN: return rescan(request, rng, context);
    case vlm::TASK_FLOOR_CHANGE: return floor_change(request, rng, context);
    default: return {nullptr, kNothingToAnswer, ""};
  }
}

BackendResult SimBackend::complete(const vlm::CompleteRequest& request, const CallContext& context) {
  // Seeded by the question without its run id and without its images' bytes. A run id names
  // one evaluation run (its time and pid), and the same episode must get the same answers in
  // every run and shard. The sim model answers what a view shows from the view's pose (the
  // oracle), never from its pixels, so the bytes only made the answers depend on how the
  // camera and the memory happened to compress them: a libjpeg-turbo update, another DCT or a
  // thumbnail made another way gave other answers to the same question.
  vlm::CompleteRequest question = request;
  question.clear_run_id();
  for (vlm::Part& part : *question.mutable_parts()) {
    if (part.has_image()) part.mutable_image()->clear_jpeg();
  }
  std::mt19937_64 rng(fnv1a(1469598103934665603ull ^ settings_.seed, question.SerializeAsString()));
  BackendResult result;
  const int images = image_count(request);
  result.latency_s = std::max(0.1, settings_.text_call_s + settings_.per_image_s * images +
                                       uniform(rng, -settings_.jitter_s, settings_.jitter_s));
  const double fault = uniform(rng, 0.0, 1.0);
  if (fault < settings_.error_rate) {
    result.latency_s *= 0.2;  // servers fail fast
    result.message = "simulated backend error (fault model)";
    return result;
  }
  if (fault < settings_.error_rate + settings_.timeout_rate) {
    result.status = BackendStatus::Timeout;
    result.latency_s = settings_.timeout_s;
    result.message = "simulated timeout (fault model)";
    return result;
  }
  Answer answer = this->answer(request, rng, context);
  if (!answer.error.empty()) {
    result.message = answer.error;
    result.latency_s = 0.0;  // no model time was spent
    // A late call about an episode that already ended says nothing about the backend's health.
    if (answer.error.rfind(kOracleRefused, 0) == 0) result.status = BackendStatus::Rejected;
    return result;
  }
  result.status = BackendStatus::Ok;
  if (answer.reply.is_null()) {
    result.text = answer.prose;
  } else if (chance(rng, settings_.malformed_rate)) {
    const std::string json = answer.reply.dump();
    result.text = "Sure! Here is my answer: " + json.substr(0, json.size() / 2);  // cut off mid-object
  } else if (chance(rng, settings_.fence_rate)) {
    result.text = "```json\n" + answer.reply.dump(2) + "\n```";
  } else {
    result.text = answer.reply.dump();
  }
  if (settings_.sleep_modelled_latency) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                              std::chrono::duration<double>(result.latency_s));
    while (std::chrono::steady_clock::now() < until) {
      if (context.is_cancelled()) return {BackendStatus::Cancelled, "", result.latency_s, "cancelled by the client"};
      if (context.seconds_left() <= 0) return {BackendStatus::Timeout, "", result.latency_s, "deadline passed"};
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return result;
}

}  // namespace fsnav::vlm_proxy
