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

// Stage 4's tail, after the exact sums (hls/kernel.cpp), in two modules the top level runs in
// turn (rtl_gen/ACCELERATOR.md, phase 5). Names "tail.*" and "tail_word.*".
// trace_tail, once per transaction:
//   in:  S (weight_sum)                      the summed weights
//   out: reciprocal (reciprocal_format)      1/S (hls::tail_reciprocal)
//        health (health_format)
// trace_tail_word, one word of the updated sequence per input (hls::updated_word), the 2N words
// streamed through it one per cycle: W normalise multiplies of the word's smoothing taps, their
// sum times 1/count, the add and the clamp.
//   in:  reciprocal                          1/S, from trace_tail
//        tap_0 .. tap_{W-1} (update)         the word's smoothing taps (hls::smoothing_taps)
//        count_reciprocal                    hls::smoothing_reciprocal of its step (only with smoothing)
//        u, lo, hi (control)                 the input word and its clamp limits
//   out: u_next (control)                    the updated word
Graph trace_tail(const hls::KernelParams& kp);
Graph trace_tail_word(const hls::KernelParams& kp);

}  // namespace mppi::rtl
