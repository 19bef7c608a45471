#include "golden/experiment.hpp"

#include <algorithm>
#include <stdexcept>

namespace mppi {

std::vector<TestCase> experiment_cases(int tracks, int starts_per_track, int shard_index, int shard_count) {
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw std::invalid_argument("shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) +
                                ": need 0 <= I < N");
  std::vector<TestCase> cases;
  int i = 0;
  for (int t = 0; t < tracks; ++t)
    for (int s = 0; s < starts_per_track; ++s, ++i)
      if (i % shard_count == shard_index) cases.push_back({t, s});
  return cases;
}

ExperimentSummary summarise(const std::vector<ClosedLoopResult>& runs) {
  ExperimentSummary s;
  s.tests = static_cast<int>(runs.size());
  if (runs.empty()) return s;
  for (const auto& r : runs) {
    s.successes += r.success ? 1 : 0;
    s.mean_cross_track_cm += 100.0 * r.mean_cross_track;
    s.max_cross_track_cm = std::max(s.max_cross_track_cm, 100.0 * r.max_cross_track);
    s.compute_mean_ms += r.compute_mean_ms;
    s.compute_p99_ms = std::max(s.compute_p99_ms, r.compute_p99_ms);
    for (const auto& [name, value] : r.counters) {
      auto it = std::find_if(s.counters.begin(), s.counters.end(), [&](const auto& c) { return c.first == name; });
      if (it == s.counters.end()) s.counters.push_back({name, value});
      else it->second += value;
    }
  }
  s.success_rate = static_cast<double>(s.successes) / s.tests;
  s.mean_cross_track_cm /= s.tests;
  s.compute_mean_ms /= s.tests;
  return s;
}

std::vector<ClosedLoopResult> run_experiment(
    const std::vector<Track>& tracks, const std::vector<TestCase>& cases, const Params& p,
    const ControllerFactory& make_controller, const ClosedLoopOptions& base,
    const std::function<void(int, int, const ClosedLoopResult&)>& progress) {
  std::vector<ClosedLoopResult> runs;
  const int total = static_cast<int>(cases.size());
  for (const TestCase& c : cases) {
    ClosedLoopOptions opt = base;
    opt.seed = test_seed(c.track + 1, c.start);
    auto controller = make_controller(p);
    runs.push_back(run_closed_loop(*controller, tracks.at(static_cast<std::size_t>(c.track)), c.start, p, opt));
    if (progress) progress(static_cast<int>(runs.size()), total, runs.back());
  }
  return runs;
}

}  // namespace mppi
