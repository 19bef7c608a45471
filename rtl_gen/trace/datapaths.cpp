#include "rtl_gen/trace/datapaths.hpp"

#include <optional>
#include <string>
#include <vector>

#include "hls/noise_datapath.hpp"
#include "hls/rollout_datapath.hpp"
#include "hls/update_datapath.hpp"
#include "rtl_gen/trace/sym.hpp"

namespace mppi::rtl {

Graph trace_noise(const hls::KernelParams& kp) {
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "noise");
    Sym state = input("state", hls::kWord);
    Sym w_steer, w_accel;
    hls::noise_pair<Sym, Sym>(state, kp, w_steer, w_accel);
    output("state_next", state);
    output("w_steer", w_steer);
    output("w_accel", w_accel);
  }
  return g;
}

Graph trace_rollout(const hls::KernelParams& kp) {
  const hls::KernelFormats& f = kp.fmt;
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "rollout");
    hls::LaneState<Sym> s;
    s.x = input("x", f.pos);
    s.y = input("y", f.pos);
    s.yaw = input("yaw", f.yaw);
    s.v = input("v", f.vel);
    s.cost = input("cost", f.cost);
    hls::StepOperands<Sym> op;
    op.u = {input("u_steer", f.control), input("u_accel", f.control)};
    op.ref = {input("ref_x", f.pos), input("ref_y", f.pos), input("ref_yaw", f.yaw), input("ref_v", f.vel)};
    op.q = {input("q_x", f.cost), input("q_y", f.cost), input("q_yaw", f.cost), input("q_v", f.cost)};
    const Sym w_steer = input("w_steer", f.noise);
    const Sym w_accel = input("w_accel", f.noise);
    hls::rollout_step<Sym>(kp, op, w_steer, w_accel, s);
    output("x_next", s.x);
    output("y_next", s.y);
    output("yaw_next", s.yaw);
    output("v_next", s.v);
    output("cost_next", s.cost);
  }
  return g;
}

Graph trace_weight(const hls::KernelParams& kp) {
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "weight");
    const Sym J = input("J", kp.fmt.cost);
    const Sym Jmin = input("Jmin", kp.fmt.cost);
    output("e", hls::trajectory_weight<Sym>(kp, J, Jmin));
  }
  return g;
}

Graph trace_seed(const hls::KernelParams&) {
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "seed");
    const Sym seed = input("seed", hls::kWord);
    const Sym step = input("step", hls::kWord);
    const Sym k = input("k", hls::kWord);
    output("state", hls::trajectory_state<Sym>(seed, step, k));
  }
  return g;
}

Graph trace_tail(const hls::KernelParams& kp) {
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "tail");
    const Sym S = input("S", kp.fmt.weight_sum);
    output("reciprocal", hls::tail_reciprocal(kp, S));
    output("health", hls::health(kp, S));
  }
  return g;
}

Graph trace_tail_word(const hls::KernelParams& kp) {
  const hls::KernelFormats& f = kp.fmt;
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "tail_word");
    const Sym reciprocal = input("reciprocal", hls::reciprocal_format(f));
    std::vector<Sym> taps;
    for (int k = 0; k < hls::smoothing_taps(kp); ++k) taps.push_back(input("tap_" + std::to_string(k), f.update));
    // Without smoothing updated_word reads no 1/count, and no port is made.
    const std::optional<Sym> count_reciprocal =
        hls::smoothed(kp) ? std::optional<Sym>(input("count_reciprocal", hls::smoothing_reciprocal_format(kp))) : std::nullopt;
    const Sym u = input("u", f.control);
    const Sym lo = input("lo", f.control);
    const Sym hi = input("hi", f.control);
    output("u_next", hls::updated_word(kp, taps, reciprocal, count_reciprocal, u, lo, hi));
  }
  return g;
}

}  // namespace mppi::rtl
