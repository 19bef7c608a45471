#include "apps/testbench/directed_transactions.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/accel_transaction.hpp"
#include "apps/testbench/golden_check.hpp"
#include "apps/testbench/noise_corners.hpp"
#include "golden/mppi_solver.hpp"
#include "golden/noise.hpp"
#include "hls/kernel.hpp"
#include "hls/update_datapath.hpp"

namespace mppi::tb {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A car cruising at v along heading yaw0 from (x, y), its reference ahead with a lateral offset
// and a heading error; a gentle warm start.
StepInput cruise(const Params& p, double v, double lateral = 0.2, double heading = 0.02, double yaw0 = 0.3,
                 double x = 10.0, double y = -20.0) {
  StepInput in;
  in.x0 << x, y, yaw0, v;
  in.u.resize(p.N, 2);
  in.xref.resize(p.N, 4);
  const double yaw = yaw0 + heading;
  double rx = x - lateral * std::sin(yaw), ry = y + lateral * std::cos(yaw);
  for (int t = 0; t < p.N; ++t) {
    in.u(t, 0) = 0.05 * std::sin(0.4 * t);
    in.u(t, 1) = 0.2;
    rx += v * p.dt * std::cos(yaw);
    ry += v * p.dt * std::sin(yaw);
    in.xref.row(t) << rx, ry, yaw, v;
  }
  in.seed = 12345;
  in.step = 1;
  return in;
}

// Whether every one-LSB change (up or down) of the noise sample of the best trajectory at step t,
// steer or accel, changes the updated sequence: with that trajectory's weight 1.0 each moves
// acc_t by one noise LSB, and the tail (hls::updated_sequence, on the kernel's sums and S) is
// rerun with it.
bool update_shows_noise_lsb(const hls::KernelParams& kp, const hls::KernelInput& in, const hls::KernelOutput& out, int t) {
  const hls::KernelFormats& f = kp.fmt;
  std::vector<hls::Fixed> acc, u;
  for (int64_t a : out.acc) acc.push_back({a, f.update});
  for (int64_t v : in.u) u.push_back({v, f.control});
  const hls::Fixed S{out.weight_sum, f.weight_sum};
  auto raws = [](const std::vector<hls::Fixed>& v) {
    std::vector<int64_t> r;
    for (const hls::Fixed& x : v) r.push_back(x.raw);
    return r;
  };
  const std::vector<int64_t> base = raws(hls::updated_sequence(kp, acc, S, u));
  const int64_t lsb = int64_t{1} << (f.update.f - f.noise.f);
  for (int c = 0; c < 2; ++c)
    for (int64_t d : {-lsb, lsb}) {
      std::vector<hls::Fixed> changed = acc;
      changed[static_cast<std::size_t>(2 * t + c)].raw += d;
      if (raws(hls::updated_sequence(kp, changed, S, u)) == base) return false;
    }
  return true;
}

// One transaction as the C simulation and golden see it.
struct Run {
  hls::KernelOutput csim;
  AccelTransaction expected;  // the C simulation's outputs and golden's
  bool golden_ok = true;      // within tolerance, or not applicable (saturation)
};

class Maker {
 public:
  Maker(const Params& p, int P, int G) : p_(p), P_(P), G_(G), kp_(kernel_params(p, P)), golden_(p), check_(kp_) {}

  Run run(const StepInput& in) {
    Run r;
    AccelTransaction t;
    t.kp = std::make_shared<const hls::KernelParams>(kp_);
    t.in = kernel_input(kp_, in);
    t.golden = golden_.solve(in);
    r.expected = expected_by_csim(t, &r.csim);
    r.golden_ok = !check_(r.expected, r.expected).has_value();
    return r;
  }
  // The first candidate (knob by knob) whose run satisfies `want` and golden's tolerance; with
  // `screen`, only candidates whose C simulation alone passes it are run in full (golden too).
  void reach(DirectedTest& test, const std::string& what, const std::vector<double>& knobs,
             const std::function<StepInput(double)>& make, const std::function<bool(const Run&)>& want,
             const std::function<bool(const hls::KernelInput&, const hls::KernelOutput&)>& screen = nullptr) {
    for (double knob : knobs) {
      const StepInput in = make(knob);
      if (screen) {
        const hls::KernelInput kin = kernel_input(kp_, in);
        if (!screen(kin, hls::run_kernel_fixed(kp_, kin))) continue;
      }
      const Run r = run(in);
      if (want(r) && r.golden_ok) {
        test.file.transactions.push_back({in, *r.expected.golden});
        test.reaches.push_back(what);
        return;
      }
    }
    throw std::runtime_error("directed: no candidate reaches '" + what + "'");
  }

  const Params& p() const { return p_; }
  const hls::KernelParams& kp() const { return kp_; }
  int P() const { return P_; }
  int G() const { return G_; }
  int64_t cost_max() const { return (int64_t{1} << (kp_.fmt.cost.w - 1)) - 1; }

 private:
  Params p_;
  int P_, G_;
  hls::KernelParams kp_;
  MppiSolver golden_;
  GoldenCheck check_;
};

DirectedTest new_test(const Params& p, const std::string& name) {
  DirectedTest t;
  t.name = name;
  t.file.profile = "paper";
  t.file.params = p;
  t.file.track = name;
  t.file.start = 0;
  return t;
}

// Trajectory k's draw `draw` (0-based) under (seed, step).
uint32_t draw_of(uint32_t seed, uint32_t step, uint32_t k, int draw) {
  uint32_t s = noise::trajectory_state(seed, step, k);
  uint32_t w = 0;
  for (int i = 0; i <= draw; ++i) w = noise::xorshift32(s);
  return w;
}

// Places noise corners in every lane and in first, middle and last slots (trajectory
// k = lane + P (slot + G group)): one transaction per corner, its seed chosen so that the corner
// occurs in trajectory k, its noise step distinct per transaction.
class NoiseCornerPlacer {
 public:
  NoiseCornerPlacer(Maker& m, DirectedTest& test)
      : m_(m), test_(test), P_(m.P()), G_(m.G()), K_(m.p().K), N_(m.p().N),
        groups_(std::max(1, (K_ + P_ * G_ - 1) / (P_ * G_))) {}

  int count() const { return P_ + 2; }  // every lane, and the slots cycled
  int N() const { return N_; }
  // The i-th target of a corner: lanes in turn (shifted by the corner), slots first, last,
  // middle, second in turn, groups in turn.
  int trajectory(int i, int shift) const {
    const int lane = (i + shift) % P_;
    const int slots[] = {0, G_ - 1, G_ / 2, 1 % G_};
    const int slot = slots[(i + i / P_) % 4];
    int k = lane + P_ * (slot + G_ * (i % groups_));
    if (k >= K_) k = lane + P_ * slot;
    return std::min(k, K_ - 1);
  }
  uint32_t next_step() const { return 100u + 977u * static_cast<uint32_t>(index_); }
  std::string where(int k, int t) const {
    return "trajectory " + std::to_string(k) + " (lane " + std::to_string(k % P_) + ", slot " +
           std::to_string((k / P_) % G_) + ")" + (t >= 0 ? ", horizon step " + std::to_string(t) : std::string());
  }
  void add(const std::string& what, uint32_t step, uint32_t seed) {
    m_.reach(test_, what, {0.0}, [&](double) {
      StepInput in = cruise(m_.p(), 4.0, 0.2, 0.02, 0.3 + 0.1 * index_);
      in.seed = seed;
      in.step = step;
      return in;
    }, [](const Run&) { return true; });
    ++index_;
  }
  // Trajectory k's draw 2t made the first word (m1 - 1) 2^8 + low, low one of `lows`, and the
  // reference that trajectory's own path in the C simulation at 30 m/s (the speed format ends at
  // 32): it tracks exactly, so it is the best (weight 1.0) and the others' costs lie far above it
  // (S small). Taken when a one-LSB change of its noise sample at step t changes the updated
  // sequence whichever way it goes (update_shows_noise_lsb): then a design that changes that
  // sample changes an output.
  void add_best_draw(const std::string& what, int k, uint32_t m1, const std::array<uint64_t, 4>& lows) {
    std::vector<double> knobs;
    for (int low = 0; low < 256; ++low)
      if ((lows[static_cast<std::size_t>(low / 64)] >> (low % 64)) & 1u)
        for (int t = 0; t < N_; ++t) knobs.push_back(low * N_ + t);
    const uint32_t step = next_step();
    int t = 0;
    auto best_and_shows = [&](const hls::KernelInput& kin, const hls::KernelOutput& out) {
      return out.k_min == k && update_shows_noise_lsb(m_.kp(), kin, out, t);
    };
    m_.reach(test_, what + ": " + where(k, -1) + ", the best trajectory", knobs, [&](double knob) {
      const int low = static_cast<int>(knob) / N_;
      t = static_cast<int>(knob) % N_;
      StepInput in = cruise(m_.p(), 30.0, 0.0, 0.0, 0.3);
      in.step = step;
      in.seed = seed_for_draw(((m1 - 1u) << 8) | static_cast<uint32_t>(low), 2 * t, step, static_cast<uint32_t>(k));
      const auto path = hls::trajectory_path_fixed(m_.kp(), kernel_input(m_.kp(), in), k);
      for (int i = 0; i < N_; ++i) {
        const std::array<double, 4>& x = path[static_cast<std::size_t>(i)];
        in.xref.row(i) << x[0], x[1], x[2], x[3];  // the yaw format keeps it in [-pi, pi)
      }
      return in;
    }, [&](const Run&) { return true; }, best_and_shows);
    test_.reaches.back() += ", horizon step " + std::to_string(t);
    ++index_;
  }
  // Trajectory k's draw `draw` (2t: a, giving m1; 2t + 1: b, giving m2) made `word`, checked.
  void add_draw(const std::string& what, int k, int t, int draw, uint32_t word) {
    const uint32_t step = next_step();
    const uint32_t seed = seed_for_draw(word, draw, step, static_cast<uint32_t>(k));
    if (draw_of(seed, step, static_cast<uint32_t>(k), draw) != word) throw std::runtime_error("directed: not reached: " + what);
    add(what + ": " + where(k, t), step, seed);
  }

 private:
  Maker& m_;
  DirectedTest& test_;
  const int P_, G_, K_, N_, groups_;
  int index_ = 0;
};

// The zero-state replacement of the seeding.
void zero_state_corners(NoiseCornerPlacer& c) {
  for (int i = 0; i < c.count(); ++i) {
    const int k = c.trajectory(i, 0);
    const uint32_t step = c.next_step();
    const uint32_t seed = noise::seed_for_zero_state(step, static_cast<uint32_t>(k));
    if (noise::trajectory_state(seed, step, static_cast<uint32_t>(k)) != noise::kZeroSeedReplacement)
      throw std::runtime_error("directed: zero state not reached");
    c.add("zero-state replacement: " + c.where(k, -1), step, seed);
  }
}

// U1 = 1 (R = 0) and U1 = 2^-24 (the largest radius).
void u1_end_corners(NoiseCornerPlacer& c) {
  for (int i = 0; i < c.count(); ++i)
    c.add_draw("U1 = 1 (m1 = 2^24, R = 0)", c.trajectory(i, 1), (i * 5) % c.N(), 2 * ((i * 5) % c.N()),
               0xFFFFFF00u | static_cast<uint32_t>(17 * i));
  for (int i = 0; i < c.count(); ++i) {
    const int t = (i * 3 + c.N() - 1) % c.N();
    c.add_draw("largest radius (m1 = 1, R = 5.768)", c.trajectory(i, 2), t, 2 * t, 1u + static_cast<uint32_t>(i * 37 % 255));
  }
}

// U2 on each quadrant boundary (m2 = q 2^22) and just below the next (q 2^22 + 2^22 - 1).
void quadrant_corners(NoiseCornerPlacer& c) {
  for (int i = 0; i < 8; ++i) {
    const int t = (i * 7) % c.N(), q = i % 4;
    const bool below = i >= 4;
    const uint32_t m2 = below ? (static_cast<uint32_t>(q + 1) << 22) - 1u : static_cast<uint32_t>(q) << 22;
    c.add_draw(std::string("U2 ") + (below ? "just below " : "on ") + "the quadrant boundary " +
                   std::to_string(below ? q + 1 : q) + "/4 (m2 = " + std::to_string(m2) + ")",
               c.trajectory(i, 3), t, 2 * t + 1, (m2 << 8) | static_cast<uint32_t>(5 + i));
  }
}

// U1 = 2^-i on the boundary of each normalising step of -2 ln U1 (U1 < 2^-1, 2^-2, 2^-4, 2^-8,
// 2^-16) and of a later one (2^-10: 2^-2 after the shift by 8); U2 on each octant boundary
// (m2 = (2q + 1) 2^21: the folded angle at 1/8 turn).
void power_and_octant_corners(NoiseCornerPlacer& c) {
  const int powers[] = {1, 2, 4, 8, 16, 10};
  for (int i = 0; i < c.count(); ++i) {
    const int t = (i * 5 + 3) % c.N(), e = powers[i % 6];
    const uint32_t m1 = 1u << (24 - e);
    c.add_draw("U1 = 2^-" + std::to_string(e) + " (m1 = 2^" + std::to_string(24 - e) + ")", c.trajectory(i, 1), t, 2 * t,
               ((m1 - 1u) << 8) | static_cast<uint32_t>(3 + i));
  }
  for (int i = 0; i < c.count(); ++i) {
    const int t = (i * 3 + 1) % c.N(), q = i % 4;
    const uint32_t m2 = static_cast<uint32_t>(2 * q + 1) << 21;
    c.add_draw("U2 on the octant boundary " + std::to_string(2 * q + 1) + "/8 (m2 = " + std::to_string(m2) + ")",
               c.trajectory(i, 2), t, 2 * t + 1, (m2 << 8) | static_cast<uint32_t>(9 + i));
  }
}

// U1 on each boundary of an iteration of -2 ln U1 that decides its value (noise_corners.hpp);
// where that shows in a noise sample, in the best trajectory, so that it shows in an output.
void ln_boundary_corners(NoiseCornerPlacer& c) {
  int i = 0;
  for (const LnBoundary& b : ln_iteration_boundaries()) {
    const std::string what =
        "U1 on the boundary of iteration " + std::to_string(b.iteration) + " of -2 ln U1 (m1 = " + std::to_string(b.m1) + ")";
    const int t = (i * 7 + 2) % c.N();
    if (b.shows == std::array<uint64_t, 4>{})
      c.add_draw(what, c.trajectory(i, 3), t, 2 * t, ((b.m1 - 1u) << 8) | static_cast<uint32_t>(0x11 + i));
    else
      c.add_best_draw(what + ", its noise sample changed by the boundary", c.trajectory(i, 3), b.m1, b.shows);
    ++i;
  }
}

DirectedTest noise_test(Maker& m) {
  DirectedTest test = new_test(m.p(), "directed_noise");
  NoiseCornerPlacer c(m, test);
  zero_state_corners(c);
  u1_end_corners(c);
  quadrant_corners(c);
  power_and_octant_corners(c);
  ln_boundary_corners(c);
  return test;
}

DirectedTest values_test(Maker& m) {
  DirectedTest test = new_test(m.p(), "directed_values");
  const Params& p = m.p();
  const int K = p.K;
  auto sat = [](const Run& r) { return r.expected.csim_saturations > 0; };
  auto share = [](const Run& r) { return r.csim.exp_clamped; };
  auto cruising = [&](double) { return cruise(p, 4.0); };
  // Standing on a stationary reference with a small steering warm start: the control term
  // gamma u^T Sigma^-1 v is negative for a trajectory whose noise opposes the warm start.
  auto standing = [&](double u) {
    StepInput in = cruise(p, 0.0, 0.0, 0.0, 0.3, 5.0, 5.0);
    for (int t = 0; t < p.N; ++t) {
      in.u.row(t) << u, 0.0;
      in.xref.row(t) << 5.0, 5.0, 0.3, 0.0;
    }
    return in;
  };
  m.reach(test, "a normal step (J_min positive)", {0}, cruising, [](const Run& r) { return r.csim.j_min > 0; });
  m.reach(test, "a negative J_min (standing car, stationary reference, small steering warm start; J_min falls)",
          {0.05, 0.03, 0.1, 0.02, 0.15}, standing, [](const Run& r) { return r.csim.j_min < 0; });
  m.reach(test, "J_min rising from the previous step (negative to positive)", {0}, cruising,
          [](const Run& r) { return r.csim.j_min > 0; });
  // Far from the reference (200 m in x and y; golden's J stays under the format's 1e9): every cost saturates, so all are equal, every
  // weight is 1.0 and S = K.
  auto far = [&](double d) {
    StepInput in = cruise(p, 4.0, 0.0, 0.0, 0.3, -d, -d);
    for (int t = 0; t < p.N; ++t) in.xref.row(t) << d, d, 0.3, 4.0;
    return in;
  };
  const int64_t jmax = m.cost_max();
  auto all_saturated = [&](const Run& r) {
    return r.csim.j_min == jmax && r.csim.weight_sum == (int64_t{K} << m.kp().fmt.weight_sum.f);
  };
  m.reach(test, "every cost saturated (all costs equal, every weight 1.0, S = K; J_min rising to the maximum)",
          {100, 120, 80}, far, all_saturated);
  m.reach(test, "every cost saturated again (J_min equal to the previous step's)", {110, 90}, far, all_saturated);
  // Cost spreads: a reference offset laterally at speed.
  auto offset = [&](double lateral) { return cruise(p, 6.0, lateral, 0.05); };
  std::vector<double> laterals;
  for (double d = 0.5; d <= 40.0; d *= 1.25) laterals.push_back(d);
  m.reach(test, "exponent clamp hit by under 10% of the trajectories", laterals, offset, [&](const Run& r) {
    return !sat(r) && share(r) >= 1 && share(r) <= K / 10;
  });
  m.reach(test, "exponent clamp hit by 10% to 50% of the trajectories", laterals, offset, [&](const Run& r) {
    return !sat(r) && share(r) > K / 10 && share(r) <= K / 2;
  });
  m.reach(test, "exponent clamp hit by over 50% of the trajectories", laterals, offset, [&](const Run& r) {
    return !sat(r) && share(r) > K / 2 && share(r) < K;
  });
  m.reach(test, "one trajectory far better than the rest (S < 2: the update is one trajectory's noise)", laterals,
          offset, [&](const Run& r) { return !sat(r) && (r.csim.weight_sum >> m.kp().fmt.weight_sum.f) == 1; });
  // Warm starts at, beyond and at the ends of the format's range, on both sides.
  auto controls = [&](double scale) {
    StepInput in = cruise(p, 4.0);
    for (int t = 0; t < p.N; ++t) {
      const double side = t % 2 == 0 ? 1.0 : -1.0;
      in.u.row(t) << side * scale * p.steer_max, -side * scale * p.accel_max;
    }
    return in;
  };
  auto any = [](const Run&) { return true; };
  m.reach(test, "warm start at both limits (steer and accel at +max and -max)", {1.0}, controls, any);
  m.reach(test, "warm start beyond both limits (1.5 x the limits)", {1.5}, controls, any);
  m.reach(test, "warm start at the ends of the control format (+-15.99)", {15.99 / p.steer_max}, [&](double) {
    StepInput in = cruise(p, 4.0);
    for (int t = 0; t < p.N; ++t) {
      const double side = t % 2 == 0 ? 1.0 : -1.0;
      in.u.row(t) << side * 15.99, -side * 15.99;
    }
    return in;
  }, any);
  // Yaw at the wrap: heading exactly pi with the reference just across it, and just above -pi
  // with the reference just below pi.
  m.reach(test, "yaw at the wrap: x0 yaw = pi, reference across it (-pi + 0.05)", {0}, [&](double) {
    return cruise(p, 4.0, 0.2, 0.05, kPi);
  }, any);
  m.reach(test, "yaw at the wrap: x0 yaw = -pi + 1e-3, reference across it (pi - 0.02)", {0}, [&](double) {
    return cruise(p, 4.0, 0.2, -0.021, -kPi + 1e-3);
  }, any);
  // A negative speed (the sign bit of x0's and the reference's velocity).
  m.reach(test, "rolling backwards: x0 v = -2 m/s, the reference moving backwards too", {0}, [&](double) {
    return cruise(p, -2.0);
  }, any);
  return test;
}

DirectedTest steps_test(Maker& m) {
  DirectedTest test = new_test(m.p(), "directed_steps");
  const uint32_t steps[] = {0u, (1u << 17) - 1u, 1u << 17, (1u << 24) - 1u, 1u << 24, 0x7FFFFFFFu, 0x80000000u,
                            0xFFFFFFFEu, 0xFFFFFFFFu};
  const uint32_t seeds[] = {0u, 0xFFFFFFFFu, 0x80000000u, 1u, 0x7FFFFFFFu, 0xDEADBEEFu, 2u, 0x075BCD15u, 0x5EED0013u};
  for (std::size_t i = 0; i < std::size(steps); ++i) {
    char what[128];
    std::snprintf(what, sizeof what, "noise step 0x%08X, seed 0x%08X", steps[i], seeds[i]);
    m.reach(test, what, {0}, [&](double) {
      StepInput in = cruise(m.p(), 4.0, 0.3, 0.03, -1.0 + 0.2 * static_cast<double>(i));
      in.step = steps[i];
      in.seed = seeds[i];
      return in;
    }, [](const Run&) { return true; });
  }
  return test;
}

}  // namespace

std::vector<DirectedTest> directed_tests(const Params& p, int P, int G) {
  if (P < 1 || G < 1) throw std::runtime_error("directed: the design's P and G must be known (P=" + std::to_string(P) +
                                               " G=" + std::to_string(G) + ")");
  Maker m(p, P, G);
  std::vector<DirectedTest> tests = {noise_test(m), values_test(m), steps_test(m)};
  for (const DirectedTest& t : tests)  // what the reader accepts (magnitudes, sizes)
    (void)vectors::parse_transactions(vectors::format_transactions(t.file), t.name + ".txt");
  return tests;
}

std::string directed_readme(const std::vector<DirectedTest>& tests, int P, int G) {
  std::ostringstream s;
  s << "# vectors/directed: directed transactions\n\n"
       "Written by `mppi directed --out vectors/directed` (apps/testbench/directed_transactions.hpp) for the\n"
       "paper design (P = "
    << P << " lanes, G = " << G
    << " slots per lane: trajectory k runs in lane k mod P, slot (k div P) mod G);\n"
       "regenerate after a change of the design's P or G, the noise or the parameters. The format is\n"
       "vectors/FORMAT.md's; the golden outputs are the golden solver's on the same inputs. `mppi regress` runs\n"
       "them with the recorded files by default (`--vectors`); saturating transactions are checked bit-exact\n"
       "only, the others also within golden's tolerance. Each transaction was checked, when made, to reach\n"
       "what it says (the noise streams, the C simulation's outputs and observations).\n";
  for (const DirectedTest& t : tests) {
    s << "\n## " << t.name << ".txt\n\n| txn | seed | step | reaches |\n|---|---|---|---|\n";
    for (std::size_t i = 0; i < t.reaches.size(); ++i)
      s << "| " << i << " | " << t.file.transactions[i].in.seed << " | " << t.file.transactions[i].in.step << " | "
        << t.reaches[i] << " |\n";
  }
  return s.str();
}

}  // namespace mppi::tb
