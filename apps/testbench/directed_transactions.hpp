// Directed transactions (issue 13): inputs computed to reach what the recorded laps and the
// random generator never do. Noise corners (noise_corners.hpp: the zero-state replacement, U1 = 1,
// the largest radius, U2 on and just below each quadrant boundary) in every lane and in first,
// middle and last G-slots, for the design's P and G; value classes (a negative cost, every cost
// saturated, J_min rising from one step to the next, one trajectory far better than the rest,
// cost differences at the exponent clamp, controls at and beyond both limits and at the ends of
// their format, yaw at the wrap); noise steps and seeds across the full 32-bit range.
//
// Each transaction is checked as it is made (the C simulation and the noise streams must show
// what it is said to reach; a candidate that misses is replaced by the next), and its golden
// outputs come from the golden solver on the same inputs. Saturating transactions are checked
// bit-exact only (golden has no formats), like the random stress cases.
#pragma once

#include <string>
#include <vector>

#include "vectors/transaction_file.hpp"

namespace mppi::tb {

struct DirectedTest {
  std::string name;                  // directed_noise, directed_values, directed_steps
  vectors::TransactionFile file;
  std::vector<std::string> reaches;  // per transaction: what it reaches
};

// At parameters p (the paper profile for vectors/directed/) for a design of P lanes and G slots
// per lane (vl::AccelInfo). Throws std::runtime_error naming a target no candidate reached.
std::vector<DirectedTest> directed_tests(const Params& p, int P, int G);

// vectors/directed/README.md: what each transaction reaches.
std::string directed_readme(const std::vector<DirectedTest>& tests, int P, int G);

}  // namespace mppi::tb
