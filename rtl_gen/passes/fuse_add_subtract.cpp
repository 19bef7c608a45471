#include "rtl_gen/passes/fuse_add_subtract.hpp"

#include <optional>

#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

// One branch of a select: the add or sub it computes, and the resize between them (or -1).
struct Branch {
  int arith = -1, resize = -1;
};

bool only_user(const std::vector<std::vector<int>>& users, int id, int user) {
  const auto& u = users[static_cast<std::size_t>(id)];
  return u.size() == 1 && u[0] == user;
}

std::optional<Branch> branch_of(const Graph& g, const std::vector<std::vector<int>>& users, int sel, int id) {
  if (!only_user(users, id, sel)) return std::nullopt;
  Branch b;
  if (g.node(id).op == Op::kResize) {
    b.resize = id;
    id = g.node(id).operands[0];
    if (!only_user(users, id, b.resize)) return std::nullopt;
  }
  const Op op = g.node(id).op;
  if (op != Op::kAdd && op != Op::kSub) return std::nullopt;
  b.arith = id;
  return b;
}

bool same_resize(const Node& p, const Node& q) {
  return p.fmt == q.fmt && p.round == q.round && p.overflow == q.overflow;
}

// The (true, false) branches of select `sel` when it picks between a + b and a - b of the same
// operands, else nothing.
std::optional<std::pair<Branch, Branch>> fusable(const Graph& g, const std::vector<std::vector<int>>& users, const Node& sel) {
  if (sel.op != Op::kSelect) return std::nullopt;
  const auto t = branch_of(g, users, sel.id, sel.operands[1]);
  const auto f = branch_of(g, users, sel.id, sel.operands[2]);
  if (!t || !f || t->arith == f->arith) return std::nullopt;
  const Node &p = g.node(t->arith), &q = g.node(f->arith);
  if (p.op == q.op || p.operands != q.operands) return std::nullopt;
  const Format fused = add_sub_format(g.node(p.operands[0]).fmt, g.node(p.operands[1]).fmt);
  if (t->resize < 0 && f->resize < 0) {
    if (!(fused == sel.fmt)) return std::nullopt;  // the select's format must be add_sub's
  } else if (t->resize < 0 || f->resize < 0 || !same_resize(g.node(t->resize), g.node(f->resize))) {
    return std::nullopt;
  }
  return std::make_pair(*t, *f);
}

}  // namespace

PassStats fuse_add_subtract(Graph& g) {
  PassStats st{"fuse_add_subtract", g.size(), 0, 0};
  const auto users = user_lists(g);
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    const auto pair = fusable(g, users, n);
    if (!pair) {
      rw.copy(n);
      continue;
    }
    const auto [t, f] = *pair;
    const Node& arith = g.node(t.arith);
    int cond = rw.mapped(n.operands[0]);
    if (arith.op == Op::kSub) {  // cond ? a - b : a + b: the sum is taken when cond is 0
      Node one;
      one.op = Op::kConst;
      one.value = 1;
      one.fmt = kBit;
      one.name = n.name + "_one";
      Node inverted;
      inverted.op = Op::kXor;
      inverted.name = n.name + "_not";
      cond = rw.to().clone(inverted, {cond, rw.to().clone(one, {})});
    }
    Node fused = arith;
    fused.op = Op::kAddSub;
    fused.name = arith.name.substr(0, arith.name.rfind('.') + 1) + "add_sub";
    int id = rw.to().clone(fused, {cond, rw.mapped(arith.operands[0]), rw.mapped(arith.operands[1])});
    if (t.resize >= 0) id = rw.to().clone(g.node(t.resize), {id});
    rw.map(n.id, id);
    ++st.rewrites;
  }
  g = rw.finish();
  if (st.rewrites > 0) {  // one inverted condition per select condition; the old pairs are dead
    eliminate_common_subexpressions(g);
    eliminate_dead_nodes(g);
  }
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
