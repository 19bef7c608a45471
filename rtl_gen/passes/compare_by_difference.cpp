#include "rtl_gen/passes/compare_by_difference.hpp"

#include <map>
#include <utility>

#include "rtl_gen/ir/node_plan.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

// For each le / lt node: the sub it can test instead (-1: none). le(a, b) needs sub(b, a),
// lt(a, b) needs sub(a, b).
std::vector<int> differences(const Graph& g) {
  std::map<std::pair<int, int>, int> subs;  // (minuend, subtrahend) -> sub
  for (const Node& n : g.nodes())
    if (n.op == Op::kSub && n.fmt.is_signed) subs.emplace(std::make_pair(n.operands[0], n.operands[1]), n.id);
  std::vector<int> diff(g.size(), -1);
  for (const Node& n : g.nodes()) {
    if ((n.op != Op::kLe && n.op != Op::kLt) || is_sign_test(g, n.id)) continue;
    const int a = n.operands[0], b = n.operands[1];
    const auto it = n.op == Op::kLe ? subs.find({b, a}) : subs.find({a, b});
    if (it != subs.end()) diff[static_cast<std::size_t>(n.id)] = it->second;
  }
  return diff;
}

}  // namespace

PassStats compare_by_difference(Graph& g) {
  PassStats st{"compare_by_difference", g.size(), 0, 0};
  const std::vector<int> diff = differences(g);
  Rewriter rw(g);
  std::vector<bool> early(g.size(), false);  // a sub already built for an earlier comparison
  for (const Node& n : g.nodes()) {
    const auto i = static_cast<std::size_t>(n.id);
    if (early[i]) continue;
    if (diff[i] < 0) {
      rw.copy(n);
      continue;
    }
    const Node& sub = g.node(diff[i]);
    const auto s = static_cast<std::size_t>(sub.id);
    if (s > i && !early[s]) {  // the sub comes later: build it here, once (its operands are the comparison's)
      rw.copy(sub);
      early[s] = true;
    }
    Node zero_proto = sub;
    zero_proto.op = Op::kConst;
    zero_proto.value = 0;
    zero_proto.name = n.name + "_zero";
    const int zero = rw.to().clone(zero_proto, {});
    const int d = rw.mapped(sub.id);
    rw.map(n.id, rw.to().clone(n, n.op == Op::kLe ? std::vector<int>{zero, d} : std::vector<int>{d, zero}));
    ++st.rewrites;
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
