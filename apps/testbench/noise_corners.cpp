#include "apps/testbench/noise_corners.hpp"

#include <bit>

#include "golden/noise.hpp"

namespace mppi::tb {

namespace {

constexpr uint32_t kStepMix = 0x9E3779B9u, kTrajMix = 0x85EBCA6Bu;

// The inverse of an odd multiplier modulo 2^32 (Newton: each step doubles the correct bits).
constexpr uint32_t mul_inverse(uint32_t c) {
  uint32_t x = c;
  for (int i = 0; i < 5; ++i) x *= 2u - c * x;
  return x;
}
// x ^= x << k undone (k > 0), and x ^= x >> k.
constexpr uint32_t unshift_left(uint32_t y, int k) {
  uint32_t x = y;
  for (int i = 0; i < 32 / k + 1; ++i) x = y ^ (x << k);
  return x;
}
constexpr uint32_t unshift_right(uint32_t y, int k) {
  uint32_t x = y;
  for (int i = 0; i < 32 / k + 1; ++i) x = y ^ (x >> k);
  return x;
}

}  // namespace

std::string to_string(NoiseCorner c) {
  switch (c) {
    case NoiseCorner::kZeroState: return "zero_state";
    case NoiseCorner::kU1One: return "u1_one";
    case NoiseCorner::kRadiusMax: return "radius_max";
    case NoiseCorner::kQuadrant: return "quadrant";
    case NoiseCorner::kU1PowerOfTwo: return "u1_power";
    case NoiseCorner::kOctant: return "octant";
  }
  return "?";
}

uint32_t fmix32_inverse(uint32_t h) {
  h = unshift_right(h, 16);
  h *= mul_inverse(0xC2B2AE35u);
  h = unshift_right(h, 13);
  h *= mul_inverse(0x85EBCA6Bu);
  return unshift_right(h, 16);
}

uint32_t xorshift32_inverse(uint32_t s) {
  s = unshift_left(s, 5);
  s = unshift_right(s, 17);
  return unshift_left(s, 13);
}

uint32_t seed_for_state(uint32_t state0, uint32_t step, uint32_t k) {
  const uint32_t a = fmix32_inverse(state0) ^ (kTrajMix * (k + 1u));
  return fmix32_inverse(a) - kStepMix * (step + 1u);
}

uint32_t seed_for_zero_state(uint32_t step, uint32_t k) {
  // fmix32(0) = 0: the second mixing gives 0 exactly when a = kTrajMix (k + 1).
  return fmix32_inverse(kTrajMix * (k + 1u)) - kStepMix * (step + 1u);
}

uint32_t seed_for_draw(uint32_t word, int draw, uint32_t step, uint32_t k) {
  uint32_t s = word;
  for (int i = 0; i <= draw; ++i) s = xorshift32_inverse(s);
  return seed_for_state(s, step, k);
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
    }
  }
  return h;
}

}  // namespace mppi::tb
