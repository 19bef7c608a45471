// The running minimum (ACCELERATOR.md, phase 3): the lanes' final costs compared as they leave
// the rollout loop (all lanes write together), kept in j_min for the weighting. The lanes' costs
// go through a tree of compare-and-select levels, pipelined as running_minimum_registers says:
// a register after every two levels, one level left for the cycle that compares with j_min (the
// unpipelined chain over four lanes was Yosys' worst path of the flattened design, 7.31 ns).
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

// The smaller of two signed costs.
Expr signed_min(const Expr& a, const Expr& b) { return ternary(lt(signed_(b), signed_(a)), b, a); }

}  // namespace

Section running_minimum(const Layout& l) {
  Section s = {comment("Running minimum over the costs as they leave the lanes (all lanes write together): a tree of"),
               comment("compares, a register after every two levels, the last level with the compare to j_min.")};
  std::vector<Expr> level;
  for (int p = 0; p < l.P; ++p) level.push_back(ref(lane_prefix(p) + "cost_next"));
  Expr valid = ref("cost_write");
  const int levels = running_minimum_levels(l.P);
  for (int k = 1; k <= levels; ++k) {
    std::vector<Expr> next;
    for (std::size_t i = 0; i < level.size(); i += 2) {
      if (i + 1 == level.size()) {
        next.push_back(level[i]);
        continue;
      }
      const std::string name = "cmin_" + std::to_string(k) + "_" + std::to_string(i / 2);
      s.push_back(wire(name, bits(l.cost_w), signed_min(level[i], level[i + 1])));
      next.push_back(ref(name));
    }
    level = std::move(next);
    if (!running_minimum_registered(l.P, k)) continue;
    const std::string v = "cmin_" + std::to_string(k) + "_valid";
    std::vector<Stmt> shift = {assign(ref(v), ternary(ref("ap_rst"), bit(false), valid))};
    for (std::size_t i = 0; i < level.size(); ++i) {
      const std::string q = "cmin_" + std::to_string(k) + "_" + std::to_string(i) + "_q";
      s.push_back(reg(q, bits(l.cost_w)));
      shift.push_back(assign(ref(q), level[i]));
      level[i] = ref(q);
    }
    s.push_back(reg(v).with_mark(mark("valid", v)));
    s.push_back(always_ff("ap_clk", {block(std::move(shift))}));
    valid = ref(v);
  }
  const Expr lanes_min = level[0];
  s.push_back(reg("jmin_any"));
  s.push_back(always_ff(
      "ap_clk",
      {block({if_(eq(ref("state"), ref("S_LOAD")), {assign(ref("jmin_any"), bit(false))},
                  {if_(valid,
                       {assign(ref("jmin_any"), bit(true)),
                        if_(binary(unary("!", ref("jmin_any")), "||", lt(signed_(lanes_min), signed_(ref("j_min")))),
                            {assign(ref("j_min"), lanes_min)})})})})}));
  if (l.weighting_wait > 0) {
    // The weighting reads j_min two cycles after the last cost write; the later registers make
    // the rollout phase end that many cycles after ro_last.
    s.push_back(reg("jmin_wait", Range{l.weighting_wait - 1, 0}).with_mark(mark("valid", "jmin_wait")));
    const Expr shifted = l.weighting_wait == 1 ? ref("ro_last")
                                               : concat({slice(ref("jmin_wait"), l.weighting_wait - 2, 0), ref("ro_last")});
    s.push_back(always_ff("ap_clk", {assign(ref("jmin_wait"), ternary(ref("ap_rst"), dec(l.weighting_wait, 0), shifted))}));
    s.push_back(wire("jmin_done", std::nullopt, index(ref("jmin_wait"), l.weighting_wait - 1)));
  }
  s.push_back(blank());
  for (Item& i : s) i.stage = 2;
  return s;
}

}  // namespace mppi::rtl::accel
