#include "fsnav/sim_bridge/perception.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <sstream>

#include "fsnav/building/categories.hpp"

namespace fsnav::sim_bridge {

double ComputeParams::frame_ms() const {
  double sum = 0;
  for (const auto& m : models) sum += m.latency_ms;
  return sum;
}

double ComputeParams::memory_gb() const {
  double sum = 0;
  for (const auto& m : models) sum += m.memory_gb;
  return sum;
}

double MissModel::miss_probability(double distance_m, double area_fraction) const {
  const double halvings = area_fraction > 0 ? std::max(0.0, std::log2(reference_area_fraction / area_fraction)) : 30.0;
  return std::clamp(miss_base + miss_per_metre * std::max(0.0, distance_m - 1.0) + miss_per_halving * halvings, 0.0,
                    miss_max);
}

namespace {
const std::vector<std::string> kMissModelKeys{"miss_base",  "miss_per_metre", "miss_per_halving", "reference_area_fraction",
                                              "miss_max",   "min_pixels",     "max_range_m",      "true_score_mean",
                                              "true_score_sd"};

void load_miss_model(const Config& d, MissModel& m) {
  m.miss_base = d.get_double("miss_base", 0, 1);
  m.miss_per_metre = d.get_double("miss_per_metre", 0, 1);
  m.miss_per_halving = d.get_double("miss_per_halving", 0, 1);
  m.reference_area_fraction = d.get_double("reference_area_fraction", 1e-5, 1);
  m.miss_max = d.get_double("miss_max", 0, 1);
  m.min_pixels = static_cast<int>(d.get_int("min_pixels", 1, 100000));
  m.max_range_m = d.get_double("max_range_m", 0.5, 20);
  m.true_score_mean = d.get_double("true_score_mean", 0, 1);
  m.true_score_sd = d.get_double("true_score_sd", 0, 1);
}
}  // namespace

PerceptionParams load_perception_params(const Config& config) {
  config.expect_only({"detector", "stairs_detector", "image_text", "room_classifier", "compute", "segmenter"});
  PerceptionParams p;
  const Config d = config.section("detector");
  std::vector<std::string> detector_keys = kMissModelKeys;
  detector_keys.insert(detector_keys.end(), {"false_positives_per_frame", "false_positive_goal_share", "false_score_mean",
                                             "false_score_sd", "confusion_probability", "confusion_pairs"});
  d.expect_only(detector_keys);
  auto& det = p.detector;
  load_miss_model(d, det);
  const Config stairs = config.section("stairs_detector");
  stairs.expect_only(kMissModelKeys);
  load_miss_model(stairs, p.stairs);
  det.false_positives_per_frame = d.get_double("false_positives_per_frame", 0, 10);
  det.false_positive_goal_share = d.get_double("false_positive_goal_share", 0, 1);
  det.false_score_mean = d.get_double("false_score_mean", 0, 1);
  det.false_score_sd = d.get_double("false_score_sd", 0, 1);
  det.confusion_probability = d.get_double("confusion_probability", 0, 1);
  for (const std::string& pair : d.get_string_list("confusion_pairs")) {
    const auto slash = pair.find('/');
    const std::string a = pair.substr(0, slash), b = slash == std::string::npos ? "" : pair.substr(slash + 1);
    if (!building::is_known_category(a) || !building::is_known_category(b) || a == b)
      throw ConfigError(config.source() + ": key 'detector.confusion_pairs': value '" + pair +
                        "': allowed are 'a/b' with two different known categories");
    det.confusion_partner[a] = b;
    det.confusion_partner[b] = a;
  }
  const Config t = config.section("image_text");
  t.expect_only({"base", "goal_weight", "goal_saturation_fraction", "cooccurrence_weight", "room_weight", "noise_sd"});
  p.image_text = {t.get_double("base", 0, 1),       t.get_double("goal_weight", 0, 1),
                  t.get_double("goal_saturation_fraction", 1e-4, 1), t.get_double("cooccurrence_weight", 0, 1),
                  t.get_double("room_weight", 0, 1), t.get_double("noise_sd", 0, 1)};
  const Config r = config.section("room_classifier");
  r.expect_only({"accuracy", "top_probability_min", "top_probability_max"});
  p.rooms = {r.get_double("accuracy", 0, 1), r.get_double("top_probability_min", 0, 1), r.get_double("top_probability_max", 0, 1)};
  if (p.rooms.top_probability_max < p.rooms.top_probability_min)
    throw ConfigError(config.source() + ": key 'room_classifier.top_probability_max': must be >= top_probability_min");
  const Config c = config.section("compute");
  c.expect_only({"gpu", "gpu_memory_gb", "models"});
  p.compute.gpu = c.get_string("gpu");
  p.compute.gpu_memory_gb = c.get_double("gpu_memory_gb", 1, 1024);
  const Config models = c.section("models");
  for (const std::string& name : models.keys()) {
    const Config m = models.section(name);
    m.expect_only({"role", "latency_ms", "memory_gb"});
    p.compute.models.push_back({name, m.get_string("role"), m.get_double("latency_ms", 0, 10000), m.get_double("memory_gb", 0, 1024)});
  }
  if (p.compute.memory_gb() > p.compute.gpu_memory_gb) {
    std::ostringstream s;
    s << config.source() << ": key 'compute.models': the perception models need " << p.compute.memory_gb() << " GB but the "
      << p.compute.gpu << " has " << p.compute.gpu_memory_gb << " GB (compute.gpu_memory_gb):";
    for (const auto& m : p.compute.models) s << " " << m.name << " " << m.memory_gb << " GB;";
    throw ConfigError(s.str());
  }
  p.segmenter = load_segmenter_params(config.section("segmenter"));
  return p;
}

namespace {
// An instance being collected: its box and pixel count, and the depths of its pixels.
struct InstancePixels {
  VisibleInstance instance{-1, 0, 0, 0, 0, 0, 0};
  std::vector<float> depths;
};

// Adds the pixels [x0, x1) of row y, which all show instance `index`.
void add_run(std::vector<InstancePixels>& by_index, int index, int y, int x0, int x1, const float* depth_row) {
  if (static_cast<size_t>(index) >= by_index.size()) by_index.resize(static_cast<size_t>(index) + 1);
  InstancePixels& p = by_index[static_cast<size_t>(index)];
  VisibleInstance& v = p.instance;
  if (v.pixels == 0) v = VisibleInstance{index, 0, x0, y, x0, y, 0};
  v.pixels += x1 - x0;
  v.x0 = std::min(v.x0, x0), v.x1 = std::max(v.x1, x1 - 1), v.y1 = y;  // rows come in order
  p.depths.insert(p.depths.end(), depth_row + x0, depth_row + x1);
}

// The value of rank k (0-based) of non-negative depths, as std::nth_element finds it: a
// radix selection on the floats' bits (for x ≥ 0 a float's order is its bits' order as an
// unsigned integer) instead of the comparisons and mispredicted branches of introselect over
// an object's thousands of pixels. A histogram of the top 11 bits finds the bin of rank k;
// the values of that bin, usually few, go on by nth_element, or by the next 11 bits, and then
// the last 10. The values of one rank compare equal, and equal non-negative floats other than
// 0 and −0 (no depth is −0: depths are products of non-negative distances) have equal bits,
// so it is the same value.
float value_of_rank(std::vector<float>& values, size_t k) {
  constexpr size_t kFewValues = 256;  // below this introselect is cheaper than a histogram
  std::vector<float> bin;  // the values of the bins chosen so far
  std::vector<float>* candidates = &values;
  int known_bits = 0;
  for (const int width : {11, 11, 10}) {
    if (candidates->size() < kFewValues) break;
    const int shift = 32 - known_bits - width;
    const uint32_t mask = (1u << width) - 1;
    std::vector<uint32_t> counts(size_t{1} << width, 0);
    for (const float v : *candidates) ++counts[(std::bit_cast<uint32_t>(v) >> shift) & mask];
    uint32_t digit = 0;
    while (k >= counts[digit]) k -= counts[digit++];
    std::vector<float> next;
    next.reserve(counts[digit]);
    for (const float v : *candidates)
      if (((std::bit_cast<uint32_t>(v) >> shift) & mask) == digit) next.push_back(v);
    bin = std::move(next);
    candidates = &bin;
    known_bits += width;
  }
  std::vector<float>& c = *candidates;  // all of one value once all 32 bits are known
  std::nth_element(c.begin(), c.begin() + static_cast<long>(k), c.end());
  return c[k];
}

// The collected instances in index order, with their median depth (the value at the middle
// rank, whatever order the pixels came in).
std::vector<VisibleInstance> finish(std::vector<InstancePixels>& by_index) {
  std::vector<VisibleInstance> out;
  for (InstancePixels& p : by_index) {
    if (p.instance.pixels == 0) continue;
    p.instance.median_depth_m = value_of_rank(p.depths, p.depths.size() / 2);
    out.push_back(p.instance);
  }
  return out;
}
}  // namespace

namespace {
// The end of the run of `id` that starts at x in a row of `w` ids: 16 ids at a time while
// they all match (one vector compare), then one at a time.
int run_end(const int32_t* ids, int x, int w, int32_t id) {
  constexpr int kChunk = 16;
  int end = x + 1;
  while (end + kChunk <= w) {
    uint32_t differ = 0;
    for (int k = 0; k < kChunk; ++k) differ |= static_cast<uint32_t>(ids[end + k] ^ id);
    if (differ) break;
    end += kChunk;
  }
  while (end < w && ids[end] == id) ++end;
  return end;
}
}  // namespace

// One pass over the instance image, a run of equal ids at a time.
VisibleSet visible_in(const Frame& frame) {
  std::vector<InstancePixels> objects, stairs;
  const int w = frame.width(), h = frame.height();
  for (int y = 0; y < h; ++y) {
    const int32_t* ids = frame.instance.data() + static_cast<size_t>(y) * w;
    const float* depths = frame.depth_m.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w;) {
      const int32_t id = ids[x];
      const int end = run_end(ids, x, w, id);
      if (id >= 0)
        add_run(objects, id, y, x, end, depths);
      else if (const int stair = stair_at_pixel(id); stair >= 0)
        add_run(stairs, stair, y, x, end, depths);
      x = end;
    }
  }
  return {finish(objects), finish(stairs)};
}

std::vector<VisibleInstance> visible_instances(const Frame& frame) { return visible_in(frame).objects; }

std::vector<VisibleInstance> visible_stairs(const Frame& frame) { return visible_in(frame).stairs; }

Perception::Perception(PerceptionParams params)
    : params_(std::move(params)), segmenter_(params_.segmenter), vocabulary_(building::known_categories()) {}

double Perception::miss_probability(double distance_m, double area_fraction) const {
  return params_.detector.miss_probability(distance_m, area_fraction);
}

namespace {
float clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

float median_depth_in(const Frame& frame, int x0, int y0, int x1, int y1) {
  std::vector<float> values;
  for (int y = y0; y <= y1; y += 2)
    for (int x = x0; x <= x1; x += 2) {
      const float d = frame.depth_m[static_cast<size_t>(y) * frame.width() + x];
      if (d > 0) values.push_back(d);
    }
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}
}  // namespace

std::vector<SimDetection> Perception::detect(const std::vector<VisibleInstance>& visible, const building::Building& building,
                                             const Frame& frame, const std::string& goal, Rng& rng,
                                             const std::vector<VisibleInstance>& stairs) const {
  const auto& d = params_.detector;
  const double image_pixels = static_cast<double>(frame.width()) * frame.height();
  std::vector<SimDetection> out;
  for (const auto& v : visible) {
    // One draw per instance and decision, always in the same order, so replays match.
    const double u_miss = rng.uniform(), u_confuse = rng.uniform(), score = rng.normal(d.true_score_mean, d.true_score_sd);
    if (v.pixels < d.min_pixels || v.median_depth_m > d.max_range_m) continue;
    if (u_miss < miss_probability(v.median_depth_m, v.pixels / image_pixels)) continue;
    std::string category = building.objects[static_cast<size_t>(v.object)].category;
    const auto partner = d.confusion_partner.find(category);
    if (partner != d.confusion_partner.end() && u_confuse < d.confusion_probability) category = partner->second;
    out.push_back({category, clamp01(score), v.x0, v.y0, v.x1, v.y1, v.median_depth_m, v.object});
  }
  const auto& sd = params_.stairs;
  for (const auto& v : stairs) {
    const double u_miss = rng.uniform(), score = rng.normal(sd.true_score_mean, sd.true_score_sd);
    if (v.pixels < sd.min_pixels || v.median_depth_m > sd.max_range_m) continue;
    if (u_miss < sd.miss_probability(v.median_depth_m, v.pixels / image_pixels)) continue;
    out.push_back({kStairsCategory, clamp01(score), v.x0, v.y0, v.x1, v.y1, v.median_depth_m, -1, v.object});
  }
  const int false_count = rng.poisson(d.false_positives_per_frame);
  for (int n = 0; n < false_count; ++n) {
    const std::string category = rng.chance(d.false_positive_goal_share) ? goal : vocabulary_[rng.below(vocabulary_.size())];
    const int bw = std::max(4, static_cast<int>(frame.width() * rng.uniform(0.05, 0.25)));
    const int bh = std::max(4, static_cast<int>(frame.height() * rng.uniform(0.05, 0.3)));
    const int x0 = static_cast<int>(rng.below(static_cast<uint64_t>(frame.width() - bw)));
    const int y0 = static_cast<int>(rng.below(static_cast<uint64_t>(frame.height() - bh)));
    const double score = rng.normal(d.false_score_mean, d.false_score_sd);
    out.push_back({category, clamp01(score), x0, y0, x0 + bw - 1, y0 + bh - 1, median_depth_in(frame, x0, y0, x0 + bw - 1, y0 + bh - 1), -1});
  }
  std::stable_sort(out.begin(), out.end(), [](const SimDetection& a, const SimDetection& b) { return a.score > b.score; });
  if (out.size() > 64) out.resize(64);
  return out;
}

float Perception::image_text_score(const std::vector<VisibleInstance>& visible, const building::Building& building, const Frame& frame,
                                   const std::string& room, const std::string& goal, Rng& rng) const {
  const auto& p = params_.image_text;
  const double image_pixels = static_cast<double>(frame.width()) * frame.height();
  double goal_fraction = 0, context = 0;
  for (const auto& v : visible) {
    const std::string& category = building.objects[static_cast<size_t>(v.object)].category;
    const double fraction = v.pixels / image_pixels;
    if (category == goal)
      goal_fraction += fraction;
    else
      context = std::max(context, building::object_cooccurrence(category, goal) * std::min(1.0, fraction / p.goal_saturation_fraction));
  }
  const double score = p.base + p.goal_weight * std::min(1.0, goal_fraction / p.goal_saturation_fraction) +
                       p.cooccurrence_weight * context + p.room_weight * building::room_affinity(room, goal) +
                       rng.normal(0.0, p.noise_sd);
  return clamp01(score);
}

std::vector<std::pair<std::string, float>> Perception::classify_room(const std::string& true_room, Rng& rng) const {
  const auto& p = params_.rooms;
  const auto& types = building::known_room_types();  // [0] is "none"
  const double u_correct = rng.uniform(), top = rng.uniform(p.top_probability_min, p.top_probability_max);
  const size_t other_pick = 1 + rng.below(types.size() - 2);
  std::vector<double> weights;
  for (size_t i = 1; i < types.size(); ++i) weights.push_back(rng.uniform(0.05, 1.0));
  if (true_room == "none") return {};
  size_t truth = 1;
  while (truth < types.size() && types[truth] != true_room) ++truth;
  size_t predicted = truth;
  if (u_correct >= p.accuracy) predicted = other_pick >= truth ? other_pick + 1 : other_pick;  // any room but the truth
  if (predicted >= types.size()) predicted = 1;
  double rest = 0;
  for (size_t i = 1; i < types.size(); ++i)
    if (i != predicted) rest += weights[i - 1];
  std::vector<std::pair<std::string, float>> out;
  for (size_t i = 1; i < types.size(); ++i)
    out.emplace_back(types[i], static_cast<float>(i == predicted ? top : (1.0 - top) * weights[i - 1] / rest));
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

std::string Perception::room_in_view(const Frame& frame, const building::Floor& floor, const AgentState& agent) {
  std::map<std::string, int> votes;
  for (const Cell& c : frame.seen_cells) {
    const std::string room = floor.room_at(c);
    if (room != "none") ++votes[room];
  }
  if (votes.empty()) return floor.room_at(floor.grid.world_to_cell(agent.x, agent.y));
  return std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

PerceptionOutput Perception::run(const Frame& frame, const building::Building& building, const AgentState& agent, const std::string& goal,
                                 Rng& rng, Rng& mask_rng) const {
  PerceptionOutput out;
  VisibleSet seen = visible_in(frame);
  out.true_room = room_in_view(frame, *building.floor(agent.floor), agent);
  out.detections = detect(seen.objects, building, frame, goal, rng, seen.stairs);
  for (SimDetection& d : out.detections) d.mask_runs = segmenter_.segment(frame, d, mask_rng);
  out.image_text_score = image_text_score(seen.objects, building, frame, out.true_room, goal, rng);
  out.room_probabilities = classify_room(out.true_room, rng);
  out.compute_ms = static_cast<float>(params_.compute.frame_ms());
  out.visible = std::move(seen.objects);
  return out;
}

}  // namespace fsnav::sim_bridge
