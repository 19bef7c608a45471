// Local identities that forward an operand in place of a node.
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

// The new id that can stand for old node n, or -1.
int forwarded(const Graph& to, const Node& n, const std::vector<int>& ops) {
  switch (n.op) {
    case Op::kResize:  // same w, f and signedness: no bit dropped, nothing out of range
      return to.node(ops[0]).fmt == n.fmt ? ops[0] : -1;
    case Op::kScalePow2: return n.amount == 0 ? ops[0] : -1;
    case Op::kSelect: {
      const Node& c = to.node(ops[0]);
      if (c.op == Op::kConst) return c.value != 0 ? ops[1] : ops[2];
      return ops[1] == ops[2] ? ops[1] : -1;
    }
    case Op::kMin:
    case Op::kMax: {
      if (ops[0] == ops[1]) return ops[0];
      // Against the format's own end (e.g. max(unsigned x, 0)): x itself. Operands share n's format.
      const i128 end = n.op == Op::kMax ? min_raw(n.fmt) : max_raw(n.fmt);
      for (int i = 0; i < 2; ++i) {
        const Node& c = to.node(ops[static_cast<std::size_t>(i)]);
        if (c.op == Op::kConst && c.value == end) return ops[static_cast<std::size_t>(1 - i)];
      }
      return -1;
    }
    default: return -1;
  }
}

}  // namespace

PassStats simplify(Graph& g) {
  PassStats st{"simplify", g.size(), 0, 0};
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    const int f = forwarded(rw.to(), n, rw.mapped_operands(n));
    if (f < 0) {
      rw.copy(n);
    } else {
      rw.map(n.id, f);
      ++st.rewrites;
    }
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
