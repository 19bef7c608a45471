// Simulation checks of the top level (ACCELERATOR.md, "Simulation checks"). While the kernel is
// idle nothing is in flight: a register that relies on its reset or power-up value across an idle
// stretch (a loop that re-arms, a start delay line or a valid pipeline holding garbage after a
// short reset) breaks this long before, or without ever, reaching a port. And a loop counter is
// restarted only when stopped, where its slot and step are 0 (so the restart's clears of them
// are redundant, and their mutants equivalent: mutation/equivalent.tsv). Verilator --assert runs
// them; synthesis (SYNTHESIS) and the formal flows (FORMAL) do not read them, but
// formal/control.py's top_checks property (MPPI_TOP_CHECKS) proves them to a depth. Apart
// (MPPI_DATA_CHECKS): each weight module's cost is at least j_min, which the weight module's
// signedness proof assumes (formal/README.md, j_ge_jmin).
#include <stdexcept>

#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

// The valid registers of the top itself (a reg marked valid) and every instance's out_valid
// connection, in the module's order.
std::vector<std::string> valids_of(const std::vector<Item>& items) {
  std::vector<std::string> valids;
  for (const Item& it : items) {
    if (it.kind == ItemKind::kDecl && it.net == NetKind::kReg && it.mark.role == "valid")
      for (const Declarator& d : it.decls) valids.push_back(d.name);
    if (it.kind == ItemKind::kInstance)
      for (const Connection& c : it.connections)
        if (c.port == "out_valid" && c.expr.kind == ExprKind::kRef) valids.push_back(c.expr.text);
  }
  return valids;
}

std::vector<Stmt> idle_checks(const Layout& l, const std::vector<Item>& items) {
  std::vector<Stmt> checks = {assert_(eq(ref(kStartDelayLine), dec(l.loop_delay, 0)),
                                      "idle: a loop start is in the start delay line")};
  for (const char* c : kLoopCounters)
    checks.push_back(assert_(unary("!", ref(std::string(c) + "_active")), std::string("idle: loop ") + c + " is active"));
  for (const std::string& v : valids_of(items))
    checks.push_back(assert_(unary("!", ref(v)), "idle: " + v + " is high"));
  return checks;
}

std::vector<Stmt> loop_checks(const Layout& l) {
  std::vector<Stmt> checks;
  for (const char* c : kLoopCounters) {
    const std::string p = c;
    const auto r = [&](const char* field) { return ref(p + field); };
    checks.push_back(assert_(unary("!", paren(land(r("_start"), r("_active")))), "loop " + p + " restarted while active"));
    checks.push_back(assert_(binary(r("_active"), "||", paren(land(eq(r("_j"), dec(l.slot_w, 0)), eq(r("_t"), dec(l.step_w, 0))))),
                             "loop " + p + " stopped with its slot or step not 0"));
  }
  return checks;
}

// Each weight module's input cost is at least j_min whenever it is valid: j_min is the running
// minimum over the costs the weighting then reads, and the weight module's proof of its
// signedness mutant assumes it (formal/README.md, j_ge_jmin), so it is checked, not assumed.
std::vector<Item> weight_input_checks(const std::vector<Item>& items) {
  std::vector<Item> checks;
  for (const Item& it : items) {
    if (it.kind != ItemKind::kInstance || it.text != "weight") continue;
    const auto port = [&](const char* name) {
      for (const Connection& c : it.connections)
        if (c.port == name) return c.expr;
      throw std::logic_error("top_checks: weight instance " + it.name + " has no port " + name);
    };
    checks.push_back(always_ff("ap_clk", {if_(land(unary("!", ref("ap_rst")), port("in_valid")),
                                              {assert_(binary(signed_(port("J")), ">=", signed_(port("Jmin"))),
                                                       "data: " + it.name + "'s cost below j_min")})}));
  }
  return checks;
}

}  // namespace

Section top_checks(const Layout& l, const std::vector<Item>& items) {
  const Expr out_of_reset = unary("!", ref("ap_rst"));
  const Mark check = mark("check", "top");
  Section s = {
      comment("Simulation checks (Verilator --assert, ACCELERATOR.md): while idle nothing is in flight, so no"),
      comment("state relies on a reset or power-up value across an idle stretch; a loop restarts only when"),
      comment("stopped, with its slot and step at 0; each weight module's cost is at least j_min."),
      directive("`ifndef SYNTHESIS"),
      directive("`ifndef FORMAL"),
      directive("`define MPPI_TOP_CHECKS  // simulators; formal/control.py defines it for its top_checks property"),
      directive("`define MPPI_DATA_CHECKS  // simulators; formal/control.py defines it for its data_checks property"),
      directive("`endif"),
      directive("`endif"),
      directive("`ifdef MPPI_TOP_CHECKS"),
      always_ff("ap_clk", {if_(land(out_of_reset, ref("ap_idle")), idle_checks(l, items))}),
      always_ff("ap_clk", {if_(out_of_reset, loop_checks(l))}),
      directive("`endif"),
      // Apart: with the datapaths cut these need the cost memories, which the control proofs drop.
      directive("`ifdef MPPI_DATA_CHECKS"),
  };
  for (Item& i : weight_input_checks(items)) s.push_back(std::move(i));
  s.push_back(directive("`endif"));
  s.push_back(blank());
  for (Item& i : s) i.mark = check;
  return s;
}

}  // namespace mppi::rtl::accel
