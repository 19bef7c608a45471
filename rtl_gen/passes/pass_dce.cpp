// Dead-node elimination.
#include <vector>

#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {

PassStats eliminate_dead_nodes(Graph& g) {
  PassStats st{"dce", g.size(), 0, 0};
  std::vector<bool> live(g.size(), false);
  for (std::size_t i = g.size(); i-- > 0;) {  // users come after their operands
    const Node& n = g.nodes()[i];
    if (n.op == Op::kOutput || n.op == Op::kInput) live[i] = true;
    if (live[i])
      for (int o : n.operands) live[static_cast<std::size_t>(o)] = true;
  }
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    if (live[static_cast<std::size_t>(n.id)]) {
      rw.copy(n);
    } else {
      ++st.rewrites;
    }
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
