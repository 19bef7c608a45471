// The weighting pass (ACCELERATOR.md, phase 4): each lane re-reads its trajectories' costs (at
// wc) and noise rows (at nr, L_weight cycles later), the weight module makes e_k, and exact MACs
// accumulate e_k w_t^(k) per bank and e_k into S; then the lane-sum tree adds the lanes' sums.
#include <string>

#include "rtl_gen/codegen/accel_layout.hpp"

namespace mppi::rtl::accel {

using namespace vast;

namespace {

Expr each_bank(const Layout& l) { return lt(ref("b"), number(2 * l.N)); }
Expr next_bank() { return add(ref("b"), number(1)); }

// e * w_t of bank `bank` (exact, signed), and its bits in the update format (truncated).
Section bank_product(const Layout& l, const std::string& p, int bank, std::size_t& lint_waivers) {
  const std::string product = p + "p" + std::to_string(bank);
  const int top = l.product_w - 1, kept = l.product_w - l.product_shift;
  Item exact = wire(product, bits(l.product_w),
                    binary(signed_(concat({bit(false), ref(p + "e")})), "*", signed_(index(ref(p + "nq"), bank))));
  exact.is_signed = true;
  ++lint_waivers;
  const Expr q = slice(ref(product), top, l.product_shift);
  return {pragma("verilator lint_off UNUSEDSIGNAL", "the low bits the update format truncates"), std::move(exact),
          pragma("verilator lint_on UNUSEDSIGNAL"),
          wire(product + "_u", bits(l.update_w),
               kept == l.update_w ? q : concat({replicate(l.update_w - kept, index(ref(product), top)), q}))};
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
      valid_wire("wc_issue", land(eq(ref("state"), ref("S_WEIGHT")), lt(ref("wc"), dec(wc_w, static_cast<u128>(l.per_lane))))),
      always_ff("ap_clk", {assign(ref("rd_valid"), ref("wc_issue")), row}),
  };
  for (Item& i : s) i.stage = 3;
  return s;
}

Section lane_weighting(const Layout& l, int lane, const Modules& modules, std::size_t& lint_waivers) {
  const std::string p = lane_prefix(lane);
  const auto r = [&](const char* name) { return ref(p + name); };
  Section s = {
      reg(p + "cq", bits(l.cost_w)),
      reg(p + "nq", bits(l.noise_w), {2 * l.N}),
      valid_wire(p + "e_valid"),
      wire(p + "e", bits(l.weight_w)),
      instance_of(module_named(modules, "weight"), p + "weight",
                  {{"clk", ref("ap_clk")}, {"rst", ref("ap_rst")}, {"in_valid", ref("rd_valid").with_mark(mark("valid", p + "weight.in_valid"))},
                   {"J", r("cq")}, {"Jmin", ref("j_min")}, {"out_valid", r("e_valid")}, {"e", r("e")}}),
      reg(p + "S", bits(l.weight_sum_w)),
      reg(p + "acc", bits(l.update_w), {2 * l.N}),
      always_ff("ap_clk", {if_(ref("wc_issue"), {assign(r("cq"), index(r("cmem"), low_bits(ref("wc"), l.weight_count_w, l.lane_address_w)))}),
                           for_("b", number(0), each_bank(l), next_bank(),
                                {assign(index(r("nq"), ref("b")), index(index(r("nmem"), ref("b")), ref("nr")))})}),
  };
  for (int bank = 0; bank < 2 * l.N; ++bank)
    for (Item& i : bank_product(l, p, bank, lint_waivers)) s.push_back(std::move(i));
  std::vector<Stmt> mac = {assign(r("S"), add(r("S"), zero_extended(r("e"), l.weight_w, l.weight_sum_w)))};
  for (int bank = 0; bank < 2 * l.N; ++bank)
    mac.push_back(assign(index(r("acc"), bank), add(index(r("acc"), bank), ref(p + "p" + std::to_string(bank) + "_u"))));
  const Stmt clear = if_(
      binary(ref("state"), "!=", ref("S_WEIGHT")),
      {assign(r("S"), dec(l.weight_sum_w, 0).with_mark(mark("constant", p + "S:reset"))),
       for_("b", number(0), each_bank(l), next_bank(),
            {assign(index(r("acc"), ref("b")), dec(l.update_w, 0).with_mark(mark("constant", p + "acc:reset")))})},
      {if_(r("e_valid"), std::move(mac))});
  s.push_back(always_ff("ap_clk", {block({clear})}));
  for (Item& i : s) i.stage = 3;
  return s;
}

Section lane_sum_tree(const Layout& l) {
  Expr S = ref("l0_S"), acc = index(ref("l0_acc"), ref("b"));
  for (int p = 1; p < l.P; ++p) {
    S = add(std::move(S), ref(lane_prefix(p) + "S"));
    acc = add(std::move(acc), index(ref(lane_prefix(p) + "acc"), ref("b")));
  }
  // Lane sums: exact, so one registered adder stage of all lanes gives the kernel's bits.
  Section s = {
      reg("S_all", bits(l.weight_sum_w)),
      reg("acc_all", bits(l.update_w), {2 * l.N}),
      always_ff("ap_clk", {block({if_(eq(ref("state"), ref("S_TREE")),
                                      {assign(ref("S_all"), S),
                                       for_("b", number(0), each_bank(l), next_bank(), {assign(index(ref("acc_all"), ref("b")), acc)})})})}),
      blank(),
  };
  for (Item& i : s) i.stage = 4;
  return s;
}

}  // namespace mppi::rtl::accel
