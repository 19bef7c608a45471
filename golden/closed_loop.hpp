// The closed-loop experiment of the paper: a plant (the bicycle in double) driven around a track
// by a controller, one solve per dt, until one lap (success) or a failure.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "golden/controller.hpp"
#include "golden/params.hpp"
#include "golden/track.hpp"

namespace mppi {

struct ClosedLoopOptions {
  double max_cross_track = 2.0;  // m: above this the run fails
  double time_factor = 1.5;      // fail when not done within time_factor * length / v_ref
  int record_steps = 0;          // keep the transactions of the first record_steps steps
  int max_steps = 0;             // stop (neither success nor failure) after this many; 0 = no limit
  uint32_t seed = 1;             // the noise seed of this run
};

struct ClosedLoopResult {
  std::string track;
  int start = 0;
  bool success = false;
  std::string failure;            // empty on success, else why
  int steps = 0;
  double lap_time = 0.0;          // s (time of the last step when failed)
  double mean_cross_track = 0.0;  // m, over all steps
  double max_cross_track = 0.0;   // m
  double compute_mean_ms = 0.0, compute_p50_ms = 0.0, compute_p99_ms = 0.0;
  std::vector<Eigen::Vector2d> path;
  std::vector<Transaction> transactions;  // the first record_steps steps
  Counters counters;                      // the controller's, at the end of the run
};

// The seed of test (track t in 1.., start j): fixed, so recorded runs can be reproduced.
uint32_t test_seed(int track_number, int start);

ClosedLoopResult run_closed_loop(Controller& controller, const Track& track, int start, const Params& p,
                                 const ClosedLoopOptions& opt);

}  // namespace mppi
