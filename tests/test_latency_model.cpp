// The latency model of the designed top level: the phases add up, G covers the loop depths,
// more lanes give fewer cycles, a bad lane count is rejected, and a long smoothing window's fill
// delays the tail in the emitted count.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>

#include "hls/kernel_params.hpp"
#include "rtl_gen/codegen/accelerator.hpp"
#include "rtl_gen/schedule/latency_model.hpp"

using namespace mppi::rtl;

TEST(LatencyModel, PhasesAtHandComputedDepths) {
  const ModuleDepths d{6, 27, 22, 12, 18, 9};
  const LatencyModel m = predict_latency(512, 16, 4, d);
  EXPECT_EQ(m.G, 32);  // the smallest G >= 27 that divides K / P = 128 wastes no slot
  EXPECT_EQ(m.groups, 4);
  EXPECT_EQ(m.load, 2);  // the loops start with the load (L_seed + L_noise >= 5)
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
  EXPECT_EQ(predict_latency(512, 16, 4, d).load, 2 + 2);  // L_seed + L_noise = 3, two short of 5
}

// The running minimum's tree: two compare levels per register, the last with j_min's compare; the
// weighting waits only from the second register on (P > 8).
TEST(LatencyModel, TheRunningMinimumWaitsOnlyBeyondEightLanes) {
  const int registers[] = {0, 0, 0, 1, 1, 1, 1, 1, 1, 2};  // P = 0 .. 9
  for (int P = 1; P <= 9; ++P) EXPECT_EQ(running_minimum_registers(P), registers[P]) << "P = " << P;
  EXPECT_EQ(running_minimum_registers(16), 2);
  EXPECT_EQ(running_minimum_registers(17), 2);
  EXPECT_EQ(running_minimum_registers(64), 3);
  // Which levels: the last cycle holds one level (and the compare with j_min), two per register before it.
  EXPECT_TRUE(running_minimum_registered(4, 1));
  EXPECT_FALSE(running_minimum_registered(4, 2));
  EXPECT_FALSE(running_minimum_registered(2, 1));
  for (int k = 1; k <= 4; ++k) EXPECT_EQ(running_minimum_registered(16, k), k == 1 || k == 3) << "level " << k;
  EXPECT_EQ(weighting_wait(8), 0);
  EXPECT_EQ(weighting_wait(16), 1);
  EXPECT_EQ(weighting_wait(64), 2);
  const ModuleDepths d{12, 42, 41, 16, 13, 15};
  EXPECT_EQ(predict_latency(512, 16, 16, d).weighting - predict_latency(512, 16, 8, d).weighting,
            (512 / 16 - 512 / 8) / 2 + 1 + 1);  // half the readers' trajectories, one tree level, the wait
}

// The lane sums' fill (rtl_gen/ACCELERATOR.md, phase 5: 2W - 2 floor(W/2) + ceil(log4(P R))
// shifts) hides behind 1/S at W = 10; at W = 25 it is longer, and the tail's in_valid waits for
// it: the emitted count has max(L_tail + 1, L_fill), and nothing else moves. (A regression of
// such a design, W = 25 at ci: mppi regress --random-set smoothing_window=25, bit-exact.)
TEST(LatencyModel, ALongSmoothingWindowDelaysTheTailByTheLaneSumsFill) {
  mppi::hls::KernelParams kp;
  kp.K = 64;
  kp.N = 8;
  kp.P = 2;  // K / P even: two readers per lane, P R = 4 terms, one adder level
  kp.fmt = mppi::hls::make_formats({});
  const auto fill = [](int W) { return 2 * W - 2 * (W / 2) + 1; };
  const auto rest = [&](int W) {
    kp.smoothing_window = W;
    kp.validate();
    const AcceleratorBuild b = build_accelerator(kp, 5.0);
    return std::make_tuple(b.cycles - std::max<long long>(b.depths.tail + 1, fill(W)) - b.depths.tail_word, b.depths.tail,
                           b.verilog.find("fill >= ") != std::string::npos);
  };
  const auto [rest10, tail10, waits10] = rest(10);
  const auto [rest25, tail25, waits25] = rest(25);
  EXPECT_LE(fill(10), tail10 + 1);
  EXPECT_GT(fill(25), tail25 + 1);
  EXPECT_FALSE(waits10);
  EXPECT_TRUE(waits25) << "the tail's in_valid waits for the fill";
  EXPECT_EQ(rest25, rest10);
}
