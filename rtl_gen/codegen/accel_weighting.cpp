// The weighting pass (ACCELERATOR.md, phase 4): each lane's R readers re-read their trajectories'
// costs (at wc) and noise rows (at nr, L_weight cycles later), a weight module per reader makes
// e_k, and exact MACs accumulate e_k w_t^(k) per bank and e_k into S; then the lane-sum tree adds
// the lanes' sums. Exact sums make the order free (update_datapath.hpp), so two readers halve the
// pass without changing a bit.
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
  for (int t = 0; t < l.N; ++t) reads.push_back(assign(index(r("nq"), t), index(ref(noise_memory(l, r.lane, t, r.index)), ref("nr"))));
  s.push_back(always_ff("ap_clk", std::move(reads)));
  for (int bank = 0; bank < 2 * l.N; ++bank)
    for (Item& i : bank_product(r, bank, lint_waivers)) s.push_back(std::move(i));
  std::vector<Stmt> mac = {assign(r("S"), add(r("S"), zero_extended(r("e"), l.weight_w, l.weight_sum_w)))};
  for (int bank = 0; bank < 2 * l.N; ++bank)
    mac.push_back(assign(index(r("acc"), bank), add(index(r("acc"), bank), ref(product_name(r, bank) + "_u"))));
  const Stmt clear = if_(
      binary(ref("state"), "!=", ref("S_WEIGHT")),
      {assign(r("S"), dec(l.weight_sum_w, 0).with_mark(mark("constant", r.name("S") + ":reset"))),
       for_("b", number(0), each_bank(l), next_bank(),
            {assign(index(r("acc"), ref("b")), dec(l.update_w, 0).with_mark(mark("constant", r.name("acc") + ":reset")))})},
      {if_(r("e_valid"), std::move(mac))});
  s.push_back(always_ff("ap_clk", {block({clear})}));
  return s;
}

}  // namespace

Section weighting_counters(const Layout& l) {
  const int wc_w = l.weight_count_w;
  const Stmt row = if_(binary(ref("state"), "!=", ref("S_WEIGHT")), {assign(ref("nr"), dec(l.lane_address_w, 0))},
                       {if_(binary(ref("wc"), ">=", dec(wc_w, static_cast<u128>(l.depths.weight)).with_mark(mark("offset", "nr"))),
                            {assign(ref("nr"), add(ref("nr"), dec(l.lane_address_w, 1)))})});
  Section s = {
      comment("Weighting: costs read at wc, the noise row L_weight cycles later (nr), so that both meet"),
      comment("the weight module's e; exact MACs per lane, then the lanes' sums added (S_TREE)."),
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
// with two, a registered sum of theirs (l<p>_S, l<p>_acc) one cycle after the last MAC, which
// the lane-sum tree reads.
Section lane_weighting(const Layout& l, int lane, const Modules& modules, std::size_t& lint_waivers) {
  Section s;
  for (int reader = 0; reader < l.readers; ++reader)
    for (Item& i : reader_weighting(Reader{l, lane, reader}, modules, lint_waivers)) s.push_back(std::move(i));
  if (l.readers == 2) {
    const std::string p = lane_prefix(lane);
    const Reader r0{l, lane, 0}, r1{l, lane, 1};
    s.push_back(reg(p + "S", bits(l.weight_sum_w)).with_mark(sum_mark(l, p + "S", l.K / l.P)));
    s.push_back(reg(p + "acc", bits(l.update_w), {2 * l.N}));
    s.push_back(always_ff("ap_clk", {assign(ref(p + "S"), add(r0("S"), r1("S"))),
                                     for_("b", number(0), each_bank(l), next_bank(),
                                          {assign(index(ref(p + "acc"), ref("b")), add(index(r0("acc"), ref("b")), index(r1("acc"), ref("b"))))})}));
  }
  for (Item& i : s) i.stage = 3;
  return s;
}

Section lane_sum_tree(const Layout& l) {
  Expr S = ref("l0_S"), acc = index(ref("l0_acc"), ref("b"));
  for (int p = 1; p < l.P; ++p) {
    S = add(std::move(S), ref(lane_prefix(p) + "S"));
    acc = add(std::move(acc), index(ref(lane_prefix(p) + "acc"), ref("b")));
  }
  // Lane sums: exact, so one registered adder stage of all lanes gives the kernel's bits. They
  // sit behind tail_history zero words and shift one word per word the tail is fed.
  const int h = l.tail_history, chain = h + 2 * l.N;
  std::vector<Stmt> load = {assign(ref("S_all"), S),
                            for_("b", number(0), each_bank(l), next_bank(), {assign(index(ref("acc_all"), add(ref("b"), number(h))), acc)})};
  if (h > 0)
    load.push_back(for_("b", number(0), lt(ref("b"), number(h)), next_bank(), {assign(index(ref("acc_all"), ref("b")), dec(l.update_w, 0))}));
  const std::vector<Stmt> shift = {
      for_("b", number(0), lt(ref("b"), number(chain - 1)), next_bank(), {assign(index(ref("acc_all"), ref("b")), index(ref("acc_all"), add(ref("b"), number(1))))}),
      assign(index(ref("acc_all"), chain - 1), dec(l.update_w, 0))};
  Section s = {
      reg("S_all", bits(l.weight_sum_w)).with_mark(sum_mark(l, "S_all", l.K)),
      reg("acc_all", bits(l.update_w), {chain}),
      always_ff("ap_clk", {block({if_(eq(ref("state"), ref("S_TREE")), load,
                                      {if_(ref("word_feed"), shift)})})}),
      blank(),
  };
  for (Item& i : s) i.stage = 4;
  return s;
}

}  // namespace mppi::rtl::accel
