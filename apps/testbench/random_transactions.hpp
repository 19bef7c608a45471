// Constrained-random transactions: the generator sequence beside the recorded vectors. The
// recorded steps (the first second of each lap) never reach some corners the coverage asks for:
// steering at its limits, most trajectories at the exponent clamp, flat weights, a car far off
// its reference or near the edge of the position range. Each transaction is a plausible control
// step drawn with a bias to those corners; its golden outputs come from the golden solver on the
// same inputs (matched noise), like a recorded one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vectors/transaction_file.hpp"

namespace mppi::tb {

// Half the transactions stay inside the domain the golden tolerance is derived for
// (apps/csim_accuracy.hpp: at most 0.25 m per step, i.e. v <= 6.25 m/s at dt 0.04, with a
// reference within about 1 m); the other half are stress cases outside it (fast, far off the
// reference, near the edge of the map; a third of them with every input drawn from the full
// range of its format), for which only the bit-exact check applies. Noise steps span the full
// 32-bit range.
struct RandomTransactions {
  vectors::TransactionFile file;  // named "random_s<seed>"
  std::vector<bool> in_domain;    // per transaction: the golden tolerance applies
};

// `count` transactions at parameters p, deterministic in `seed`.
RandomTransactions random_transactions(const Params& p, int count, std::uint64_t seed);

}  // namespace mppi::tb
