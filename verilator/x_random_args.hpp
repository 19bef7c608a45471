// The run-time arguments for random X values in a model built with --x-assign unique
// --x-initial unique: the seed, and "randomise initial values" (without it they are zeros).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mppi::vl {

inline std::vector<std::string> x_random_args(std::uint64_t seed) {
  return {"+verilator+seed+" + std::to_string(seed), "+verilator+rand+reset+2"};
}

// Every initial value 1 instead (the power-up corner of the regression's start mix).
inline std::vector<std::string> x_ones_args() { return {"+verilator+rand+reset+1"}; }

}  // namespace mppi::vl
