#include "apps/testbench/noise_corners.hpp"

#include <bit>

#include "golden/noise.hpp"

namespace mppi::tb {

using noise::kStepMix;
using noise::kTrajMix;

std::string to_string(NoiseCorner c) {
  switch (c) {
    case NoiseCorner::kZeroState: return "zero_state";
    case NoiseCorner::kU1One: return "u1_one";
    case NoiseCorner::kRadiusMax: return "radius_max";
    case NoiseCorner::kQuadrant: return "quadrant";
    case NoiseCorner::kU1PowerOfTwo: return "u1_power";
    case NoiseCorner::kOctant: return "octant";
    case NoiseCorner::kLnBoundary: return "ln_boundary";
  }
  return "?";
}

uint32_t seed_for_draw(uint32_t word, int draw, uint32_t step, uint32_t k) {
  uint32_t s = word;
  for (int i = 0; i <= draw; ++i) s = noise::xorshift32_inverse(s);
  return noise::seed_for_state(s, step, k);
}

std::span<const LnBoundary> ln_iteration_boundaries() {
  static constexpr LnBoundary kBoundaries[] = {
      {14035841u, 4, {0x0u, 0x0u, 0x0u, 0x0u}},
      {5232740u, 9, {0x0u, 0x0u, 0x0u, 0x0u}},
      {16744512u, 9, {0xFFFFFFFFFFFFFFFFu, 0xFFFFFFFFFFFFFFFFu, 0xFFFFFFFFFFFFFFFFu, 0xFFFFFFFFFFFFFFFFu}},
      {7690889u, 10, {0x0u, 0x0u, 0x0u, 0x0u}},
      {12595333u, 10, {0x0u, 0x0u, 0x0u, 0x0u}},
      {14689641u, 11, {0xFFFFFFFF000CFFFFu, 0xFFFFFFFFFFFFFFFFu, 0xFFFFFFFF0000F0FFu, 0x8F000000FFFFFFFFu}},
      {5518027u, 12, {0x0u, 0x0u, 0x0u, 0x0u}},
      {8598942u, 12, {0x0u, 0x0u, 0x0u, 0x0u}},
      {12439953u, 12, {0x0u, 0x0u, 0x0u, 0x0u}},
      {13862691u, 12, {0x0u, 0x0u, 0x0u, 0x0u}},
      {16602548u, 12, {0xFFFF00000000u, 0x30000000u, 0xFFFFFFFFFFFFFFFFu, 0xFFFFFF7Fu}},
  };
  return kBoundaries;
}

NoiseCornerHits noise_corner_hits(uint32_t seed, uint32_t step, int K, int N) {
  NoiseCornerHits h;
  const uint32_t a = noise::fmix32(seed + kStepMix * (step + 1u));
  for (int k = 0; k < K; ++k) {
    if (!h.zero_state && noise::fmix32(a ^ (kTrajMix * (static_cast<uint32_t>(k) + 1u))) == 0u) h.zero_state = k;
    uint32_t s = noise::trajectory_state(seed, step, static_cast<uint32_t>(k));
    for (int t = 0; t < N; ++t) {
      const noise::UniformPair u = noise::next_uniform_pair(s);
      if (!h.u1_one && u.m1 == (1u << 24)) h.u1_one = k;
      if (!h.radius_max && u.m1 == 1u) h.radius_max = k;
      const uint32_t low = u.m2 & ((1u << 22) - 1u);
      if (!h.quadrant && (low == 0u || low == (1u << 22) - 1u)) {
        h.quadrant = k;
        h.quadrant_q = static_cast<int>(u.m2 >> 22) + (low == 0u ? 0 : 4);
      }
      if (!h.u1_power && u.m1 > 1u && u.m1 < (1u << 24) && (u.m1 & (u.m1 - 1u)) == 0u) {
        h.u1_power = k;
        h.u1_power_i = 24 - std::countr_zero(u.m1);
      }
      if (!h.octant && low == (1u << 21)) {
        h.octant = k;
        h.octant_q = static_cast<int>(u.m2 >> 22);
      }
      if (!h.ln_boundary)
        for (const LnBoundary& b : ln_iteration_boundaries())
          if (u.m1 == b.m1) {
            h.ln_boundary = k;
            h.ln_boundary_i = b.iteration;
          }
    }
  }
  return h;
}

}  // namespace mppi::tb
