// The paper's experiment: every track x 11 start points, one closed loop each.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "golden/closed_loop.hpp"

namespace mppi {

using ControllerFactory = std::function<std::unique_ptr<Controller>(const Params&)>;

struct TestCase {
  int track = 0;  // index into the track list
  int start = 0;  // 0..10
};

// All (track, start) pairs in order, optionally the shard I of N (I in [0, N)): test i goes to
// shard i mod N, so shards are balanced and their union is the whole set.
std::vector<TestCase> experiment_cases(int tracks, int starts_per_track, int shard_index = 0, int shard_count = 1);

struct ExperimentSummary {
  int tests = 0;
  int successes = 0;
  double success_rate = 0.0;
  double mean_cross_track_cm = 0.0;  // mean over tests of each run's mean cross-track error
  double max_cross_track_cm = 0.0;
  double compute_mean_ms = 0.0;      // mean over tests of per-step compute time
  double compute_p99_ms = 0.0;       // worst test's p99
  Counters counters;                 // summed over the tests, by name
};
ExperimentSummary summarise(const std::vector<ClosedLoopResult>& runs);

// Runs the cases one after another (each solve is itself parallel); `progress` is called after
// each test with (done, total, result).
std::vector<ClosedLoopResult> run_experiment(
    const std::vector<Track>& tracks, const std::vector<TestCase>& cases, const Params& p,
    const ControllerFactory& make_controller, const ClosedLoopOptions& base,
    const std::function<void(int, int, const ClosedLoopResult&)>& progress = {});

}  // namespace mppi
