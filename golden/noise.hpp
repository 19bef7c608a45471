// The noise definition every implementation shares (vectors/NOISE.md is the specification;
// its known-answer values are tested against this code and against the hls/ kernel).
#pragma once

#include <cstdint>

namespace mppi::noise {

inline constexpr uint32_t kFmixMul1 = 0x85EBCA6Bu, kFmixMul2 = 0xC2B2AE35u;  // murmur3's
inline constexpr uint32_t kStepMix = 0x9E3779B9u, kTrajMix = 0x85EBCA6Bu;    // NOISE.md section 1
inline constexpr uint32_t kZeroSeedReplacement = 0x6D2B79F5u;

// murmur3's 32-bit finaliser: a bijection on uint32 (so distinct inputs stay distinct).
constexpr uint32_t fmix32(uint32_t h) {
  h ^= h >> 16;
  h *= kFmixMul1;
  h ^= h >> 13;
  h *= kFmixMul2;
  h ^= h >> 16;
  return h;
}

// Initial xorshift32 state of trajectory k at noise step s under the run's seed. Never zero.
constexpr uint32_t trajectory_state(uint32_t seed, uint32_t step, uint32_t k) {
  const uint32_t a = fmix32(seed + kStepMix * (step + 1u));
  const uint32_t b = fmix32(a ^ (kTrajMix * (k + 1u)));
  return b != 0u ? b : kZeroSeedReplacement;
}

// Marsaglia xorshift32 with shifts (13, 17, 5): advances the state and returns it.
constexpr uint32_t xorshift32(uint32_t& s) {
  s ^= s << 13;
  s ^= s >> 17;
  s ^= s << 5;
  return s;
}

// ---- Inverses: inputs that reach a chosen state (directed vectors, exhaustive sweeps) ----------

namespace inverse_detail {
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
}  // namespace inverse_detail

constexpr uint32_t fmix32_inverse(uint32_t h) {
  using namespace inverse_detail;
  h = unshift_right(h, 16);
  h *= mul_inverse(kFmixMul2);
  h = unshift_right(h, 13);
  h *= mul_inverse(kFmixMul1);
  return unshift_right(h, 16);
}

// The state s with xorshift32(s) == word.
constexpr uint32_t xorshift32_inverse(uint32_t word) {
  using namespace inverse_detail;
  return unshift_left(unshift_right(unshift_left(word, 5), 17), 13);
}

// The seed under which trajectory k at noise step s starts from state0 (state0 != 0), or, with
// zero_state, the seed whose second mixing gives 0 (so the replacement is used).
constexpr uint32_t seed_for_state(uint32_t state0, uint32_t step, uint32_t k) {
  return fmix32_inverse(fmix32_inverse(state0) ^ (kTrajMix * (k + 1u))) - kStepMix * (step + 1u);
}
constexpr uint32_t seed_for_zero_state(uint32_t step, uint32_t k) {
  // fmix32(0) = 0: the second mixing gives 0 exactly when a = kTrajMix (k + 1).
  return fmix32_inverse(kTrajMix * (k + 1u)) - kStepMix * (step + 1u);
}

// The 24-bit uniforms of one Box-Muller pair, as integers (what fixed point consumes).
struct UniformPair {
  uint32_t m1;  // in [1, 2^24]: U1 = m1 / 2^24 in (0, 1], so ln(U1) is finite
  uint32_t m2;  // in [0, 2^24): U2 = m2 / 2^24 in [0, 1), the angle in turns
};

constexpr UniformPair next_uniform_pair(uint32_t& s) {
  const uint32_t a = xorshift32(s);
  const uint32_t b = xorshift32(s);
  return {(a >> 8) + 1u, b >> 8};
}

// A unit-variance normal pair (steer from sin, accel from cos), computed in double.
struct NormalPair {
  double steer;
  double accel;
};
NormalPair box_muller(UniformPair u);

}  // namespace mppi::noise
