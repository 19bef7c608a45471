#include "golden/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "golden/dynamics.hpp"
#include "golden/reference.hpp"

namespace mppi {
namespace {

// Progress search around the vehicle's index: a little behind (it may drift back while
// standing), far enough ahead for one plant step at any sane speed.
constexpr int kProgressBehind = 8;
constexpr int kProgressWindow = 72;
// Steps of one closed loop at most: 10^7 is over two days of simulated time at dt = 0.02 s.
constexpr double kMaxSteps = 1e7;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

uint32_t test_seed(int track_number, int start) {
  return 0x5EED0000u + static_cast<uint32_t>(track_number) * 16u + static_cast<uint32_t>(start);
}

ClosedLoopResult run_closed_loop(Controller& controller, const Track& track, int start, const Params& p,
                                 const ClosedLoopOptions& opt) {
  ClosedLoopResult r;
  r.track = track.name;
  r.start = start;
  const StartPoint sp = start_point(track, start);
  State x = sp.state;
  int idx = sp.index;
  long long progress = 0;  // waypoints advanced since the start
  const int n = track.size();
  const double t_max = opt.time_factor * track.length() / p.v_ref;
  // A tiny dt or v_ref would make the lap limit astronomically many steps: refuse, rather than run
  // (as good as hang) until the step counter overflows.
  const double steps_allowed = opt.max_steps > 0 ? std::min<double>(opt.max_steps, t_max / p.dt) : t_max / p.dt;
  if (!(steps_allowed <= kMaxSteps)) {
    char why[160];
    std::snprintf(why, sizeof why, "closed loop: a lap limit of %.3g s at dt = %.3g s is over %.0e steps "
                  "(parameter 'dt' or 'v_ref' too small)", t_max, p.dt, kMaxSteps);
    throw std::invalid_argument(why);
  }
  ControlSeq u = ControlSeq::Zero(p.N, 2);
  std::vector<double> compute_ms;
  double xte_sum = 0.0;
  r.path.push_back({x[0], x[1]});

  for (int step = 0;; ++step) {
    StepInput in;
    in.x0 = x;
    in.u = u;
    in.xref = reference_points(track, x, u, idx, p);
    in.seed = opt.seed;
    in.step = static_cast<uint32_t>(step);

    const auto t0 = std::chrono::steady_clock::now();
    StepOutput out = controller.solve(in);
    const auto t1 = std::chrono::steady_clock::now();
    compute_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (step < opt.record_steps) r.transactions.push_back({in, out});

    u = out.u_next;
    x = bicycle_step(x, clamp_control(out.u0, p), p);
    x[2] = wrap_2pi(x[2]);
    const int next = nearest_waypoint(track, x[0], x[1], track.wrap(idx - kProgressBehind), kProgressWindow);
    long long delta = next - idx;
    if (delta > n / 2) delta -= n;
    if (delta < -n / 2) delta += n;
    progress += delta;
    idx = next;

    const double xte = cross_track_error(track, x[0], x[1], idx);
    xte_sum += xte;
    r.max_cross_track = std::max(r.max_cross_track, xte);
    r.path.push_back({x[0], x[1]});
    r.steps = step + 1;
    r.lap_time = r.steps * p.dt;

    if (!std::isfinite(xte) || xte > opt.max_cross_track) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "cross-track error %.2f m > %.2f m at t = %.2f s", xte, opt.max_cross_track,
                    r.lap_time);
      r.failure = buf;
      break;
    }
    if (progress >= n) {
      r.success = true;
      break;
    }
    if (opt.max_steps > 0 && r.steps >= opt.max_steps) {
      r.failure = "stopped after " + std::to_string(r.steps) + " steps";
      break;
    }
    if (r.lap_time > t_max) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "lap not done within %.1f s (%.0f%% of the lap)", t_max,
                    100.0 * static_cast<double>(progress) / n);
      r.failure = buf;
      break;
    }
  }
  r.counters = controller.counters();
  r.mean_cross_track = xte_sum / r.steps;
  double sum = 0.0;
  for (double c : compute_ms) sum += c;
  r.compute_mean_ms = sum / static_cast<double>(compute_ms.size());
  r.compute_p50_ms = percentile(compute_ms, 0.50);
  r.compute_p99_ms = percentile(compute_ms, 0.99);
  return r;
}

}  // namespace mppi
