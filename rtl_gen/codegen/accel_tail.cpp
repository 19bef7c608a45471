// Stage 4's tail (ACCELERATOR.md, phase 5): the traced tail module on the lane sums and the
// loaded sequence, and the output: 2N ap_memory writes of the shifted sequence from un_rf.
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

Section tail_and_writes(const Layout& l, const Modules& modules) {
  const int banks = 2 * l.N;
  Section s = {comment("Stage 4's tail (one traced module), then 2N writes of the shifted sequence.")};
  for (int i = 0; i < banks; ++i) s.push_back(wire("u_next_" + std::to_string(i), bits(l.control_w)));
  s.push_back(wires({"tail_u0_steer", "tail_u0_accel"}, bits(l.control_w)));
  s.push_back(wire("tail_health", bits(l.health_w)));
  std::map<std::string, Expr> ports = {
      {"clk", ref("ap_clk")}, {"rst", ref("ap_rst")},
      {"in_valid", land(eq(ref("state"), ref("S_TAIL")), unary("!", ref("tail_sent"))).with_mark(mark("valid", "u_tail.in_valid"))},
      {"S", ref("S_all")}, {"out_valid", ref("tail_out_valid")}, {"u0_steer", ref("tail_u0_steer")},
      {"u0_accel", ref("tail_u0_accel")}, {"health", ref("tail_health")}};
  for (int i = 0; i < banks; ++i) {
    const std::string n = std::to_string(i);
    ports["acc_" + n] = index(ref("acc_all"), i);
    ports["u_" + n] = index(ref("u_rf"), i);
    ports["u_next_" + n] = ref("u_next_" + n);
  }
  s.push_back(instance_of(module_named(modules, "tail"), "u_tail", std::move(ports), {"out_valid"}));
  const Expr write = eq(ref("state"), ref("S_WRITE"));
  const Expr address = low_bits(ref("wi"), l.write_count_w, l.u_address_w);
  s.push_back(reg("un_rf", bits(l.control_w), {banks}));
  s.push_back(reg("wi", bits(l.write_count_w)));
  s.push_back(continuous(ref("u_out_ce0"), write));
  s.push_back(continuous(ref("u_out_we0"), write));
  s.push_back(continuous(ref("u_out_address0"), address));
  s.push_back(continuous(ref("u_out_d0"), index(ref("un_rf"), address)));
  s.push_back(blank());
  for (Item& i : s) i.stage = 4;
  return s;
}

}  // namespace mppi::rtl::accel
