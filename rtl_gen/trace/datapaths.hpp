// The kernel's datapaths traced into graphs, for one configuration (formats, iteration counts
// and model constants are fixed at generation time). Each runs the hls datapath template with
// T = W = Sym. Ports below are in Graph::inputs() / outputs() order; formats are kp.fmt's.
#pragma once

#include "hls/kernel_params.hpp"
#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

// One noise_pair call (two xorshift32 words, Box-Muller), names "noise.*".
//   in:  state (u32.0)
//   out: state_next (u32.0), w_steer, w_accel (noise)
Graph trace_noise(const hls::KernelParams& kp);

// One rollout_step: the bicycle step and its stage cost, names "rollout.*".
//   in:  x, y (pos), yaw (yaw, turns), v (vel), cost (cost)      the lane state
//        u_steer, u_accel (control)                                step operands u[2]
//        ref_x, ref_y (pos), ref_yaw (yaw), ref_v (vel)            ref[4]
//        q_x, q_y, q_yaw, q_v (cost)                               q[4] (q_yaw in 1/turn^2)
//        w_steer, w_accel (noise)
//   out: x_next, y_next, yaw_next, v_next, cost_next (formats as the inputs)
Graph trace_rollout(const hls::KernelParams& kp);

// trajectory_weight, names "weight.*".
//   in:  J, Jmin (cost)
//   out: e (weight)
Graph trace_weight(const hls::KernelParams& kp);

// trajectory_state (the PRNG seeding of trajectory k at noise step `step`), names "seed.*".
//   in:  seed, step, k (u32.0)
//   out: state (u32.0)
Graph trace_seed(const hls::KernelParams& kp);

// Stage 4's tail, after the exact sums (hls/kernel.cpp): the reciprocal 1/S, the 2N normalise
// multiplies, the moving average, the clamped update and the shift, and health. Names "tail.*".
// Runs once per transaction in the top level (rtl_gen/ACCELERATOR.md).
//   in:  acc_0 .. acc_{2N-1} (update)       the summed e w_t, steer/accel interleaved
//        S (weight_sum)                      the summed weights
//        u_0 .. u_{2N-1} (control)           the input sequence, interleaved
//   out: u_next_0 .. u_next_{2N-1} (control) the updated sequence shifted by one step
//        u0_steer, u0_accel (control)        the control to apply now
//        health (health_format)
Graph trace_tail(const hls::KernelParams& kp);

}  // namespace mppi::rtl
