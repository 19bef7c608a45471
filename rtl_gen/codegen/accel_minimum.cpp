// The running minimum (ACCELERATOR.md, phase 3): the lanes' final costs compared as they leave
// the rollout loop (all lanes write together), kept in j_min for the weighting.
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

Section running_minimum(const Layout& l) {
  const auto cost = [](int lane) { return ref(lane_prefix(lane) + "cost_next"); };
  const auto cmin = [](int lane) { return ref("cmin_" + std::to_string(lane)); };
  Section s = {comment("Running minimum over the costs as they leave the lanes (all lanes write together)."),
               wire("cmin_0", bits(l.cost_w), cost(0))};
  for (int p = 1; p < l.P; ++p)
    s.push_back(wire("cmin_" + std::to_string(p), bits(l.cost_w),
                     ternary(lt(signed_(cost(p)), signed_(cmin(p - 1))), cost(p), cmin(p - 1))));
  const Expr lanes_min = cmin(l.P - 1);
  s.push_back(reg("jmin_any"));
  s.push_back(always_ff(
      "ap_clk",
      {block({if_(eq(ref("state"), ref("S_LOAD")), {assign(ref("jmin_any"), bit(false))},
                  {if_(ref("cost_write"),
                       {assign(ref("jmin_any"), bit(true)),
                        if_(binary(unary("!", ref("jmin_any")), "||", lt(signed_(lanes_min), signed_(ref("j_min")))),
                            {assign(ref("j_min"), lanes_min)})})})})}));
  s.push_back(blank());
  for (Item& i : s) i.stage = 2;
  return s;
}

}  // namespace mppi::rtl::accel
