#pragma once
// A uniform index in [0, n) from a 64-bit engine by rejection, the same on every standard
// library (std::uniform_int_distribution and std::shuffle are not, which would make seeded
// subsets and bootstrap intervals differ between machines).
#include <cstdint>
#include <limits>
#include <random>

namespace fsnav::eval {

inline uint64_t random_index(std::mt19937_64& rng, uint64_t n) {
  const uint64_t max = std::numeric_limits<uint64_t>::max();
  const uint64_t limit = max - max % n;  // a multiple of n: values below it map evenly
  uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

}  // namespace fsnav::eval
