// Predicted cycles from ap_start to ap_done of the top level designed in ACCELERATOR.md, from the
// scheduled depths of the datapath modules: the formula tests/test_rtl_accel.cpp compares with
// the measured latency of the generated top level (within a few cycles; accelerator.hpp has the
// emitted module's exact count).
#pragma once

#include <string>

namespace mppi::rtl {

struct ModuleDepths {
  int seed = 0, noise = 0, rollout = 0, weight = 0;
  int tail = 0;       // stage 4's tail, 1/S and health: trace_tail's latency
  int tail_word = 0;  // stage 4's per-word update (normalise, smoothing, clamp): trace_tail_word's
};

struct LatencyModel {
  int K = 0, N = 0, P = 0;
  int G = 0;                // trajectories in flight per lane (>= the rollout and noise loop depths)
  int groups = 0;           // ceil(K / P / G)
  long long load = 0, rollout = 0, weighting = 0, update = 0, total = 0;
  double lane_utilisation = 0;  // K N / (P total)
  double target = 0;            // 1.25 K N / P + 10 N + 200 (the rtl_gen issue's bound)
  std::string formula;
};

// The weighting's readers per lane (ACCELERATOR.md, phase 4): two when the lane's K/P
// trajectories split evenly between them (double-rate weighting), else one.
inline int weighting_readers(int per_lane) { return per_lane % 2 == 0 ? 2 : 1; }

// The weighting counter's last value: each reader's trajectories, the weight latency, and with
// two readers one more cycle for the register that sums theirs.
inline int weighting_end(int per_lane, int weight_depth) {
  const int readers = weighting_readers(per_lane);
  return per_lane / readers + weight_depth + (readers - 1);
}

// The load address at which the loops start (ACCELERATOR.md, phase 1): at once when the seed
// and noise fill covers the first words' arrival (L_seed + L_noise >= 5: the rollout's step
// inputs are read one cycle before its own start), else that much later.
inline int loops_start(const ModuleDepths& d) { return d.seed + d.noise >= 5 ? 0 : 5 - d.seed - d.noise; }

// The running minimum over the P lanes' costs (ACCELERATOR.md, phase 3) is a tree of
// ceil(log2 P) compare-and-select levels. Each level is about 1.6 ns in Yosys' STA, so a register
// follows every two levels, and the last cycle holds one level and the compare with j_min:
// ceil((levels - 1) / 2) registers.
inline int running_minimum_levels(int P) {
  int levels = 0;
  while ((1 << levels) < P) ++levels;
  return levels;
}
// Level k (1..levels) is followed by a register when an odd number of levels follow it.
inline bool running_minimum_registered(int P, int level) { return (running_minimum_levels(P) - level) % 2 == 1; }
inline int running_minimum_registers(int P) {
  int registers = 0;
  for (int k = 1; k <= running_minimum_levels(P); ++k) registers += running_minimum_registered(P, k) ? 1 : 0;
  return registers;
}

// The weighting reads j_min two cycles after the last cost write, so one register of the
// running minimum is free; each further one makes the weighting wait a cycle.
inline int weighting_wait(int P) { return running_minimum_registers(P) > 1 ? running_minimum_registers(P) - 1 : 0; }

// Chooses G as the G >= max(rollout, noise) depth that minimises the rollout phase (a divisor of
// K / P if one is close). Throws std::invalid_argument if K is not a multiple of P.
LatencyModel predict_latency(int K, int N, int P, const ModuleDepths& d);

}  // namespace mppi::rtl
