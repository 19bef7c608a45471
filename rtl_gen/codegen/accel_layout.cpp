// The top level's sizes (accel_layout.hpp) from the kernel parameters and the module depths.
#include <algorithm>
#include <stdexcept>

#include "hls/update_datapath.hpp"
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

Layout make_layout(const hls::KernelParams& kp, double period_ns, const ModuleDepths& depths, int G, int groups) {
  using hls::accel::bits_for;
  const hls::KernelFormats& f = kp.fmt;
  Layout l;
  l.kp = &kp;
  l.period_ns = period_ns;
  l.K = kp.K;
  l.N = kp.N;
  l.P = kp.P;
  l.per_lane = kp.K / kp.P;
  l.G = G;
  l.groups = groups;
  l.depths = depths;
  if (G < depths.noise || G < depths.rollout) throw std::logic_error("accelerator: G below a loop depth");
  l.loop_delay = depths.seed + depths.noise + depths.rollout;
  if (l.loop_delay < 2) throw std::logic_error("accelerator: datapath latencies too short");
  if (depths.seed + depths.noise < 1)  // the rp loop starts a cycle before the rollout loop
    throw std::logic_error("accelerator: the rollout loop's prefetch needs L_seed + L_noise >= 1");
  // The loops start while the load runs: the rollout's step t (slot 0) takes its first input at
  // load cycle loops_start + L_seed + L_noise + 1 + t G and reads x0 (readable from cycle 5),
  // u_t (2t + 3) and xref_t (4t + 5), these two one cycle earlier (the rp loop's prefetch), so
  // loops_start + L_seed + L_noise >= 5 and G >= 4 suffice.
  l.loops_start = loops_start(depths);
  if (G < 4) throw std::logic_error("accelerator: G < 4 would read a reference step before its load");
  if (depths.weight < 1) throw std::logic_error("accelerator: the noise row's read is issued L_weight - 1 cycles after its cost's");

  l.pos_w = f.pos.w;
  l.yaw_w = f.yaw.w;
  l.vel_w = f.vel.w;
  l.control_w = f.control.w;
  l.noise_w = f.noise.w;
  l.cost_w = f.cost.w;
  l.weight_w = f.weight.w;
  l.weight_sum_w = f.weight_sum.w;
  l.update_w = f.update.w;
  l.health_w = hls::health_format(f).w;
  l.reciprocal_w = hls::reciprocal_format(f).w;
  l.state_word_w = std::max({l.pos_w, l.yaw_w, l.vel_w});
  l.rollout_state_w = 2 * l.pos_w + l.yaw_w + l.vel_w + l.cost_w;

  const int N = l.N;
  l.u_address_w = bits_for(2 * N - 1);
  l.xref_address_w = bits_for(4 * N - 1);
  l.load_count_w = bits_for(4 * N);
  l.slot_w = bits_for(G - 1);
  l.step_w = bits_for(N - 1);
  l.trajectory_w = bits_for(static_cast<long long>(groups) * G);
  l.readers = weighting_readers(l.per_lane);
  l.reader_depth = l.per_lane / l.readers;
  l.weighting_end = weighting_end(l.per_lane, depths.weight);
  l.weighting_wait = weighting_wait(l.P);
  l.lane_address_w = bits_for(l.reader_depth - 1);
  l.weight_count_w = bits_for(l.weighting_end);
  l.write_count_w = bits_for(2 * N);
  l.tail_history = 2 * hls::smoothing_before(kp);
  l.tail_chain = 2 * hls::smoothing_taps(kp) - 1;
  for (int terms = l.P * l.readers; l.lane_word_stages == 0 || terms > 1; terms = (terms + 3) / 4) ++l.lane_word_stages;
  l.tail_fill = l.tail_chain - l.tail_history + l.lane_word_stages + 1;  // + the readers' out registers
  l.tail_delay = std::max(0, l.tail_fill - (depths.tail + 1));
  l.tail_fill_w = bits_for(l.tail_fill);
  // e * w exact (e unsigned, so one zero bit on top), then truncated to the update format as
  // mul(e, w, f.update) does (kTrunc; it cannot saturate: KernelParams::validate).
  l.product_w = l.weight_w + 1 + l.noise_w;
  l.product_shift = f.weight.f + f.noise.f - f.update.f;
  if (l.product_shift < 0 || l.product_w - l.product_shift > l.update_w)
    throw std::logic_error("accelerator: e * w does not fit the update format");
  l.interface_widths = {l.state_word_w, l.control_w, l.cost_w, l.weight_sum_w, l.health_w, N};
  return l;
}

}  // namespace mppi::rtl::accel
