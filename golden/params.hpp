// MPPI parameters: one struct, named profiles, overrides by "key=value".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mppi {

enum class ControlCost {
  kReferenceGamma,  // gamma * u^T Sigma^-1 v per step (the reference HLS code; default)
  kPaperR,          // (u+w)^T R (u+w) per step (the paper's Eq. 3)
};

enum class Smoothing {
  kNone,
  kMovingAverage,   // centred window, edges renormalised (reference code)
  kSavitzkyGolay,   // 5-point quadratic SG, edge values replicated (MPPI-Generic's taps)
};

struct Params {
  // Sizes.
  int K = 512;  // sampled trajectories, at most 2^20
  int N = 16;   // horizon steps, at most 1024; K * N at most 2^24 (memory and time per step)

  // Vehicle (kinematic bicycle, REFERENCE.md section 2).
  double dt = 0.04;
  double wheelbase = 2.5;
  double steer_max = 0.523;  // |delta| limit, rad
  double accel_max = 2.0;    // |a| limit, m/s^2

  // Sampling and weighting.
  double lambda = 100.0;
  double alpha = 0.98;                        // gamma = lambda * (1 - alpha)
  std::array<double, 2> sigma_var{0.075, 2.0};  // Sigma = diag(steer, accel) variances
  double exp_clamp = 20.0;                    // exponent clamped to [-exp_clamp, exp_clamp]

  // Costs on (dx, dy, dyaw, dv).
  std::array<double, 4> Q{50.0, 50.0, 1.0, 20.0};
  std::array<double, 4> Qf{50.0, 50.0, 1.0, 20.0};
  std::array<double, 2> R{1.0, 0.1};  // used by ControlCost::kPaperR only
  ControlCost control_cost = ControlCost::kReferenceGamma;

  // Update.
  Smoothing smoothing = Smoothing::kMovingAverage;
  int smoothing_window = 10;
  int iterations = 1;  // MPPI iterations per control step

  // Reference points and track.
  int ref_window = 256;  // forward window of the nearest-waypoint search
  double v_ref = 5.0;

  // Noise seed (the per-test seed; the step index is separate).
  uint32_t seed = 1;

  double gamma() const { return lambda * (1.0 - alpha); }
  double sigma(int i) const;  // standard deviation of control i

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// Named profiles: "paper", "large", "ci". Throws std::invalid_argument on an unknown name.
Params profile(const std::string& name);
std::vector<std::string> profile_names();

// Sets one field from text ("K=128", "Q=50,50,1,20", "smoothing=sg").
// Throws std::invalid_argument naming the key on an unknown key or bad value.
void apply_override(Params& p, const std::string& assignment);

// Applies every non-blank, non-# line of a "key = value" file; errors name the file and line.
void apply_override_file(Params& p, const std::string& path);

// All fields as "key=value" lines, in a fixed order (round-trips through apply_override).
std::vector<std::string> to_assignments(const Params& p);

std::string to_string(ControlCost c);
std::string to_string(Smoothing s);

}  // namespace mppi
