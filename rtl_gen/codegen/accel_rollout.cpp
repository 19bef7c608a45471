// The rollout phase's schedule: the start delays of the seed, noise and rollout loops and of the
// rollout outputs (one master schedule, ACCELERATOR.md), their loop counters, and what the
// rollout loop's step decodes: the t = 0 mux select, the control indices, the step's weights.
#include <iterator>
#include <utility>

#include "hls/fixed.hpp"
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

// The stage-cost weights of the last step and of the others (hls::step_weights) as the cost
// format's raw bits, selected by rl_final.
Section step_weights(const Layout& l) {
  const hls::KernelParams& kp = *l.kp;
  const auto raw = [&](int t, int i) {
    return static_cast<u128>(hls::from_double(hls::step_weights(kp, t)[static_cast<std::size_t>(i)], kp.fmt.cost).raw);
  };
  const char* names[4] = {"q_x", "q_y", "q_yaw", "q_v"};
  Section s;
  for (int i = 0; i < 4; ++i) {
    const std::string w = std::string("rl_") + names[i];
    s.push_back(wire(w, bits(l.cost_w),
                     ternary(ref("rl_final"), hex(l.cost_w, raw(l.N - 1, i)).with_mark(mark("constant", w + ":final")),
                             hex(l.cost_w, raw(0, i)).with_mark(mark("constant", w + ":other")))));
  }
  return s;
}

// The rollout's step inputs, u_t's two words and xref_t, read from the register files by rp_t
// (rl_t one cycle early) into registers: the 2N- and N-word read multiplexers then end at a
// register instead of running into the rollout's first stage (in Yosys' STA of the flattened
// design, u_rf's multiplexer and the steering clamp made 5.33 ns).
Section step_inputs(const Layout& l) {
  const Expr t = ref("rp_t");
  const std::pair<const char*, Expr> reads[] = {
      {"rl_u_steer", index(ref("u_rf"), concat({t, bit(false)}))}, {"rl_u_accel", index(ref("u_rf"), concat({t, bit(true)}))},
      {"rl_ref_x", index(ref("ref_x_rf"), t)},     {"rl_ref_y", index(ref("ref_y_rf"), t)},
      {"rl_ref_yaw", index(ref("ref_yaw_rf"), t)}, {"rl_ref_v", index(ref("ref_v_rf"), t)}};
  const int widths[] = {l.control_w, l.control_w, l.pos_w, l.pos_w, l.yaw_w, l.vel_w};
  Section s;
  std::vector<Stmt> loads;
  for (std::size_t i = 0; i < std::size(reads); ++i) {
    s.push_back(reg(reads[i].first, bits(widths[i])));
    loads.push_back(assign(ref(reads[i].first), reads[i].second));
  }
  s.push_back(always_ff("ap_clk", {block(std::move(loads))}));
  return s;
}

}  // namespace

Section loop_schedule(const Layout& l) {
  const int D = l.loop_delay, tw = l.step_w;
  const auto start_tap = [&](int k) { return index(ref(kStartDelayLine), number(k).with_mark(mark("start", kStartDelayLine))); };
  Section s = {
      comment("Rollout: the seed loop starts with the phase, the noise loop L_seed later, the rollout loop"),
      comment("L_seed + L_noise later, and the rollout outputs (ro) L_rollout after that."),
      reg(kStartDelayLine, Range{D, 1}),
      always_ff("ap_clk", {assign(ref(kStartDelayLine), ternary(ref("ap_rst"), dec(D, 0),
                                                                concat({slice(ref(kStartDelayLine), D - 1, 1), ref("roll_start")})))}),
      wire("sl_start", std::nullopt, ref("roll_start")).with_stage(1),
      wire("nl_start", std::nullopt, start_tap(l.depths.seed)).with_stage(1),
      wire("rp_start", std::nullopt, l.depths.seed + l.depths.noise == 1 ? ref("roll_start") : start_tap(l.depths.seed + l.depths.noise - 1)),
      wire("rl_start", std::nullopt, start_tap(l.depths.seed + l.depths.noise)),
      wire("ro_start", std::nullopt, start_tap(D)),
  };
  // rp's step inputs load every cycle (rl reads them only when valid), so it needs no valid.
  for (const std::string c : kLoopCounters)
    for (Item& i : loop_counter(l, c, c[0] == 's' || c[0] == 'n' ? 1 : 2, c != "rp")) s.push_back(std::move(i));
  s.push_back(wire("rl_t0", std::nullopt, eq(ref("rl_t"), dec(tw, 0))));
  for (Item& i : step_inputs(l)) s.push_back(std::move(i));
  s.push_back(wire("rl_final", std::nullopt, eq(ref("rl_t"), dec(tw, l.N - 1))));
  for (Item& i : step_weights(l)) s.push_back(std::move(i));
  s.push_back(valid_wire("cost_write", land(ref("ro_valid"), eq(ref("ro_t"), dec(tw, l.N - 1)))));
  s.push_back(blank());
  for (Item& i : s)
    if (i.stage == 0) i.stage = 2;
  return s;
}

}  // namespace mppi::rtl::accel
