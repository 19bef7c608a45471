// Common-subexpression elimination by structural hashing.
#include <algorithm>
#include <map>
#include <tuple>

#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

// Everything that determines a node's value, given its (new) operands. The format is part of
// it only where it is an attribute (Const, Resize); elsewhere it follows from the operands.
struct Key {
  Op op = Op::kConst;
  std::vector<int> operands;
  int w = 0, f = 0;
  bool is_signed = false;
  i128 value = 0;
  int amount = 0;
  Round round = Round::kTrunc;
  Overflow overflow = Overflow::kWrap;

  friend bool operator<(const Key& a, const Key& b) {
    return std::tie(a.op, a.operands, a.w, a.f, a.is_signed, a.value, a.amount, a.round, a.overflow) <
           std::tie(b.op, b.operands, b.w, b.f, b.is_signed, b.value, b.amount, b.round, b.overflow);
  }
};

Key key_of(const Node& n, std::vector<int> ops) {
  Key k;
  k.op = n.op;
  k.operands = std::move(ops);
  if (is_commutative(n.op)) std::sort(k.operands.begin(), k.operands.end());
  if (n.op == Op::kConst || n.op == Op::kResize) {
    k.w = n.fmt.w;
    k.f = n.fmt.f;
    k.is_signed = n.fmt.is_signed;
  }
  k.value = n.value;
  k.amount = n.amount;
  k.round = n.round;
  k.overflow = n.overflow;
  return k;
}

}  // namespace

PassStats eliminate_common_subexpressions(Graph& g) {
  PassStats st{"cse", g.size(), 0, 0};
  Rewriter rw(g);
  std::map<Key, int> seen;
  for (const Node& n : g.nodes()) {
    if (n.op == Op::kInput || n.op == Op::kOutput) {
      rw.copy(n);
      continue;
    }
    Key k = key_of(n, rw.mapped_operands(n));
    const auto it = seen.find(k);
    if (it != seen.end()) {
      rw.map(n.id, it->second);
      ++st.rewrites;
    } else {
      seen.emplace(std::move(k), rw.copy(n));
    }
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
