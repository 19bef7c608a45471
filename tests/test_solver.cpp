// The golden solver: weights, update, determinism across thread counts and paths.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "golden/dynamics.hpp"
#include "golden/mppi_solver.hpp"
#include "golden/noise.hpp"

using namespace mppi;

namespace {

StepInput straight_input(const Params& p, double y_offset) {
  StepInput in;
  in.x0 << 0.0, y_offset, 0.0, 5.0;
  in.u = ControlSeq::Zero(p.N, 2);
  in.xref.resize(p.N, 4);
  for (int t = 0; t < p.N; ++t) in.xref.row(t) << 5.0 * p.dt * (t + 1), 0.0, 0.0, 5.0;
  in.seed = 42;
  in.step = 3;
  return in;
}

}  // namespace

TEST(Solver, DeterministicAcrossThreadCountsAndPaths) {
  const Params p = profile("paper");
  const StepInput in = straight_input(p, 0.7);
  MppiSolver scalar(p, MppiSolver::Path::kScalar);
  const StepOutput ref = scalar.solve(in);
  for (int threads : {1, 2, 3, 8}) {
    omp_set_num_threads(threads);
    MppiSolver s(p);
    const StepOutput out = s.solve(in);
    EXPECT_EQ(out.u_next, ref.u_next) << threads << " threads";
    EXPECT_EQ(out.u0, ref.u0);
    EXPECT_EQ(out.j_min, ref.j_min);
    EXPECT_EQ(out.weight_sum, ref.weight_sum);
    EXPECT_EQ(s.costs(), scalar.costs());
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(Solver, SteersTowardTheReference) {
  // Left of a straight reference (y > 0): the update must steer right (negative delta).
  const Params p = profile("paper");
  MppiSolver s(p);
  const StepOutput left = s.solve(straight_input(p, 1.0));
  EXPECT_LT(left.u0[0], 0.0);
  const StepOutput right = s.solve(straight_input(p, -1.0));
  EXPECT_GT(right.u0[0], 0.0);
}

TEST(Solver, WeightsNormaliseAndFavourLowCost) {
  const Params p = profile("ci");
  MppiSolver s(p);
  const StepOutput out = s.solve(straight_input(p, 0.5));
  const auto& J = s.costs();
  const double jmin = *std::min_element(J.begin(), J.end());
  EXPECT_EQ(out.j_min, jmin);
  double sum = 0.0;
  for (double j : J) sum += std::exp(std::max(-(j - jmin) / p.lambda, -p.exp_clamp));
  EXPECT_NEAR(out.weight_sum, sum, 1e-12 * sum);
  EXPECT_GE(out.weight_sum, 1.0);  // the best trajectory weighs exp(0)
  EXPECT_LE(out.weight_sum, p.K);
  EXPECT_DOUBLE_EQ(out.health, out.weight_sum / p.K);
  // Normalised weights sum to 1, and a lower cost never has a lower weight.
  std::vector<std::pair<double, double>> cost_weight;
  double norm = 0.0;
  for (double j : J) {
    const double a = std::exp(std::max(-(j - jmin) / p.lambda, -p.exp_clamp)) / out.weight_sum;
    norm += a;
    cost_weight.push_back({j, a});
  }
  EXPECT_NEAR(norm, 1.0, 1e-12);
  std::sort(cost_weight.begin(), cost_weight.end());
  for (std::size_t i = 1; i < cost_weight.size(); ++i) EXPECT_LE(cost_weight[i].second, cost_weight[i - 1].second);
  EXPECT_GT(cost_weight.front().second, cost_weight.back().second);
}

TEST(Solver, UpdateIsTheBestTrajectorysNoiseWhenLambdaIsTiny) {
  // With smoothing off and a tiny lambda every other exponent clamps at -exp_clamp: the weight
  // sum is 1 + (K-1) e^-20 and the update is the best trajectory's noise (to ~K e^-20).
  Params p = profile("ci");
  p.lambda = 1e-6;
  p.smoothing = Smoothing::kNone;
  p.sigma_var = {0.0004, 0.0004};  // small noise: no sample reaches the limits
  MppiSolver s(p);
  const StepInput in = straight_input(p, 0.5);
  const StepOutput out = s.solve(in);
  EXPECT_NEAR(out.weight_sum, 1.0 + (p.K - 1) * std::exp(-p.exp_clamp), 1e-13);  // K roundings of a sum ~1
  const auto& J = s.costs();
  const auto best = static_cast<uint32_t>(std::min_element(J.begin(), J.end()) - J.begin());
  uint32_t state = noise::trajectory_state(in.seed, in.step, best);
  ControlSeq expect(p.N, 2);
  for (int t = 0; t < p.N; ++t) {
    const noise::NormalPair g = noise::box_muller(noise::next_uniform_pair(state));
    expect.row(t) << in.u(t, 0) + p.sigma(0) * g.steer, in.u(t, 1) + p.sigma(1) * g.accel;
  }
  EXPECT_NEAR(out.u0[0], expect(0, 0), 1e-6);
  EXPECT_NEAR(out.u0[1], expect(0, 1), 1e-6);
  for (int t = 0; t + 1 < p.N; ++t) {
    EXPECT_NEAR(out.u_next(t, 0), expect(t + 1, 0), 1e-6) << t;
    EXPECT_NEAR(out.u_next(t, 1), expect(t + 1, 1), 1e-6) << t;
  }
  EXPECT_EQ(out.u_next.row(p.N - 1), out.u_next.row(p.N - 2));  // last value held
}

TEST(Solver, MultipleIterationsDifferFromOne) {
  Params p = profile("ci");
  MppiSolver one(p);
  p.iterations = 3;
  MppiSolver three(p);
  const StepInput in = straight_input(p, 0.8);
  EXPECT_NE(one.solve(in).u0, three.solve(in).u0);
}

TEST(Solver, OutputsWithinLimits) {
  const Params p = profile("paper");
  MppiSolver s(p);
  StepInput in = straight_input(p, 1.9);
  in.u = ControlSeq::Constant(p.N, 2, 5.0);  // far outside the limits
  const StepOutput out = s.solve(in);
  EXPECT_LE(std::abs(out.u0[0]), p.steer_max);
  EXPECT_LE(std::abs(out.u0[1]), p.accel_max);
  EXPECT_LE(out.u_next.col(0).cwiseAbs().maxCoeff(), p.steer_max);
  EXPECT_LE(out.u_next.col(1).cwiseAbs().maxCoeff(), p.accel_max);
}

TEST(Solver, RejectsBadInput) {
  const Params p = profile("ci");
  MppiSolver s(p);
  StepInput in = straight_input(p, 0.0);
  in.u.resize(p.N + 1, 2);
  in.u.setZero();
  EXPECT_THROW(s.solve(in), std::invalid_argument);
  in = straight_input(p, 0.0);
  in.xref(2, 1) = std::nan("");
  EXPECT_THROW(s.solve(in), std::invalid_argument);
  in = straight_input(p, 0.0);
  in.x0[3] = INFINITY;
  EXPECT_THROW(s.solve(in), std::invalid_argument);
}
