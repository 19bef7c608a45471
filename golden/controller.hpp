// One control-step transaction and the controller interface every implementation offers
// (golden here; the fixed-point C simulation and the RTL plug in through the same interface).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "golden/types.hpp"

namespace mppi {

struct StepInput {
  State x0 = State::Zero();
  ControlSeq u;    // N x 2: the previous (warm-start) control sequence
  RefSeq xref;     // N x 4: reference point for the state after each step
  uint32_t seed = 0;
  uint32_t step = 0;  // control step index (the noise step is step * iterations + iteration)
};

struct StepOutput {
  ControlSeq u_next;          // N x 2: updated sequence shifted left, last value held
  Control u0 = Control::Zero();  // applied control (clamped)
  double j_min = 0.0;         // smallest trajectory cost (last iteration)
  double weight_sum = 0.0;    // sum_k exp(-(J_k - J_min) / lambda), clamped exponent
  double health = 0.0;        // weight_sum / K
};

struct Transaction {
  StepInput in;
  StepOutput out;
};

// Named event counts a controller keeps over its solves (saturations per signal class for the
// fixed-point kernel, cycles for the RTL); reported beside the closed-loop metrics.
using Counters = std::vector<std::pair<std::string, uint64_t>>;

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual StepOutput solve(const StepInput& in) = 0;
  virtual Counters counters() const { return {}; }
};

}  // namespace mppi
