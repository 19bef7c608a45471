// The corners of the noise definition (vectors/NOISE.md) and how to reach them. fmix32 is a
// bijection and xorshift32 is invertible, so for any trajectory k, noise step s and horizon step t
// there is a seed that makes a chosen draw of k take a chosen value: run the draw back to the
// trajectory's initial state, then the two mixing steps back to the seed.
//
// Corners (chance per trajectory or per draw when random): the zero-state replacement (the second
// fmix32 gives 0: state0 = 0x6D2B79F5, 2^-32), U1 = 1 exactly (m1 = 2^24: a = 0xFFFFFFxx, R = 0,
// 2^-24), the largest radius (m1 = 1: a < 2^8, R = 5.768, 2^-24), and U2 on a quadrant boundary
// (m2 = q 2^22, 2^-24 each); U1 a power of two 2^-i (m1 = 2^(24 - i), 0 < i < 24: the boundaries of
// the normalising steps of -2 ln U1, U1 < 2^-16, 2^-8, 2^-4, 2^-2, 2^-1), U2 on an octant boundary
// (m2 = (2q + 1) 2^21: the folded angle at 1/8 turn, where sin and cos swap).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace mppi::tb {

enum class NoiseCorner { kZeroState, kU1One, kRadiusMax, kQuadrant, kU1PowerOfTwo, kOctant, kLnBoundary };
std::string to_string(NoiseCorner c);

// U1 where an iteration of -2 ln U1 (x <- x (1 + 2^-i) while the product stays <= 1) meets its
// boundary exactly, the product 1.0, and where that boundary decides -2 ln U1: all of them in the
// paper profile's formats, found by formal/u1_sweep.py's sweep of every U1 (so in other formats
// these are ordinary draws). `shows`: bit `low` set when the first word (m1 - 1) 2^8 + low gives a
// noise sample that depends on the boundary too (the value of U2 decides whether the difference
// survives the rounding of R sin and R cos); u1_sweep.py checks this table against its sweep.
struct LnBoundary {
  uint32_t m1;
  int iteration;                 // i
  std::array<uint64_t, 4> shows;  // low bytes 0-63 in [0], ...
};
std::span<const LnBoundary> ln_iteration_boundaries();

// (The inverses of the mixing steps are in golden/noise.hpp.)
// The seed that makes trajectory k at noise step s draw `word` as its draw number `draw`
// (0-based: horizon step t draws 2t (a, giving m1) and 2t + 1 (b, giving m2)).
uint32_t seed_for_draw(uint32_t word, int draw, uint32_t step, uint32_t k);

// What one transaction's noise reaches: the first trajectory (in k order) at each corner.
struct NoiseCornerHits {
  std::optional<int> zero_state, u1_one, radius_max;  // trajectory k
  std::optional<int> quadrant;  // trajectory k with m2 on a quadrant boundary or just below one
  int quadrant_q = -1;          // 0..3: m2 = q 2^22; 4..7: m2 = (q - 3) 2^22 - 1
  std::optional<int> u1_power;  // trajectory k with m1 = 2^(24 - i), 0 < i < 24
  int u1_power_i = -1;          // i: U1 = 2^-i
  std::optional<int> octant;    // trajectory k with m2 = (2q + 1) 2^21
  int octant_q = -1;            // q
  std::optional<int> ln_boundary;  // trajectory k with m1 one of ln_iteration_boundaries()
  int ln_boundary_i = -1;          // its iteration i
};
NoiseCornerHits noise_corner_hits(uint32_t seed, uint32_t step, int K, int N);

}  // namespace mppi::tb
