#include "rtl_gen/schedule/latency_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mppi::rtl {

LatencyModel predict_latency(int K, int N, int P, const ModuleDepths& d) {
  if (P < 1 || K % P != 0)
    throw std::invalid_argument("lanes: K = " + std::to_string(K) + " is not a multiple of P = " + std::to_string(P));
  LatencyModel m;
  m.K = K;
  m.N = N;
  m.P = P;
  const int per_lane = K / P;
  const int depth = std::max(d.rollout, d.noise);
  // The rollout phase is groups * G * N: try every G from the loop depth up to one whole lane.
  long long best = -1;
  for (int G = depth; G <= std::max(depth, per_lane); ++G) {
    const int groups = (per_lane + G - 1) / G;
    const long long cycles = static_cast<long long>(groups) * G * N;
    if (best < 0 || cycles < best) {
      best = cycles;
      m.G = G;
      m.groups = groups;
    }
  }
  const int tree = static_cast<int>(std::ceil(std::log2(static_cast<double>(P))));
  m.load = 2 + loops_start(d);  // the rest of the load overlaps the loops
  m.rollout = best + d.seed + d.noise + d.rollout;
  m.weighting = weighting_wait(P) + weighting_end(per_lane, d.weight) + 1 + tree;
  // The lane sum, 1/S and its capture, the feed register, the 2N words, two held writes.
  m.update = d.tail + d.tail_word + 2LL * N + 5;
  m.total = m.load + m.rollout + m.weighting + m.update;
  m.lane_utilisation = static_cast<double>(K) * N / (static_cast<double>(P) * static_cast<double>(m.total));
  m.target = 1.25 * K * N / P + 10.0 * N + 200.0;
  m.formula =
      "(2 + max(0, 5 - L_seed - L_noise)) + (ceil(K/(P G)) G N + L_seed + L_noise + L_rollout) + (W_min + K/(P R) + L_weight + R + ceil(log2 P))"
      " + (L_tail + L_tail_word + 2N + 5), W_min = max(0, floor(ceil(log2 P) / 2) - 1)";
  return m;
}

}  // namespace mppi::rtl
