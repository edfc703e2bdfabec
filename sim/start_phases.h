// The CPG start phases a rollout's seed chooses among, and a seed for each of them.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace locomod::sim {

/// How many start phases a seed can draw: the CPG warms up for 300 + U{1..kStartPhases} steps
/// (the original's random start phase). A rollout without other randomness (no `randomise`, no
/// centre-of-mass noise) is a function of its phase, so it has exactly this many outcomes.
inline constexpr int kStartPhases = 300;

/// The start phase (1..kStartPhases), drawn first from a rollout's generator.
int draw_start_phase(std::mt19937_64& rng);

/// The start phase the rollout of `seed` draws.
int start_phase(uint64_t seed);

/// For each start phase in order, the first seed >= `from` that draws it: run on these seeds, a
/// case without other randomness runs each of its distinct rollouts once, and its rates are
/// exact rather than a sample's. Throws std::overflow_error if the seeds would pass 2^64 - 1.
std::vector<uint64_t> every_start_phase_seeds(uint64_t from);

/// Whether `seeds` include every start phase.
bool covers_every_start_phase(const std::vector<uint64_t>& seeds);

}  // namespace locomod::sim
