// The closed loop on a committed track, reference points, and the experiment's sharding.
#include <gtest/gtest.h>

#include <set>

#include "golden/closed_loop.hpp"
#include "golden/experiment.hpp"
#include "golden/mppi_solver.hpp"
#include "golden/reference.hpp"

using namespace mppi;

namespace {
Track committed_track(int n) {
  return load_track(std::string(MPPI_SOURCE_DIR) + "/vectors/tracks/track" + std::to_string(n) + ".csv");
}
}  // namespace

TEST(ClosedLoop, PaperProfileCompletesALap) {
  const Track track = committed_track(2);
  const Params p = profile("paper");
  MppiSolver solver(p);
  ClosedLoopOptions opt;
  opt.seed = test_seed(2, 7);
  opt.record_steps = 3;
  const ClosedLoopResult r = run_closed_loop(solver, track, 7, p, opt);
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_LT(r.mean_cross_track, 0.5);
  EXPECT_LE(r.max_cross_track, 2.0);
  // One lap at about v_ref, within the time limit.
  EXPECT_GT(r.lap_time, track.length() / (1.2 * p.v_ref));
  EXPECT_LT(r.lap_time, 1.5 * track.length() / p.v_ref);
  ASSERT_EQ(r.transactions.size(), 3u);
  EXPECT_EQ(r.transactions[2].in.step, 2u);
  EXPECT_EQ(r.transactions[1].in.u, r.transactions[0].out.u_next);  // warm start
  EXPECT_EQ(static_cast<int>(r.path.size()), r.steps + 1);
}

TEST(ClosedLoop, ReplayingARecordedStepReproducesItsOutputs) {
  const Track track = committed_track(1);
  const Params p = profile("ci");
  MppiSolver solver(p);
  ClosedLoopOptions opt;
  opt.record_steps = 5;
  opt.max_steps = 5;
  const ClosedLoopResult r = run_closed_loop(solver, track, 3, p, opt);
  ASSERT_EQ(r.transactions.size(), 5u);
  MppiSolver fresh(p);
  const StepOutput again = fresh.solve(r.transactions[4].in);
  EXPECT_EQ(again.u_next, r.transactions[4].out.u_next);
  EXPECT_EQ(again.j_min, r.transactions[4].out.j_min);
}

TEST(ClosedLoop, ReferencePointsFollowTheNominalRollout) {
  const Track track = committed_track(1);
  const Params p = profile("paper");
  const StartPoint sp = start_point(track, 5);
  State x0 = sp.state;
  x0[3] = 5.0;  // moving at v_ref: the nominal advances 0.2 m per step, under one waypoint
  const RefSeq ref = reference_points(track, x0, ControlSeq::Zero(p.N, 2), sp.index, p);
  ASSERT_EQ(ref.rows(), p.N);
  int prev = sp.index;
  for (int t = 0; t < p.N; ++t) {
    const int idx = nearest_waypoint(track, ref(t, 0), ref(t, 1), prev, 64);  // each row is a waypoint at or after the last
    EXPECT_EQ(track.wp[static_cast<std::size_t>(idx)], ref.row(t).transpose());
    prev = idx;
  }
  // 16 steps of 0.2 m along the heading: about 3.2 m, i.e. ~13 waypoints ahead.
  const int advance = track.wrap(prev - sp.index);
  EXPECT_GE(advance, 10);
  EXPECT_LE(advance, 16);
}

TEST(Experiment, ShardsPartitionTheTests) {
  const auto all = experiment_cases(5, 11);
  ASSERT_EQ(all.size(), 55u);
  std::set<std::pair<int, int>> seen;
  std::size_t total = 0;
  for (int i = 0; i < 4; ++i) {
    const auto shard = experiment_cases(5, 11, i, 4);
    total += shard.size();
    EXPECT_GE(shard.size(), 13u);
    for (const auto& c : shard) EXPECT_TRUE(seen.insert({c.track, c.start}).second);
  }
  EXPECT_EQ(total, 55u);
  EXPECT_THROW(experiment_cases(5, 11, 4, 4), std::invalid_argument);
  EXPECT_THROW(experiment_cases(5, 11, 0, 0), std::invalid_argument);
}

TEST(Experiment, SummaryAverages) {
  std::vector<ClosedLoopResult> runs(4);
  for (int i = 0; i < 4; ++i) {
    runs[i].success = i != 2;
    runs[i].mean_cross_track = 0.1 * (i + 1);
    runs[i].max_cross_track = 0.5;
    runs[i].compute_mean_ms = 2.0;
  }
  const ExperimentSummary s = summarise(runs);
  EXPECT_EQ(s.successes, 3);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.75);
  EXPECT_NEAR(s.mean_cross_track_cm, 25.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.max_cross_track_cm, 50.0);
}
