// One rollout lane (ACCELERATOR.md, phase 2): the seed module, the noise loop (the noise module
// with its PRNG state fed back through G - L_noise registers), the rollout loop (the rollout
// module with x, y, yaw, v, cost fed back through G - L_rollout registers), and the lane's
// memories: its noise samples, one trajectory per address, and its trajectories' final costs.
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

Section lane_seed_and_noise(const Layout& l, int lane, const Modules& modules) {
  const std::string p = lane_prefix(lane);
  const auto r = [&](const char* name) { return ref(p + name); };
  const std::string t0 = "nl_t0_" + std::to_string(lane);  // t = 0: the seed's state, else the fed-back one
  Section s = {
      comment("---- lane " + std::to_string(lane) + ": trajectories k = " + std::to_string(l.P) + " i + " + std::to_string(lane)),
      valid_wire(p + "seed_valid"),
      wire(p + "seed_state", bits(32)),
      wire(p + "k", bits(32),
           add(binary(zero_extended(ref("sl_i"), l.trajectory_w, 32), "*",
                      dec(32, static_cast<u128>(l.P)).with_mark(mark("constant", p + "k:stride"))),
               dec(32, static_cast<u128>(lane)).with_mark(mark("constant", p + "k:offset")))),
      instance_of(module_named(modules, "seed"), p + "seed",
                  {{"clk", ref("ap_clk")}, {"rst", ref("ap_rst")},
                   {"in_valid", land(ref("sl_valid"), eq(ref("sl_t"), dec(l.step_w, 0))).with_mark(mark("valid", p + "seed.in_valid"))},
                   {"seed_in", ref("seed_r")}, {"step", ref("step_r")}, {"k", r("k")}, {"out_valid", r("seed_valid")},
                   {"state", r("seed_state")}}),
      wires({p + "state_next", p + "state_fb"}, bits(32)),
      valid_wire(p + "noise_valid"),
      wires({p + "w_steer", p + "w_accel"}, bits(l.noise_w)),
      wire(t0, std::nullopt, eq(ref("nl_t"), dec(l.step_w, 0))),
      instance_of(module_named(modules, "noise"), p + "noise",
                  {{"clk", ref("ap_clk")}, {"rst", ref("ap_rst")},
                   {"in_valid", ternary(ref(t0), r("seed_valid"), ref("nl_valid")).with_mark(mark("valid", p + "noise.in_valid"))},
                   {"state", ternary(ref(t0), r("seed_state"), r("state_fb"))}, {"out_valid", r("noise_valid")},
                   {"state_next", r("state_next")}, {"w_steer", r("w_steer")}, {"w_accel", r("w_accel")}}),
  };
  for (Item& i : delay_line(p + "state_dl", 32, l.G - l.depths.noise, r("state_next"), p + "state_fb")) s.push_back(std::move(i));
  for (Item& i : s) i.stage = 1;
  return s;
}

Section lane_rollout(const Layout& l, int lane, const Modules& modules) {
  const std::string p = lane_prefix(lane);
  const auto r = [&](const std::string& name) { return ref(p + name); };
  // t = 0 starts from x0 and cost 0, later steps from the fed-back state.
  const auto first_or_fed_back = [&](const char* x0, const std::string& field) {
    return ternary(ref("rl_t0"), ref(x0), r(field + "_fb"));
  };
  const char* fields[] = {"x", "y", "yaw", "v", "cost"};
  std::vector<Expr> next;
  for (const char* f : fields) next.push_back(r(std::string(f) + "_next"));
  std::vector<Expr> fed_back;
  for (const char* f : fields) fed_back.push_back(r(std::string(f) + "_fb"));
  Section s = {
      wires({p + "x_next", p + "y_next", p + "x_fb", p + "y_fb"}, bits(l.pos_w)),
      wires({p + "yaw_next", p + "yaw_fb"}, bits(l.yaw_w)),
      wires({p + "v_next", p + "v_fb"}, bits(l.vel_w)),
      wires({p + "cost_next", p + "cost_fb"}, bits(l.cost_w)),
      valid_wire(p + "roll_valid"),
      instance_of(module_named(modules, "rollout"), p + "rollout",
                  {{"clk", ref("ap_clk")}, {"rst", ref("ap_rst")}, {"in_valid", ref("rl_valid").with_mark(mark("valid", p + "rollout.in_valid"))},
                   {"x", first_or_fed_back("x0_x", "x")}, {"y", first_or_fed_back("x0_y", "y")},
                   {"yaw", first_or_fed_back("x0_yaw", "yaw")}, {"v", first_or_fed_back("x0_v", "v")},
                   {"cost", ternary(ref("rl_t0"), dec(l.cost_w, 0).with_mark(mark("constant", p + "rollout.cost:initial")), r("cost_fb"))},
                   {"u_steer", ref("rl_u_steer")}, {"u_accel", ref("rl_u_accel")},
                   {"ref_x", ref("rl_ref_x")}, {"ref_y", ref("rl_ref_y")}, {"ref_yaw", ref("rl_ref_yaw")}, {"ref_v", ref("rl_ref_v")},
                   {"q_x", ref("rl_q_x")}, {"q_y", ref("rl_q_y")}, {"q_yaw", ref("rl_q_yaw")}, {"q_v", ref("rl_q_v")},
                   {"w_steer", r("w_steer")}, {"w_accel", r("w_accel")}, {"out_valid", r("roll_valid")},
                   {"x_next", r("x_next")}, {"y_next", r("y_next")}, {"yaw_next", r("yaw_next")}, {"v_next", r("v_next")},
                   {"cost_next", r("cost_next")}},
                  {"x", "cost", "ref_x", "q_x", "out_valid"}),
      wire(p + "roll_fb", bits(l.rollout_state_w)),
  };
  for (Item& i : delay_line(p + "roll_dl", l.rollout_state_w, l.G - l.depths.rollout, concat(next), p + "roll_fb"))
    s.push_back(std::move(i));
  s.push_back(continuous(concat(fed_back), r("roll_fb")));
  for (Item& i : s) i.stage = 2;
  return s;
}

std::string reader_name(const Layout& l, const std::string& base, int reader) {
  return l.readers == 1 ? base : base + "_" + std::to_string(reader);
}

std::string noise_memory(const Layout& l, int lane, int step, int reader) {
  return reader_name(l, lane_prefix(lane) + "nmem" + std::to_string(step), reader);
}

Section lane_memories(const Layout& l, int lane) {
  const std::string p = lane_prefix(lane);
  const auto r = [&](const char* name) { return ref(p + name); };
  // Trajectory i (a loop counter) lives in reader i mod R's memories at address i / R.
  const auto address = [&](const char* counter) {
    return l.readers == 1 ? low_bits(ref(counter), l.trajectory_w, l.lane_address_w) : slice(ref(counter), l.lane_address_w, 1);
  };
  const auto in_reader = [&](Expr enable, const char* counter, int reader) {
    return l.readers == 1 ? enable : land(std::move(enable), eq(index(ref(counter), 0), bit(reader == 1)));
  };
  // One noise memory per step t and reader, {accel, steer} per word: each has one write port
  // (enabled in its step) and one registered read (the weighting's nq_ram), so it maps to a block
  // RAM with nq_ram as its read latch. Block RAM is asked for: for K/(P R) words Yosys picks LUTRAM,
  // 6,464 LUTs at paper P = 4 (7% of the design).
  Section s = {valid_wire(p + "noise_write", land(ref("rl_valid"), r("noise_valid"))).with_stage(1)};
  std::vector<Stmt> writes;
  for (int reader = 0; reader < l.readers; ++reader)
    for (int t = 0; t < l.N; ++t) {
      const std::string mem = noise_memory(l, lane, t, reader);
      s.push_back(reg(mem, bits(2 * l.noise_w), {l.reader_depth}).with_stage(1).with_attribute("ram_style = \"block\""));
      const Expr step_t = eq(ref("rl_t"), dec(l.step_w, static_cast<u128>(t)));
      writes.push_back(Stmt(if_(in_reader(land(r("noise_write"), step_t), "rl_i", reader),
                                {assign(index(ref(mem), address("rl_i")), concat({r("w_accel"), r("w_steer")}))}))
                           .with_stage(1));
    }
  // Costs at the last step.
  for (int reader = 0; reader < l.readers; ++reader) {
    const std::string mem = reader_name(l, p + "cmem", reader);
    s.push_back(reg(mem, bits(l.cost_w), {l.reader_depth}).with_stage(2));
    writes.push_back(Stmt(if_(in_reader(land(ref("cost_write"), r("roll_valid")), "ro_i", reader),
                              {assign(index(ref(mem), address("ro_i")), r("cost_next"))}))
                         .with_stage(2));
  }
  s.push_back(always_ff("ap_clk", std::move(writes)));
  s.push_back(blank());
  return s;
}

}  // namespace mppi::rtl::accel
