// Known answers of vectors/NOISE.md and the statistics of the matched noise.
#include <gtest/gtest.h>

#include <cmath>

#include "golden/noise.hpp"

using namespace mppi::noise;

TEST(Noise, XorshiftKnownAnswers) {
  uint32_t s = 1;
  EXPECT_EQ(xorshift32(s), 0x00042021u);
  EXPECT_EQ(xorshift32(s), 0x04080601u);
  EXPECT_EQ(xorshift32(s), 0x9DCCA8C5u);
  EXPECT_EQ(xorshift32(s), 0x1255994Fu);
}

TEST(Noise, MixKnownAnswers) {
  EXPECT_EQ(fmix32(1u), 0x514E28B7u);
  EXPECT_EQ(fmix32(0xDEADBEEFu), 0x0DE5C6A9u);
  EXPECT_EQ(trajectory_state(0, 0, 0), 0x289CBB43u);
  EXPECT_EQ(trajectory_state(1, 0, 0), 0xE682D27Eu);
  EXPECT_EQ(trajectory_state(1, 0, 1), 0xE79B1315u);
  EXPECT_EQ(trajectory_state(1, 1, 0), 0x331923EBu);
  EXPECT_EQ(trajectory_state(0x5EED0013u, 7, 511), 0x85170208u);
  EXPECT_EQ(trajectory_state(123456789u, 0xFFFFFFFFu, 0xFFFFFFFFu), 0x6EE26A95u);
}

TEST(Noise, StateNeverZero) {
  // The zero replacement is the only way state0 can be produced from b == 0; check the guard
  // over a sweep and that the generator never reaches zero from a non-zero state.
  for (uint32_t k = 0; k < 100000; ++k) ASSERT_NE(trajectory_state(3, 5, k), 0u);
  uint32_t s = kZeroSeedReplacement;
  for (int i = 0; i < 100000; ++i) ASSERT_NE(xorshift32(s), 0u);
}

TEST(Noise, BoxMullerKnownAnswers) {
  struct Row {
    uint32_t seed, step, k;
    int t;
    uint32_t m1, m2;
    double steer, accel;
  };
  const Row rows[] = {
      {0, 0, 0, 0, 4285460, 10616080, -1.2238472207115603, -1.1098584307374444},
      {0, 0, 0, 1, 8199525, 14682533, -0.84535290921393469, 0.84691768095024},
      {1, 0, 0, 0, 2450640, 2913722, 1.7401835045997534, 0.90504502175374479},
      {1, 0, 0, 1, 16605284, 13801270, -0.12884875345888003, 0.063242657690285808},
      {1, 0, 1, 0, 3852237, 11046689, -1.439279820301296, -0.93338583274891673},
      {1, 1, 0, 0, 16510276, 2345757, 0.1378699912540528, 0.11432176780284356},
      {0x5EED0013u, 7, 511, 0, 13602853, 11144201, -0.55591423254804262, -0.33233088435030156},
      {0x5EED0013u, 7, 511, 1, 4990844, 13288725, -1.5031022882584593, 0.40683779876700377},
  };
  for (const Row& r : rows) {
    uint32_t s = trajectory_state(r.seed, r.step, r.k);
    UniformPair u{};
    for (int t = 0; t <= r.t; ++t) u = next_uniform_pair(s);
    EXPECT_EQ(u.m1, r.m1);
    EXPECT_EQ(u.m2, r.m2);
    const NormalPair g = box_muller(u);
    // libm's log/sin/cos are not correctly rounded on every platform: allow a few ulps.
    EXPECT_NEAR(g.steer, r.steer, 1e-14);
    EXPECT_NEAR(g.accel, r.accel, 1e-14);
  }
}

TEST(Noise, UniformRanges) {
  EXPECT_EQ(box_muller({16777216u, 0u}).steer, 0.0);
  EXPECT_NEAR(box_muller({1u, 4194304u}).steer, 5.7681075464035318, 1e-14);
  uint32_t s = trajectory_state(9, 9, 9);
  for (int i = 0; i < 200000; ++i) {
    const UniformPair u = next_uniform_pair(s);
    ASSERT_GE(u.m1, 1u);
    ASSERT_LE(u.m1, 1u << 24);
    ASSERT_LT(u.m2, 1u << 24);
  }
}

TEST(Noise, MatchedNoiseMomentsAcrossTrajectories) {
  // Mean ~0, variance ~1, no correlation between the pair, over 10^6 samples drawn the way the
  // solver draws them (many trajectories, a short horizon each).
  constexpr int kK = 62500, kN = 8;
  double sum_s = 0, sum_a = 0, sq_s = 0, sq_a = 0, cross = 0;
  for (int k = 0; k < kK; ++k) {
    uint32_t s = trajectory_state(0x5EED0001u, 3, static_cast<uint32_t>(k));
    for (int t = 0; t < kN; ++t) {
      const NormalPair g = box_muller(next_uniform_pair(s));
      sum_s += g.steer;
      sum_a += g.accel;
      sq_s += g.steer * g.steer;
      sq_a += g.accel * g.accel;
      cross += g.steer * g.accel;
    }
  }
  const double n = static_cast<double>(kK) * kN;
  // Standard error of the mean is 1/sqrt(n) = 0.001; of the variance sqrt(2/n) = 0.0014.
  EXPECT_NEAR(sum_s / n, 0.0, 0.005);
  EXPECT_NEAR(sum_a / n, 0.0, 0.005);
  EXPECT_NEAR(sq_s / n, 1.0, 0.007);
  EXPECT_NEAR(sq_a / n, 1.0, 0.007);
  EXPECT_NEAR(cross / n, 0.0, 0.005);
}
