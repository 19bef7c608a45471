// The per-test setup of the regression: start/idle variety and random X initial values by
// default (issue 13), drawn from a seed per test (the test's name and RegressionOptions::mix_seed),
// so a test rerun alone (--tests NAME) gets the same gaps, reset length and X seed, and so the
// same cycles.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/testbench/regression.hpp"

namespace mppi::tb {

struct TestSetup {
  unsigned reset_cycles = 4;
  std::optional<std::uint64_t> x_seed;  // +verilator+seed+ for this test's model
  // Every register 1 at power-up (+verilator+rand+reset+1) and a one-cycle reset: the corner
  // where a register that relies on a reset it lacks, or on more than one reset cycle, shows
  // (a valid register powered up high fires once after the reset). Instead of x_seed.
  bool power_up_ones = false;
  std::vector<unsigned> gaps;           // per transaction: idle cycles after the previous ap_ready
  // "x seed 123, reset 7, gaps 0 x8, 1 x4, 2..300 x8" for the progress line.
  std::string describe() const;
};

// With o.start_mix: each test's transactions get a shuffled mix of back to back (gap 0: ap_start
// held high across ap_ready and ap_done, which ap_ctrl_hs allows), gap 1 and random gaps of 2 to
// o.max_gap cycles, in about 2 : 1 : 2; the reset lasts one cycle in half the tests (by name),
// 1 to 16 in the others; the X seed is random unless o.x_seed fixes it; and one test in three (by its name) powers up with every register 1
// and a one-cycle reset instead (power_up_ones; not when o.x_seed is given). Without: every gap
// o.gap, 4 reset cycles, X seed o.x_seed.
TestSetup test_setup(const RegressionOptions& o, const std::string& test, std::size_t transactions);

}  // namespace mppi::tb
