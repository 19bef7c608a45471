// The latency model of the designed top level: the phases add up, G covers the loop depths,
// more lanes give fewer cycles, and a bad lane count is rejected.
#include <gtest/gtest.h>

#include "rtl_gen/schedule/latency_model.hpp"

using namespace mppi::rtl;

TEST(LatencyModel, PhasesAtHandComputedDepths) {
  const ModuleDepths d{6, 27, 22, 12, 18, 9};
  const LatencyModel m = predict_latency(512, 16, 4, d);
  EXPECT_EQ(m.G, 32);  // the smallest G >= 27 that divides K / P = 128 wastes no slot
  EXPECT_EQ(m.groups, 4);
  EXPECT_EQ(m.load, 2);  // the loops start with the load (L_seed + L_noise >= 4)
  EXPECT_EQ(m.rollout, 4 * 32 * 16 + 6 + 27 + 22);
  EXPECT_EQ(m.weighting, 128 / 2 + 12 + 2 + 2);  // two readers per lane, their sum, the tree
  EXPECT_EQ(m.update, 18 + 9 + 32 + 5);  // 1/S, then the 2N words through tail_word (ACCELERATOR.md)
  EXPECT_EQ(m.total, m.load + m.rollout + m.weighting + m.update);
  EXPECT_DOUBLE_EQ(m.target, 1.25 * 2048 + 160 + 200);
  EXPECT_LE(m.total, m.target);
}

TEST(LatencyModel, LanesScaleAndDepthLimitsUtilisation) {
  const ModuleDepths d{6, 27, 22, 12, 18};
  long long previous = 1LL << 60;
  for (int P : {1, 2, 4, 8}) {
    const LatencyModel m = predict_latency(512, 16, P, d);
    EXPECT_LT(m.total, previous) << P;
    EXPECT_GE(m.G, 27);
    previous = m.total;
  }
  // K / P below the loop depth: the lane cannot be filled (utilisation about K / (P L)).
  const LatencyModel thin = predict_latency(64, 16, 8, d);
  EXPECT_EQ(thin.G, 27);
  EXPECT_LT(thin.lane_utilisation, 8.0 / 27.0 + 0.01);
  EXPECT_THROW(predict_latency(512, 16, 3, d), std::invalid_argument);
}

TEST(LatencyModel, ShortSeedAndNoiseDelayTheLoopsUntilTheFirstWords) {
  const ModuleDepths d{1, 2, 22, 12, 18};
  EXPECT_EQ(predict_latency(512, 16, 4, d).load, 2 + 1);
}
