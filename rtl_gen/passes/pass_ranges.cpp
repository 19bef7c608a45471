// What the value ranges prove (rtl_gen/ir/value_ranges.hpp): a saturating resize that cannot
// saturate keeps only its truncation, a comparison they decide becomes a constant.
#include "rtl_gen/ir/value_ranges.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {

PassStats apply_value_ranges(Graph& g) {
  PassStats st{"value_ranges", g.size(), 0, 0};
  const std::vector<ValueRange> ranges = value_ranges(g);
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    const bool compare = n.op == Op::kLt || n.op == Op::kLe;
    const std::optional<bool> decided = compare ? decided_compare(g, n.id, ranges) : std::nullopt;
    if (n.op == Op::kResize && n.overflow == Overflow::kSat && !resize_can_overflow(g, n.id, ranges)) {
      Node wrap = n;
      wrap.overflow = Overflow::kWrap;
      rw.map(n.id, rw.to().clone(wrap, rw.mapped_operands(n)));
      ++st.rewrites;
    } else if (decided) {
      rw.map(n.id, rw.to().constant(*decided ? 1 : 0, kBit));
      ++st.rewrites;
    } else {
      rw.copy(n);
    }
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
