#include "apps/testbench/random_transactions.hpp"

#include <cmath>
#include <random>

#include "golden/mppi_solver.hpp"

namespace mppi::tb {

RandomTransactions random_transactions(const Params& p, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto pick = [&](std::initializer_list<double> v) { return *(v.begin() + static_cast<long>(rng() % v.size())); };
  const double pi = 3.14159265358979323846;
  RandomTransactions r;
  vectors::TransactionFile& f = r.file;
  f.profile = "random";
  f.params = p;
  f.track = "random_s" + std::to_string(seed);
  MppiSolver golden(p);
  // The tolerance's domain: speed such that v dt <= 0.25 m over the whole horizon.
  const double v_domain = 0.25 / p.dt - p.accel_max * p.N * p.dt;
  for (int n = 0; n < count; ++n) {
    const bool stress = n % 2 == 1;
    StepInput in;
    // Anywhere on the map; stress cases now and then near the edge of the +-512 m position
    // format (rollouts and reference run past it: the state saturates).
    const bool edge = stress && rng() % 3 == 0;
    const double v0 = stress ? pick({U(0, 2), U(6, 12), U(12, 20)}) : U(0, v_domain);
    in.x0 << (edge ? pick({-1.0, 1.0}) * U(500, 508) : U(-300, 300)), U(-300, 300), U(-pi, pi), v0;
    // The warm start: inside the limits, sometimes pinned at one of them.
    in.u.resize(p.N, 2);
    const int pinned = static_cast<int>(rng() % 4);  // 0: free, 1: steer pinned, 2: accel pinned, 3: both
    const double s_pin = pick({-1.0, 1.0}), a_pin = pick({-1.0, 1.0});
    for (int t = 0; t < p.N; ++t) {
      in.u(t, 0) = (pinned & 1 ? s_pin : U(-1, 1)) * p.steer_max;
      in.u(t, 1) = (pinned & 2 ? a_pin : U(-1, 1)) * p.accel_max;
    }
    // A reference ahead along the heading with a lateral offset and a heading error: within
    // about 1 m in the domain; up to 6 m and 0.8 rad (steering saturates, most weights at the
    // exponent clamp) in stress cases.
    const double lateral = (stress ? pick({0.5, 2.0, 6.0}) : pick({0.1, 0.5, 0.9})) * U(-1, 1);
    const double heading = (stress ? pick({0.2, 0.8}) : pick({0.02, 0.1})) * U(-1, 1);
    const double v_ref = stress ? std::max(0.0, v0 + U(-4, 4)) : U(0, v_domain);
    // The reference curves (radius down to 12 m, as on the tracks), so each step's reference
    // yaw differs from the next one's: a reference read from the wrong step must show.
    const double curvature = pick({0.0, 1.0 / 40, 1.0 / 12}) * pick({-1.0, 1.0});
    in.xref.resize(p.N, 4);
    double x = in.x0[0] - lateral * std::sin(in.x0[2] + heading), y = in.x0[1] + lateral * std::cos(in.x0[2] + heading);
    double yaw = in.x0[2] + heading;
    for (int t = 0; t < p.N; ++t) {
      const double ds = v_ref * p.dt;
      x += ds * std::cos(yaw + 0.5 * curvature * ds);
      y += ds * std::sin(yaw + 0.5 * curvature * ds);
      yaw += curvature * ds;
      in.xref(t, 0) = x;
      in.xref(t, 1) = y;
      in.xref(t, 2) = yaw;
      in.xref(t, 3) = v_ref;
    }
    in.seed = static_cast<uint32_t>(rng());
    in.step = static_cast<uint32_t>(rng());  // the full 32-bit range (a lap's steps stay below 2^17)
    if (stress && rng() % 3 == 0) {
      // Every input drawn from the full range of its format (hls/kernel_params.hpp: positions
      // +-512 m, speed +-32 m/s, controls +-16, any yaw): far beyond any plausible step.
      auto full = [&](double range) { return U(-range, range); };
      in.x0 << full(511.9), full(511.9), full(pi), full(31.9);
      for (int t = 0; t < p.N; ++t) {
        in.u.row(t) << full(15.99), full(15.99);
        in.xref.row(t) << full(511.9), full(511.9), full(pi), full(31.9);
      }
    }
    f.transactions.push_back({in, golden.solve(in)});
    r.in_domain.push_back(!stress);
  }
  return r;
}

}  // namespace mppi::tb
