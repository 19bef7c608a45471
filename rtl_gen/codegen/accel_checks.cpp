// Simulation checks of the top level: while the kernel is idle nothing is in flight. A register
// that relies on its reset or power-up value across an idle stretch (a loop that re-arms, a start
// delay line or a module's valid pipeline holding garbage after a short reset) breaks this long
// before, or without ever, reaching a port. Verilator --assert runs them; synthesis (SYNTHESIS)
// and the formal flows (FORMAL, which state their own properties, formal/) do not read them.
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

// Every instance's out_valid connection, in the module's order.
std::vector<std::string> module_valids(const std::vector<Item>& items) {
  std::vector<std::string> valids;
  for (const Item& it : items)
    if (it.kind == ItemKind::kInstance)
      for (const Connection& c : it.connections)
        if (c.port == "out_valid" && c.expr.kind == ExprKind::kRef) valids.push_back(c.expr.text);
  return valids;
}

}  // namespace

Section idle_checks(const Layout& l, const std::vector<Item>& items) {
  std::vector<Stmt> checks = {assert_(eq(ref(kStartDelayLine), dec(l.loop_delay, 0)),
                                      "idle: a loop start is in the start delay line")};
  for (const char* c : kLoopCounters)
    checks.push_back(assert_(unary("!", ref(std::string(c) + "_active")), std::string("idle: loop ") + c + " is active"));
  for (const std::string& v : module_valids(items))
    checks.push_back(assert_(unary("!", ref(v)), "idle: " + v + " is high"));
  const Mark check = mark("check", "idle");
  Section s = {
      comment("Simulation checks (Verilator --assert): while idle nothing is in flight, so no state relies on"),
      comment("a reset or power-up value across an idle stretch."),
      directive("`ifndef SYNTHESIS"),
      directive("`ifndef FORMAL  // the formal flows state their own properties (formal/)"),
      always_ff("ap_clk", {if_(land(unary("!", ref("ap_rst")), ref("ap_idle")), std::move(checks))}),
      directive("`endif"),
      directive("`endif"),
      blank(),
  };
  for (Item& i : s) i.mark = check;
  return s;
}

}  // namespace mppi::rtl::accel
