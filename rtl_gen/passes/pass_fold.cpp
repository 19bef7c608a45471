// Constant folding.
#include <vector>

#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {

PassStats fold_constants(Graph& g) {
  PassStats st{"fold_constants", g.size(), 0, 0};
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    const std::vector<int> ops = rw.mapped_operands(n);
    bool all_const = n.op != Op::kInput && n.op != Op::kConst && n.op != Op::kOutput;
    std::vector<i128> values;
    for (int o : ops) {
      const Node& m = rw.to().node(o);
      all_const = all_const && m.op == Op::kConst;
      values.push_back(m.value);
    }
    if (!all_const) {
      rw.copy(n);
      continue;
    }
    // A mapped constant has its old node's format, so the old node evaluates on these values.
    Node c;
    c.op = Op::kConst;
    c.value = evaluate_node(g, n.id, values);
    c.fmt = n.fmt;
    c.name = n.name;
    rw.map(n.id, rw.to().clone(c, {}));
    ++st.rewrites;
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
