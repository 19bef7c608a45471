// Stage 4's tail (ACCELERATOR.md, phase 5): 1/S by the traced tail module, once; then the 2N words
// of the updated sequence streamed through the traced tail_word module (hls::updated_word), one
// word per cycle, and the ap_memory writes of the shifted sequence as the words come out. A
// word's smoothing taps are fixed taps of the lane sums' shift chain (lane_sum_tree: acc_all,
// shifted one word per fed word, zeros around the sequence), so no wide multiplexer picks them.
#include "hls/update_datapath.hpp"
#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

// A raw value of `width` bits in two's complement, as a literal.
Expr raw_literal(int width, int64_t raw) {
  const u128 mask = width >= 128 ? ~u128{0} : (u128{1} << width) - 1;
  return hex(width, static_cast<u128>(raw) & mask);
}

// hls::smoothing_reciprocal of step t = ti >> 1: the interior steps' value, the edge steps' by
// compare (a few constants, not a table).
Expr count_reciprocal(const Layout& l, const Expr& step) {
  const hls::KernelParams& kp = *l.kp;
  const int w = hls::smoothing_reciprocal_format(kp).w;
  const auto value = [&](int t) { return hls::smoothing_reciprocal<hls::Fixed>(kp, t).raw; };
  const int interior = l.N / 2;
  Expr e = raw_literal(w, value(interior));
  for (int t = l.N - 1; t >= 0; --t)
    if (value(t) != value(interior)) e = ternary(eq(step, dec(l.step_w, static_cast<u128>(t))), raw_literal(w, value(t)), std::move(e));
  return e;
}

// The clamp limit of word ti by its parity (hls::word_limit), `sign` -1 or +1.
Expr word_limit(const Layout& l, const Expr& odd, double sign) {
  const auto limit = [&](int parity) {
    return raw_literal(l.control_w, hls::from_double(sign * hls::word_limit(*l.kp, parity), l.kp->fmt.control).raw);
  };
  return ternary(odd, limit(1), limit(0));
}

}  // namespace

Expr tail_start(const Layout& l) {
  Expr e = land(eq(ref("state"), ref("S_TAIL")), unary("!", ref("tail_sent")));
  if (l.tail_delay == 0) return e;
  return land(std::move(e), binary(ref("fill"), ">=", dec(l.tail_fill_w, static_cast<u128>(l.tail_delay))));
}

Section tail_and_writes(const Layout& l, const Modules& modules) {
  const hls::KernelParams& kp = *l.kp;
  const int taps = hls::smoothing_taps(kp);
  const bool smoothing = hls::smoothed(kp);
  const Expr ti = ref("ti");
  const Expr odd = index(ti, 0);
  const Expr step = l.u_address_w > 1 ? slice(ti, l.u_address_w - 1, 1) : dec(1, 0);
  Section s = {comment("Stage 4's tail: 1/S once (tail), then word ti of the sequence fed from the lane sums' taps, one"),
               comment("per cycle (tail_word); the words come out in order and are written, shifted by one step.")};
  s.push_back(wire("tail_reciprocal", bits(l.reciprocal_w)));
  s.push_back(wire("tail_health", bits(l.health_w)));
  s.push_back(instance_of(module_named(modules, "tail"), "u_tail",
                          {{"clk", ref("ap_clk")},
                           {"rst", ref("ap_rst")},
                           {"in_valid", tail_start(l).with_mark(mark("valid", "u_tail.in_valid"))},
                           {"S", ref("S_all")},
                           {"out_valid", ref("tail_out_valid")},
                           {"reciprocal", ref("tail_reciprocal")},
                           {"health", ref("tail_health")}},
                          {"out_valid"}));
  s.push_back(reg("reciprocal_r", bits(l.reciprocal_w)).with_comment("1/S, for every word"));
  s.push_back(regs({"ti", "tw"}, bits(l.u_address_w)).with_comment("the word fed, the word out"));
  s.push_back(reg("word_feed").with_mark(mark("valid", "word_feed")).with_comment("feeding words 0 .. 2N-1"));
  s.push_back(reg("word_in_valid").with_mark(mark("valid", "word_in_valid")));
  s.push_back(reg("word_tap", bits(l.update_w), {taps}));
  s.push_back(regs({"word_u", "word_lo", "word_hi"}, bits(l.control_w)));
  if (smoothing) s.push_back(reg("word_count_reciprocal", bits(hls::smoothing_reciprocal_format(kp).w)));
  std::vector<Stmt> feed = {assign(ref("word_in_valid"), ternary(ref("ap_rst"), bit(false), ref("word_feed"))),
                            assign(ref("word_u"), index(ref("u_rf"), ti)), assign(ref("word_lo"), word_limit(l, odd, -1.0)),
                            assign(ref("word_hi"), word_limit(l, odd, 1.0))};
  for (int k = 0; k < taps; ++k) feed.push_back(assign(index(ref("word_tap"), k), index(ref("acc_all"), 2 * k)));  // 2k < tail_chain
  if (smoothing) feed.push_back(assign(ref("word_count_reciprocal"), count_reciprocal(l, step)));
  s.push_back(always_ff("ap_clk", {block(std::move(feed))}));

  s.push_back(valid_wire("word_out_valid"));
  s.push_back(wire("word_u_next", bits(l.control_w)));
  std::map<std::string, Expr> ports = {{"clk", ref("ap_clk")},          {"rst", ref("ap_rst")},
                                       {"in_valid", ref("word_in_valid")}, {"reciprocal", ref("reciprocal_r")},
                                       {"u", ref("word_u")},             {"lo", ref("word_lo")},
                                       {"hi", ref("word_hi")},           {"out_valid", ref("word_out_valid")},
                                       {"u_next", ref("word_u_next")}};
  for (int k = 0; k < taps; ++k) ports["tap_" + std::to_string(k)] = index(ref("word_tap"), k);
  if (smoothing) ports["count_reciprocal"] = ref("word_count_reciprocal");
  s.push_back(instance_of(module_named(modules, "tail_word"), "u_tail_word", std::move(ports), {"out_valid"}));

  // Words 2 .. 2N-1 go to u_out[0 .. 2N-3] as they arrive (S_TAIL); the last two are held and
  // written again at 2N-2 and 2N-1 (S_WRITE): the shift repeats the last step.
  const Expr wi = ref("wi");
  Expr in_tail = land(land(eq(ref("state"), ref("S_TAIL")), ref("word_out_valid")), binary(ref("tw"), ">=", dec(l.u_address_w, 2)));
  s.push_back(reg("word_last", bits(l.control_w), {2}));
  s.push_back(reg("wi", bits(l.write_count_w)));
  const Expr write = binary(std::move(in_tail), "||", eq(ref("state"), ref("S_WRITE")));
  s.push_back(continuous(ref("u_out_ce0"), write));
  s.push_back(continuous(ref("u_out_we0"), write));
  s.push_back(continuous(ref("u_out_address0"), low_bits(wi, l.write_count_w, l.u_address_w)));
  s.push_back(continuous(ref("u_out_d0"), ternary(eq(ref("state"), ref("S_WRITE")), index(ref("word_last"), index(wi, 0)), ref("word_u_next"))));
  s.push_back(blank());
  for (Item& i : s) i.stage = 4;
  return s;
}

}  // namespace mppi::rtl::accel
