// Everything the kernel needs to know about one configuration: sizes, the model's constants,
// and the fixed-point formats and iteration counts. hls/ depends on nothing else in the project,
// so this is its own struct; the testbench fills it from the golden parameters.
#pragma once

#include <array>
#include <cstdint>

#include "hls/fixed.hpp"

namespace mppi::hls {

inline constexpr double kTwoPiD = 6.283185307179586476925286766559;

// Every format of the kernel. Made by make_formats() from a few per-class knobs, so the
// precision sweep and the default are one mechanism.
struct KernelFormats {
  Format pos, yaw, vel;  // state: x, y in m; yaw in turns (wraps modulo 1 turn); v in m/s
  Format control;        // u, u + w before the clamp
  Format noise;          // sigma * R sin / cos
  Format unit;           // R sin, R cos, sin/cos of yaw and steer, tan of steer
  Format radius;         // R = sqrt(-2 ln U1) in [0, 5.77]
  Format cost;           // per-trajectory cost accumulator
  Format weight;         // exp(-(J - Jmin)/lambda) in (0, 1]
  Format weight_sum;     // sum over K of the weights (exact: same fraction bits as weight)
  Format update;         // sum_k e_k w_t^(k) and du_t (exact sums)
  int cordic_iterations = 0, ln_iterations = 0, exp_iterations = 0;
};

// The knobs: fraction bits per signal class and the CORDIC iteration count. Integer bits follow
// the physical ranges: positions +-512 m, speed +-32 m/s, controls and noise +-16 (|w| < 8.2),
// costs +-2^23, K * |w| < 2^15 for the update sums. The defaults are the smallest values of
// `mppi precision` that keep the closed loop within 5% of golden's error with no lower success
// (hls/README.md, "Precision"), confirmed together on all 55 tests.
struct FormatKnobs {
  int state_f = 8;     // pos, vel; yaw gets state_f + 2 fraction bits of a turn
  int control_f = 14;  // control, noise; unit-range values and R get control_f + 1
  int cost_f = 8;
  int weight_f = 12;   // weight, weight sum; the update sums get weight_f + 6
  int cordic = 8;      // CORDIC iterations; ln and exp iteration counts follow control_f, weight_f
  friend bool operator==(const FormatKnobs&, const FormatKnobs&) = default;
};

// A generous precision point (about 2^-16 everywhere): at it the kernel's algorithm is checked
// against golden with a tight tolerance, which the small default formats cannot give.
inline constexpr FormatKnobs kReferenceKnobs{16, 16, 16, 24, 18};

KernelFormats make_formats(const FormatKnobs& k);

enum class KernelSmoothing : uint8_t { kNone, kMovingAverage };

struct KernelParams {
  int K = 512;
  int N = 16;
  int P = 4;  // rollout lanes: must divide K; results do not depend on it
  double dt = 0.04;
  double wheelbase = 2.5;
  double steer_max = 0.523;
  double accel_max = 2.0;
  double lambda = 100.0;
  double exp_clamp = 20.0;
  std::array<double, 2> sigma{0.27386127875258304, 1.4142135623730951};  // standard deviations
  std::array<double, 4> Q{50, 50, 1, 20};
  std::array<double, 4> Qf{50, 50, 1, 20};
  bool control_cost_gamma = true;             // gamma u^T Sigma^-1 v, else v^T R v
  std::array<double, 2> gamma_over_var{2.0 / 0.075, 2.0 / 2.0};  // gamma / Sigma_ii
  std::array<double, 2> R{1.0, 0.1};
  KernelSmoothing smoothing = KernelSmoothing::kMovingAverage;
  int smoothing_window = 10;
  KernelFormats fmt = make_formats(FormatKnobs{});

  // Throws std::invalid_argument naming the parameter (K % P != 0, N = 0, lambda <= 0, ...).
  void validate() const;
};

// The tracking weights of step t (x, y, yaw, v): Qf at the last step, Q before it, with the yaw
// weight in 1/turn^2 (the kernel's yaw is in turns: 1/rad^2 x (2 pi)^2). The one definition the
// kernel, the generated top level and the accuracy bounds use.
inline std::array<double, 4> step_weights(const KernelParams& kp, int t) {
  std::array<double, 4> q = t == kp.N - 1 ? kp.Qf : kp.Q;
  q[2] *= kTwoPiD * kTwoPiD;
  return q;
}

}  // namespace mppi::hls
