// The phase FSM (ACCELERATOR.md: idle, load, rollout, weighting, lane sums, tail, writes, done)
// with the counters it starts, and the waveform-only signals naming the phase and the working
// MPPI stage.
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

Stmt go(const char* state) { return assign(ref("state"), ref(state)); }

CaseItem phase(const char* label, std::vector<Stmt> body, int stage) {
  return CaseItem{label ? std::vector<Expr>{ref(label)} : std::vector<Expr>{}, std::move(body), stage};
}

}  // namespace

Section phase_fsm(const Layout& l) {
  const Expr la = ref("la"), wc = ref("wc"), wi = ref("wi");
  const int la_w = l.load_count_w, wc_w = l.weight_count_w, wi_w = l.write_count_w;
  const std::vector<Stmt> reset = {go("S_IDLE"), assign(la, dec(la_w, 0)), assign(wc, dec(wc_w, 0)).with_stage(3),
                                   assign(wi, dec(wi_w, 0)).with_stage(4), assign(ref("tail_sent"), bit(false)).with_stage(4),
                                   assign(ref("word_feed"), bit(false)).with_stage(4)};
  const Expr ti = ref("ti"), tw = ref("tw");
  const int tw_w = l.u_address_w;
  const auto word = [&](int v) { return dec(tw_w, static_cast<u128>(v)); };
  // S_TAIL: 1/S from the tail module (one in_valid, tail_sent), then feed words 0 .. 2N-1 (ti)
  // and take them as they come out (tw): 0 and 1 are u0, 2 .. 2N-1 are written (wi counts the
  // writes), the last two are held for S_WRITE (accel_tail.cpp).
  const Stmt reciprocal = if_(ref("tail_out_valid"), {assign(ref("reciprocal_r"), ref("tail_reciprocal")),
                                                      assign(ref("health"), ref("tail_health")),
                                                      assign(ref("weight_sum"), ref("S_all")), assign(ref("word_feed"), bit(true))});
  const Stmt feed = if_(ref("word_feed"), {assign(ti, add(ti, word(1))), if_(eq(ti, word(2 * l.N - 1)), {assign(ref("word_feed"), bit(false))})});
  const Stmt sent = assign(ref("tail_sent"), bit(true));
  const Expr next = ref("word_u_next");
  const Stmt take = if_(ref("word_out_valid"),
                        {assign(tw, add(tw, word(1))), if_(eq(tw, word(0)), {assign(ref("u0_steer"), next)}),
                         if_(eq(tw, word(1)), {assign(ref("u0_accel"), next)}),
                         if_(binary(tw, ">=", word(2)), {assign(wi, add(wi, dec(wi_w, 1)))}),
                         if_(eq(tw, word(2 * l.N - 2)), {assign(index(ref("word_last"), 0), next)}),
                         if_(eq(tw, word(2 * l.N - 1)), {assign(index(ref("word_last"), 1), next), go("S_WRITE")})});
  const Stmt phases = case_(
      ref("state"),
      {phase("S_IDLE",
             {if_(ref("ap_start"), {assign(ref("seed_r"), ref("seed")).with_stage(1), assign(ref("step_r"), ref("step")).with_stage(1),
                                    assign(la, dec(la_w, 0)), go("S_LOAD")})},
             2),
       phase("S_LOAD", {assign(la, add(la, dec(la_w, 1))), if_(eq(la, dec(la_w, 4ULL * l.N)), {go("S_ROLL")})}, 2),
       phase("S_ROLL", {if_(ref(l.weighting_wait == 0 ? "ro_last" : "jmin_done"), {assign(wc, dec(wc_w, 0)).with_stage(3), go("S_WEIGHT")})}, 2),
       phase("S_WEIGHT",
             {assign(wc, add(wc, dec(wc_w, 1))),
              if_(eq(wc, dec(wc_w, static_cast<u128>(l.weighting_end))), {go("S_TREE")})},
             3),
       phase("S_TREE", {block({assign(ref("tail_sent"), bit(false)), assign(ti, word(0)), assign(tw, word(0)), assign(wi, dec(wi_w, 0)),
                               assign(ref("word_feed"), bit(false)), go("S_TAIL")})}, 4),
       phase("S_TAIL", {l.tail_delay == 0 ? sent : if_(tail_start(l), {sent}), reciprocal, feed, take}, 4),
       phase("S_WRITE", {assign(wi, add(wi, dec(wi_w, 1))), if_(eq(wi, dec(wi_w, static_cast<u128>(2 * l.N - 1))), {go("S_DONE")})}, 4),
       phase(nullptr, {go("S_IDLE").with_comment("S_DONE: ap_done for one cycle")}, 4)});
  return {always_ff("ap_clk", {block({if_(ref("ap_rst"), reset, {block({std::move(Stmt(phases)).with_mark(mark("fsm", "state"))})})})})
              .with_stage(2),
          blank()};
}

Section waveform_view(const Layout& l, std::size_t& lint_waivers) {
  const char* states[] = {"IDLE", "LOAD", "ROLL", "WEIGHT", "TREE", "TAIL", "WRITE"};
  const int column = 26;  // under the first condition
  Expr name = string_literal("DONE");
  for (int i = 6; i >= 0; --i) {
    Expr e = ternary(eq(ref("state"), ref(std::string("S_") + states[i])), string_literal(states[i]), std::move(name));
    if (i == 3 || i == 6) e.break_indent = column;
    name = std::move(e);
  }
  lint_waivers += 5;
  return {
      comment("For waveforms only (nothing reads them; synthesis drops them): the FSM phase by name (show"),
      comment("phase_name as ASCII in GTKWave) and which of the four MPPI stages is working, lane 0 for the"),
      comment("per-lane ones: 1 noise, 2 rollout and cost, 3 weights and weighted sums, 4 update."),
      pragma("verilator lint_off UNUSEDSIGNAL"),
      wire("phase_name", bits(48), std::move(name)),
      wire("stage1_noise", std::nullopt, ref("l0_noise_valid")),
      wire("stage2_rollout", std::nullopt, ref("rl_valid")),
      wire("stage3_weight", std::nullopt, ref(reader_name(l, "l0_e_valid", 0))),
      wire("stage4_update", std::nullopt,
           binary(binary(eq(ref("state"), ref("S_TREE")), "||", eq(ref("state"), ref("S_TAIL"))), "||",
                  eq(ref("state"), ref("S_WRITE")))),
      pragma("verilator lint_on UNUSEDSIGNAL"),
      blank(),
  };
}

}  // namespace mppi::rtl::accel
