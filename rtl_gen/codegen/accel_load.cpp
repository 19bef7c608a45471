// The load phase: the three input arrays read in parallel through their ap_memory ports (address
// la, data one cycle later at lc) into the state registers and register files the lanes read.
// The loops start (roll_start) at la = loops_start, while the load goes on: every word arrives
// before the rollout first reads it (make_layout).
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

Section load_phase(const Layout& l) {
  const int N = l.N, la_w = l.load_count_w;
  const Expr la = ref("la"), lc = ref("lc");
  const auto count = [&](long long v) { return dec(la_w, static_cast<u128>(v)); };
  const auto word = [](const char* port, int width) { return slice(ref(port), width - 1, 0); };
  Section s = {
      comment("Load: all three arrays read in parallel, address la, data one cycle later (lc)."),
      reg("la", bits(la_w)),
      reg("lc", bits(la_w)),
      reg("lc_valid").with_mark(mark("valid", "lc_valid")),
      valid_wire("loading", land(eq(ref("state"), ref("S_LOAD")), lt(la, count(4 * N)))),
      continuous(ref("x0_ce0"), land(ref("loading"), lt(la, count(4)))),
      continuous(ref("x0_address0"), slice(la, 1, 0)),
      continuous(ref("u_in_ce0"), land(ref("loading"), lt(la, count(2 * N)))),
      continuous(ref("u_in_address0"), low_bits(la, la_w, l.u_address_w)),
      continuous(ref("xref_ce0"), ref("loading")),
      continuous(ref("xref_address0"), low_bits(la, la_w, l.xref_address_w)),
      wire("roll_start", std::nullopt, land(eq(ref("state"), ref("S_LOAD")), eq(la, count(l.loops_start)))),
      regs({"x0_x", "x0_y"}, bits(l.pos_w)),
      reg("x0_yaw", bits(l.yaw_w)),
      reg("x0_v", bits(l.vel_w)),
      reg("u_rf", bits(l.control_w), {2 * N}),
      reg("ref_x_rf", bits(l.pos_w), {N}),
      reg("ref_y_rf", bits(l.pos_w), {N}),
      reg("ref_yaw_rf", bits(l.yaw_w), {N}),
      reg("ref_v_rf", bits(l.vel_w), {N}),
      wire("lc_t", bits(l.step_w), slice(lc, l.step_w + 1, 2)),
  };
  // x0's four words, u_in's 2N, and xref's 4N: word t of step t at lc = 4t + (x, y, yaw, v).
  const auto x0_word = [&](int i, const char* field, int width) {
    return if_(eq(lc, count(i)), {assign(ref(field), word("x0_q0", width))});
  };
  const auto xref_word = [&](std::vector<Expr> label, const char* file, int width) {
    return CaseItem{std::move(label), {assign(index(ref(file), ref("lc_t")), word("xref_q0", width))}, 0};
  };
  const Stmt capture = if_(
      ref("lc_valid"),
      {x0_word(0, "x0_x", l.pos_w), x0_word(1, "x0_y", l.pos_w), x0_word(2, "x0_yaw", l.yaw_w), x0_word(3, "x0_v", l.vel_w),
       if_(lt(lc, count(2 * N)), {assign(index(ref("u_rf"), low_bits(lc, la_w, l.u_address_w)), ref("u_in_q0"))}),
       case_(slice(lc, 1, 0), {xref_word({dec(2, 0)}, "ref_x_rf", l.pos_w), xref_word({dec(2, 1)}, "ref_y_rf", l.pos_w),
                               xref_word({dec(2, 2)}, "ref_yaw_rf", l.yaw_w), xref_word({}, "ref_v_rf", l.vel_w)})});
  // The valid bit is reset: after a one-cycle reset from a power-up state in S_LOAD it would
  // otherwise write the register files while idle (the idle checks, accel_checks.cpp).
  s.push_back(always_ff("ap_clk", {assign(lc, la), assign(ref("lc_valid"), ternary(ref("ap_rst"), bit(false), ref("loading"))),
                                   capture}));
  s.push_back(blank());
  for (Item& i : s) i.stage = 2;
  return s;
}

}  // namespace mppi::rtl::accel
