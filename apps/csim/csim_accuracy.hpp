// How far the kernel is from the golden model on recorded transactions (matched noise).
#pragma once

#include <cmath>
#include <vector>

#include "apps/csim/csim_controller.hpp"
#include "vectors/transaction_file.hpp"

namespace mppi {

struct CsimAccuracy {
  int transactions = 0;
  double max_du[2] = {0, 0};   // max |u_kernel - u_golden| over u_next and u0, per control (steer, accel)
  double mean_du[2] = {0, 0};  // mean of the same
  double max_dj = 0;           // max |Jmin_kernel - Jmin_golden|
  double max_dj_ratio = 0;     // max |Jmin_kernel - Jmin_golden| / Tolerance::j(Jmin_golden)
  hls::SaturationCounters saturation;  // summed over every transaction (fixed arithmetic only)
};

// The documented tolerance of the kernel against golden (hls/README.md, "Tolerance against
// golden"), from the formats and iteration counts. Per control i:
//   noise sample error     sigma_i (12 lsb_control + 6 * 2^-cordic)     (ln, sqrt, CORDIC, R <= 5.8)
//   weight perturbation    dJ / lambda * max|w_i|, dJ = N (2 Qmax * 1 m * dpos + 12 lsb_cost),
//                          dpos = 2 lsb_pos + 0.25 m * 2^-cordic per step, for the trajectories that
//                          carry weight (tracking error within 1 m); plus 4 lsb_weight
//   output rounding        8 lsb_control (update, smoothing, clamp)
// For Jmin (Cauchy-Schwarz over the N steps, state error at most delta = N dpos):
//   |dJ| <= 2 delta sqrt(N sum(Q) J) + N (sum(Q) delta^2 + 12 lsb_cost)
struct Tolerance {
  double du[2];          // per control
  double j_sqrt_coeff;   // 2 delta sqrt(N sum(Q))
  double j_const;        // N (sum(Q) delta^2 + 12 lsb_cost)
  double j(double J) const { return j_sqrt_coeff * std::sqrt(J > 0 ? J : 0.0) + j_const; }
};
Tolerance kernel_tolerance(const hls::KernelParams& kp);

// Runs every transaction of `files` through the kernel (OpenMP across transactions).
CsimAccuracy measure_accuracy(const std::vector<vectors::TransactionFile>& files, const Params& p,
                              const hls::KernelFormats& fmt, CsimController::Arithmetic arithmetic, int lanes = 4);

}  // namespace mppi
