#include "rtl_gen/trace/datapaths.hpp"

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
  const hls::KernelFormats& f = kp.fmt;
  const int N = kp.N;
  Graph g;
  {
    TraceScope trace(g);
    NameScope scope(g, "tail");
    std::vector<Sym> acc, u;
    for (int i = 0; i < 2 * N; ++i) acc.push_back(input("acc_" + std::to_string(i), f.update));
    const Sym S = input("S", f.weight_sum);
    for (int i = 0; i < 2 * N; ++i) u.push_back(input("u_" + std::to_string(i), f.control));
    const std::vector<Sym> u_new = hls::updated_sequence(kp, acc, S, u);
    for (int i = 0; i < 2 * N; ++i)
      output("u_next_" + std::to_string(i), u_new[static_cast<std::size_t>(hls::shifted_index(i, N))]);
    output("u0_steer", u_new[0]);
    output("u0_accel", u_new[1]);
    output("health", hls::health(kp, S));
  }
  return g;
}

}  // namespace mppi::rtl
