#pragma once
// The seeded episode samplers over a building (generated or real): fsnav's stratified one
// and SemExp's for Gibson. The episodes are lines of the fsnav-episodes/1 format
// (libs/episodes).
#include <cstdint>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/episodes/episodes.hpp"

namespace fsnav::sim_bridge {

// True when the building holds the category, but no box of it stands on `floor`: the
// episode cannot end without a floor change.
bool goal_only_on_other_floors(const building::Building& building, const std::string& category, int floor);

// Samples `count` episodes: a goal category among `categories` present with view points, a
// navigable start with a finite geodesic ≥ 1 m, spread over the difficulty bins (30/40/30 %).
// With `cross_floor_count` < 0 the start is drawn over every floor, so whether the goal is on
// another floor is left to chance (and recorded). Otherwise that many episodes (chosen by
// their own seeded draw) start on a floor without the goal category and the others on a
// floor with it; an episode whose kind the building cannot give is not sampled.
std::vector<episodes::Episode> sample_episodes(const building::Building& building, const std::vector<std::string>& categories,
                                              int count, uint64_t seed, int cross_floor_count = -1);

// Samples `count` episodes the way SemExp samples Gibson ObjectNav episodes
// (objectgoal_env.py, generate_new_episode): a goal category drawn uniformly among
// `categories` that the building holds and that can be reached and seen, then a start drawn
// uniformly among the navigable cells at least `min_distance_m` of geodesic from that
// category's footprint region (footprint_region, `success_distance_m`), a uniform heading.
// The episodes declare the semexp_footprint rule; geodesic_m is the start's distance to
// success.
std::vector<episodes::Episode> sample_semexp_episodes(const building::Building& building,
                                                     const std::vector<std::string>& categories, int count, uint64_t seed,
                                                     double min_distance_m = 0.5,
                                                     double success_distance_m = 1.0);

}  // namespace fsnav::sim_bridge
