#include "sim/start_phases.h"

#include <limits>
#include <stdexcept>

namespace locomod::sim {

int draw_start_phase(std::mt19937_64& rng) { return std::uniform_int_distribution<int>(1, kStartPhases)(rng); }

int start_phase(uint64_t seed) {
  std::mt19937_64 rng(seed);
  return draw_start_phase(rng);
}

std::vector<uint64_t> every_start_phase_seeds(uint64_t from) {
  std::vector<uint64_t> seed_of(kStartPhases + 1, 0);
  std::vector<bool> found(kStartPhases + 1, false);
  int missing = kStartPhases;
  // About kStartPhases * ln(kStartPhases), some 1,700 seeds, find them all.
  for (uint64_t s = from; missing > 0; ++s) {
    const int phase = start_phase(s);
    if (!found[phase]) {
      found[phase] = true;
      seed_of[phase] = s;
      --missing;
    }
    if (s == std::numeric_limits<uint64_t>::max() && missing > 0)
      throw std::overflow_error("every start phase: the seeds from " + std::to_string(from) + " run past 2^64 - 1");
  }
  return std::vector<uint64_t>(seed_of.begin() + 1, seed_of.end());
}

bool covers_every_start_phase(const std::vector<uint64_t>& seeds) {
  if (seeds.size() < size_t(kStartPhases)) return false;  // no phase needs drawing to know
  std::vector<bool> seen(kStartPhases + 1, false);
  int count = 0;
  for (uint64_t s : seeds) {
    const int phase = start_phase(s);
    if (seen[phase]) continue;
    seen[phase] = true;
    ++count;
  }
  return count == kStartPhases;
}

}  // namespace locomod::sim
