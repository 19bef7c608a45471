// The kernel's top level: one control-step transaction in, its outputs out, for any K, N and
// lane count P. This is the C simulation the RTL is compared with bit for bit (T = Fixed), and
// the same algorithm without quantisation (T = double).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hls/fixed.hpp"
#include "hls/kernel_params.hpp"

namespace mppi::hls {

// A transaction's inputs as the accelerator receives them: raw integers in the kernel formats.
struct KernelInput {
  std::array<int64_t, 4> x0{};  // x, y (pos), yaw (turns, yaw format), v (vel)
  std::vector<int64_t> u;       // 2N: (steer, accel) per step, control format
  std::vector<int64_t> xref;    // 4N: (x, y, yaw turns, v) per step
  uint32_t seed = 0;
  uint32_t step = 0;            // noise step (control step * iterations + iteration)
};

// Quantises a transaction given in physical units (yaw in radians, any value) to kernel inputs:
// round half up, saturate; yaw is converted to turns and wrapped. Shared by the C simulation
// and the RTL driver, so both see the same bits. Throws std::invalid_argument on a non-finite
// value or a wrong size, naming the field.
KernelInput quantise_input(const KernelParams& kp, const std::array<double, 4>& x0, const std::vector<double>& u,
                           const std::vector<double>& xref, uint32_t seed, uint32_t step);

struct KernelOutput {
  std::vector<int64_t> u_next;  // 2N, control format: updated sequence shifted left, last held
  std::array<int64_t, 2> u0{};  // applied control, control format
  int64_t j_min = 0;            // cost format
  int64_t weight_sum = 0;       // weight_sum format
  int64_t health = 0;           // weight_sum / K, health format
  SaturationCounters saturation;
  // Observations for coverage (not outputs of the accelerator).
  int k_min = 0;        // the first trajectory with the smallest cost (its lane: k_min mod P)
  int exp_clamped = 0;  // trajectories whose (J - Jmin) / lambda reached exp_clamp (approximately:
                        // compared as J - Jmin >= exp_clamp * lambda in the cost format)
  std::vector<int64_t> acc;  // 2N, update format: the weighted noise sums updated_sequence() reads

  // Physical values of the above.
  std::vector<double> u_next_value(const KernelParams& kp) const;
  std::array<double, 2> u0_value(const KernelParams& kp) const;
  double j_min_value(const KernelParams& kp) const;
  double weight_sum_value(const KernelParams& kp) const;
  double health_value(const KernelParams& kp) const;
};

// The bit-accurate C simulation.
KernelOutput run_kernel_fixed(const KernelParams& kp, const KernelInput& in);

// Trajectory k's states after each horizon step as the C simulation rolls it out, in physical
// units (x, y, yaw in radians, v): a reference made of them is tracked exactly by trajectory k.
std::vector<std::array<double, 4>> trajectory_path_fixed(const KernelParams& kp, const KernelInput& in, int k);

// The same algorithm in double (inputs taken at their quantised values); outputs in physical
// units, in the same layout.
struct KernelOutputDouble {
  std::vector<double> u_next;
  std::array<double, 2> u0{};
  double j_min = 0, weight_sum = 0, health = 0;
};
KernelOutputDouble run_kernel_double(const KernelParams& kp, const KernelInput& in);

}  // namespace mppi::hls
