#include "rtl_gen/passes/split_resizes.hpp"

#include "rtl_gen/ir/node_plan.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {

PassStats split_slow_resizes(Graph& g, double budget_ns, const DelayModel& model) {
  PassStats st{"split_resizes", g.size(), 0, 0};
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    if (n.op != Op::kResize || node_delay_ns(g, n.id, model) <= budget_ns) {
      rw.copy(n);
      continue;
    }
    const ResizePlan p = plan_resize(g, n.id);
    if (!p.round_bit || !p.saturates()) {
      rw.copy(n);  // one operation already: nothing to split
      continue;
    }
    Node rounded = n;  // the rounding alone, into a format it cannot overflow
    rounded.fmt = Format{p.compared.w, n.fmt.f, p.compared.is_signed, n.fmt.cls};
    rounded.overflow = Overflow::kWrap;
    rounded.name = n.name + "_rounded";
    Node saturated = n;  // then the saturation alone
    saturated.round = Round::kTrunc;
    const int r = rw.to().clone(rounded, {rw.mapped(n.operands[0])});
    rw.map(n.id, rw.to().clone(saturated, {r}));
    ++st.rewrites;
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
