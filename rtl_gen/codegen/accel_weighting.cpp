// The weighting pass (ACCELERATOR.md, phase 4): each lane's R readers re-read their trajectories'
// costs (at wc) and noise rows (at nr, L_weight - 1 cycles later, through two registers), a weight module per reader makes
// e_k, and exact MACs accumulate e_k w_t^(k) per bank and e_k into S; the lanes' S are added in
// S_TREE, and in the tail the accumulators are read out bank by bank into one adder tree. Exact
// sums make the order free (update_datapath.hpp), so two readers halve the pass without changing
// a bit.
#include <algorithm>
#include <string>

#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

// The mark for the mutant generator (mutation/): the width a width mutant narrows a weight sum of
// n terms to, one bit short of n * 1.0 (each weight is at most 1.0, raw 2^f, and the directed
// inputs reach all n at 1.0). The weighted noise sums get no such mark: even a sum as wide as one
// term (paper: s25.18, +-64) holds a reader's 64 weighted samples, the largest 8.2 (5.77
// sigma_accel) and their sum's standard deviation 11.3 with every weight 1.0 (a mutation run: it
// survived).
Mark sum_mark(const Layout& l, const std::string& name, int n) {
  return Mark{"accumulator", name, "", hls::accel::bits_for(static_cast<long long>(n) << l.kp->fmt.weight.f) - 1};
}

Expr each_bank(const Layout& l) { return lt(ref("b"), number(2 * l.N)); }
Expr next_bank() { return add(ref("b"), number(1)); }

// The names of one reader's signals in lane `lane` (reader_name: no suffix when R = 1).
struct Reader {
  const Layout& l;
  int lane, index;
  std::string name(const std::string& base) const { return reader_name(l, lane_prefix(lane) + base, index); }
  Expr operator()(const std::string& base) const { return ref(name(base)); }
};

// Bank b's sample of the noise row read: step b / 2's word holds {accel, steer}.
Expr noise_sample(const Reader& r, int bank) {
  const int lsb = (bank % 2) * r.l.noise_w;
  return slice(index(r("nq"), bank / 2), lsb + r.l.noise_w - 1, lsb);
}

std::string product_name(const Reader& r, int bank) { return r.name("p" + std::to_string(bank)); }

// e * w_t of bank `bank` (exact, signed), and its bits in the update format (truncated).
Section bank_product(const Reader& r, int bank, std::size_t& lint_waivers) {
  const Layout& l = r.l;
  const std::string product = product_name(r, bank);
  const int top = l.product_w - 1, kept = l.product_w - l.product_shift;
  Item exact = wire(product, bits(l.product_w), binary(signed_(concat({bit(false), r("e")})), "*", signed_(noise_sample(r, bank))));
  exact.is_signed = true;
  ++lint_waivers;
  const Expr q = slice(ref(product), top, l.product_shift);
  return {pragma("verilator lint_off UNUSEDSIGNAL", "the low bits the update format truncates"), std::move(exact),
          pragma("verilator lint_on UNUSEDSIGNAL"),
          wire(product + "_u", bits(l.update_w),
               kept == l.update_w ? q : concat({replicate(l.update_w - kept, index(ref(product), top)), q}))};
}

// One reader: registered reads of its cost (at wc) and noise row (at nr), its weight module and
// its exact MACs into S and acc, cleared outside the weighting.
Section reader_weighting(const Reader& r, const Modules& modules, std::size_t& lint_waivers) {
  const Layout& l = r.l;
  Section s = {
      reg(r.name("cq"), bits(l.cost_w)),
      reg(r.name("nq_ram"), bits(2 * l.noise_w), {l.N}),
      reg(r.name("nq"), bits(2 * l.noise_w), {l.N}),
      valid_wire(r.name("e_valid")),
      wire(r.name("e"), bits(l.weight_w)),
      instance_of(module_named(modules, "weight"), r.name("weight"),
                  {{"clk", ref("ap_clk")}, {"rst", ref("ap_rst")}, {"in_valid", ref("rd_valid").with_mark(mark("valid", r.name("weight") + ".in_valid"))},
                   {"J", r("cq")}, {"Jmin", ref("j_min")}, {"out_valid", r("e_valid")}, {"e", r("e")}}),
      reg(r.name("S"), bits(l.weight_sum_w)).with_mark(sum_mark(l, r.name("S"), l.K / (l.P * l.readers))),
      reg(r.name("acc"), bits(l.update_w), {2 * l.N}),
  };
  std::vector<Stmt> reads = {
      if_(ref("wc_issue"), {assign(r("cq"), index(r("cmem"), low_bits(ref("wc"), l.weight_count_w, l.lane_address_w)))})};
  // The noise row in two registers: the block RAM's read latch (nq_ram) and its output register
  // (nq), so the product and the MAC start from a register, not from the RAM's clock-to-out
  // (7.06 ns in Yosys' STA with one; the read is issued a cycle earlier: weighting_counters).
  std::vector<Stmt> output;
  for (int t = 0; t < l.N; ++t) {
    reads.push_back(assign(index(r("nq_ram"), t), index(ref(noise_memory(l, r.lane, t, r.index)), ref("nr"))));
    output.push_back(assign(index(r("nq"), t), index(r("nq_ram"), t)));
  }
  s.push_back(always_ff("ap_clk", std::move(reads)));
  s.push_back(always_ff("ap_clk", std::move(output)));
  for (int bank = 0; bank < 2 * l.N; ++bank)
    for (Item& i : bank_product(r, bank, lint_waivers)) s.push_back(std::move(i));
  const Stmt sum = if_(binary(ref("state"), "!=", ref("S_WEIGHT")),
                       {assign(r("S"), dec(l.weight_sum_w, 0).with_mark(mark("constant", r.name("S") + ":reset")))},
                       {if_(r("e_valid"), {assign(r("S"), add(r("S"), zero_extended(r("e"), l.weight_w, l.weight_sum_w)))})});
  s.push_back(always_ff("ap_clk", {block({sum})}));
  // The sums: MACs in the weighting; read out bank by bank in the tail (lane_sum_tree), cleared
  // in the rollout (every transaction passes it before its weighting; power-up values too).
  std::vector<Stmt> mac;
  for (int bank = 0; bank < 2 * l.N; ++bank)
    mac.push_back(assign(index(r("acc"), bank), add(index(r("acc"), bank), ref(product_name(r, bank) + "_u"))));
  const Stmt clear = for_("b", number(0), each_bank(l), next_bank(),
                          {assign(index(r("acc"), ref("b")), dec(l.update_w, 0).with_mark(mark("constant", r.name("acc") + ":reset")))});
  s.push_back(always_ff("ap_clk", {block({if_(eq(ref("state"), ref("S_ROLL")), {clear},
                                              {if_(land(eq(ref("state"), ref("S_WEIGHT")), r("e_valid")), std::move(mac))})})}));
  return s;
}

}  // namespace

Section weighting_counters(const Layout& l) {
  const int wc_w = l.weight_count_w;
  const Stmt row = if_(binary(ref("state"), "!=", ref("S_WEIGHT")), {assign(ref("nr"), dec(l.lane_address_w, 0))},
                       {if_(binary(ref("wc"), ">=", dec(wc_w, static_cast<u128>(l.depths.weight - 1)).with_mark(mark("offset", "nr"))),
                            {assign(ref("nr"), add(ref("nr"), dec(l.lane_address_w, 1)))})});
  Section s = {
      comment("Weighting: costs read at wc, the noise row L_weight - 1 cycles later (nr; two registers), so"),
      comment("that both meet the weight module's e; exact MACs per reader, their S added in S_TREE."),
      reg("wc", bits(wc_w)),
      reg("nr", bits(l.lane_address_w)),
      reg("rd_valid").with_mark(mark("valid", "rd_valid")),
      valid_wire("wc_issue", land(eq(ref("state"), ref("S_WEIGHT")), lt(ref("wc"), dec(wc_w, static_cast<u128>(l.reader_depth))))),
      // Reset, so a power-up state in S_WEIGHT sends the weight modules no token after a one-cycle
      // reset (formal/control.py's top_checks found it).
      always_ff("ap_clk", {assign(ref("rd_valid"), ternary(ref("ap_rst"), bit(false), ref("wc_issue"))), row}),
  };
  for (Item& i : s) i.stage = 3;
  return s;
}

// A lane's weighting: R readers, each a weight module with exact MACs over its trajectories;
// with two, a registered sum of their S (l<p>_S) one cycle after the last MAC, which S_TREE
// reads.
Section lane_weighting(const Layout& l, int lane, const Modules& modules, std::size_t& lint_waivers) {
  Section s;
  for (int reader = 0; reader < l.readers; ++reader)
    for (Item& i : reader_weighting(Reader{l, lane, reader}, modules, lint_waivers)) s.push_back(std::move(i));
  if (l.readers == 2) {
    const std::string p = lane_prefix(lane);
    const Reader r0{l, lane, 0}, r1{l, lane, 1};
    s.push_back(reg(p + "S", bits(l.weight_sum_w)).with_mark(sum_mark(l, p + "S", l.K / l.P)));
    s.push_back(always_ff("ap_clk", {assign(ref(p + "S"), add(r0("S"), r1("S")))}));
  }
  for (Item& i : s) i.stage = 3;
  return s;
}

// Registered adder levels of up to 4 terms (lw<level>_<group>), the last one lane_word; each
// cleared in S_TREE and shifted with the chain.
Section lane_word_adders(const Layout& l, std::vector<Expr> terms) {
  Section s;
  std::vector<Stmt> clear, shift;
  for (int level = 0; level < l.lane_word_stages; ++level) {
    std::vector<Expr> sums;
    for (std::size_t g = 0; g < terms.size(); g += 4) {
      Expr e = terms[g];
      for (std::size_t k = g + 1; k < std::min(terms.size(), g + 4); ++k) e = add(std::move(e), terms[k]);
      const bool last = level + 1 == l.lane_word_stages;
      const std::string name = last ? "lane_word" : "lw" + std::to_string(level) + "_" + std::to_string(g / 4);
      s.push_back(reg(name, bits(l.update_w)));
      clear.push_back(assign(ref(name), dec(l.update_w, 0)));
      shift.push_back(assign(ref(name), std::move(e)));
      sums.push_back(ref(name));
    }
    terms = std::move(sums);
  }
  s.push_back(always_ff("ap_clk", {block({if_(eq(ref("state"), ref("S_TREE")), clear, {if_(ref("lane_shift"), shift)})})}));
  return s;
}

// Each reader's bank `bank` (zero past the last) into its out register, the lane-word adders'
// terms: one multiplexer per output bit, where shifting the accumulators out would take one per
// accumulator bit.
Section accumulator_read_out(const Layout& l, std::vector<Expr>& outs) {
  const int bank_w = hls::accel::bits_for(2 * l.N);
  const Expr in_range = lt(ref("bank"), dec(bank_w, 2ULL * l.N));
  std::vector<Stmt> clear = {assign(ref("bank"), dec(bank_w, 0))};
  std::vector<Stmt> read = {if_(in_range, {assign(ref("bank"), add(ref("bank"), dec(bank_w, 1)))})};
  Section s = {reg("bank", bits(bank_w)).with_comment("the accumulator bank read out next")};
  for (int p = 0; p < l.P; ++p)
    for (int r = 0; r < l.readers; ++r) {
      const std::string acc = reader_name(l, lane_prefix(p) + "acc", r), out = reader_name(l, lane_prefix(p) + "acc_out", r);
      s.push_back(reg(out, bits(l.update_w)));
      clear.push_back(assign(ref(out), dec(l.update_w, 0)));
      read.push_back(assign(ref(out), ternary(in_range, index(ref(acc), low_bits(ref("bank"), bank_w, l.u_address_w)), dec(l.update_w, 0))));
      outs.push_back(ref(out));
    }
  s.push_back(always_ff("ap_clk", {block({if_(eq(ref("state"), ref("S_TREE")), clear, {if_(ref("lane_shift"), read)})})}));
  return s;
}

Section lane_sum_tree(const Layout& l) {
  Expr S = ref("l0_S");  // a lane's S: its reader's, or the registered sum of its two readers'
  for (int p = 1; p < l.P; ++p) S = add(std::move(S), ref(lane_prefix(p) + "S"));
  // The words: the readers' sums are read out bank by bank (lane_shift: tail_fill shifts in
  // S_TAIL, then one per word fed), the lane-word adders add them (exact, so the order is free),
  // and acc_all takes them in at its top, from zeros: the tail's taps read it (accel_tail.cpp).
  const int chain = l.tail_chain, fill_w = l.tail_fill_w;
  const Expr filling = land(eq(ref("state"), ref("S_TAIL")), binary(ref("fill"), "!=", dec(fill_w, static_cast<u128>(l.tail_fill))));
  Section s = {
      reg("S_all", bits(l.weight_sum_w)).with_mark(sum_mark(l, "S_all", l.K)),
      always_ff("ap_clk", {block({if_(eq(ref("state"), ref("S_TREE")), {assign(ref("S_all"), S)})})}),
      reg("fill", bits(fill_w)).with_comment("the shifts before word 0 is at its taps"),
      valid_wire("lane_shift", binary(filling, "||", ref("word_feed"))),
  };
  std::vector<Expr> outs;
  for (Item& i : accumulator_read_out(l, outs)) s.push_back(std::move(i));
  for (Item& i : lane_word_adders(l, std::move(outs))) s.push_back(std::move(i));
  const std::vector<Stmt> shift = {
      for_("b", number(0), lt(ref("b"), number(chain - 1)), next_bank(), {assign(index(ref("acc_all"), ref("b")), index(ref("acc_all"), add(ref("b"), number(1))))}),
      assign(index(ref("acc_all"), chain - 1), ref("lane_word"))};
  s.push_back(reg("acc_all", bits(l.update_w), {chain}));
  s.push_back(always_ff(
      "ap_clk",
      {block({if_(eq(ref("state"), ref("S_TREE")),
                  {assign(ref("fill"), dec(fill_w, 0)), for_("b", number(0), lt(ref("b"), number(chain)), next_bank(), {assign(index(ref("acc_all"), ref("b")), dec(l.update_w, 0))})},
                  {if_(filling, {assign(ref("fill"), add(ref("fill"), dec(fill_w, 1)))}), if_(ref("lane_shift"), shift)})})}));
  s.push_back(blank());
  for (Item& i : s) i.stage = 4;
  return s;
}

}  // namespace mppi::rtl::accel
