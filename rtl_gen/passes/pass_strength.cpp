// Constant-multiply strength reduction: x * c as a sum of shifted copies of x, one per non-zero
// digit of c's canonical signed-digit (non-adjacent) form.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

struct Digit {
  int position;  // weight 2^position of the raw integer
  int sign;      // +1 or -1
};

// Non-adjacent form of c != 0, most significant digit first: the fewest non-zero digits.
std::vector<Digit> naf(i128 c) {
  std::vector<Digit> d;
  // |c| < 2^126, so the digit recurrence cannot overflow (it may need one position more).
  for (int pos = 0; c != 0; ++pos, c >>= 1) {
    if ((c & 1) != 0) {
      const int s = (c & 3) == 1 ? 1 : -1;  // c mod 4 == 1: +1, == 3: -1
      d.push_back({pos, s});
      c -= s;
    }
  }
  return {d.rbegin(), d.rend()};
}

// The order of the terms: the first positive digit starts the sum (so no negation is needed
// unless every digit is negative), the rest follow most significant first.
std::vector<Digit> ordered(std::vector<Digit> d) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i].sign > 0) {
      std::rotate(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(i), d.begin() + static_cast<std::ptrdiff_t>(i) + 1);
      break;
    }
  }
  return d;
}

// Whether the shift-add form stays within the IR's widths (the formats it will derive).
bool fits_widths(Format x, int fc, const std::vector<Digit>& d) {
  try {
    Format acc = scale_pow2_format(x, d[0].position - fc);
    if (d[0].sign < 0) acc = neg_format(acc);
    for (std::size_t i = 1; i < d.size(); ++i) {
      const Format t = scale_pow2_format(x, d[i].position - fc);
      acc = d[i].sign > 0 ? add_format(acc, t) : sub_format(acc, t);
    }
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// Emits x * c 2^-fc as shifts and adds, named after the multiply; returns the sum's id.
int emit(Graph& to, int x, int fc, const std::vector<Digit>& d, const std::string& name) {
  auto node = [&](Op op, std::vector<int> ops, int amount, const char* label) {
    Node n;
    n.op = op;
    n.amount = amount;
    n.name = name + "." + label;
    return to.clone(n, std::move(ops));
  };
  const auto term = [&](const Digit& digit) { return node(Op::kScalePow2, {x}, digit.position - fc, "csd_shift"); };
  int acc = term(d[0]);
  if (d[0].sign < 0) acc = node(Op::kNeg, {acc}, 0, "csd_neg");
  for (std::size_t i = 1; i < d.size(); ++i) {
    acc = node(d[i].sign > 0 ? Op::kAdd : Op::kSub, {acc, term(d[i])}, 0, d[i].sign > 0 ? "csd_add" : "csd_sub");
  }
  return acc;
}

}  // namespace

PassStats reduce_constant_multiplies(Graph& g, const StrengthOptions& opt) {
  PassStats st{"strength_reduction", g.size(), 0, 0};
  const auto users = user_lists(g);
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    if (n.op != Op::kMul || !value_only_users(g, users[static_cast<std::size_t>(n.id)])) {
      rw.copy(n);
      continue;
    }
    const std::vector<int> ops = rw.mapped_operands(n);
    const Graph& to = rw.to();
    const int k = to.node(ops[1]).op == Op::kConst ? 1 : (to.node(ops[0]).op == Op::kConst ? 0 : -1);
    if (k < 0) {
      rw.copy(n);
      continue;
    }
    const Node& c = to.node(ops[static_cast<std::size_t>(k)]);
    const int x = ops[static_cast<std::size_t>(1 - k)];
    if (c.value == 0) {  // x * 0: a zero in any format will do for value-only users
      Node z;
      z.op = Op::kConst;
      z.fmt = n.fmt;
      z.name = n.name;
      rw.map(n.id, rw.to().clone(z, {}));
      ++st.rewrites;
      continue;
    }
    const std::vector<Digit> d = ordered(naf(c.value));
    const int adders = static_cast<int>(d.size()) - 1 + (d[0].sign < 0 ? 1 : 0);
    if (adders > opt.max_adders || !fits_widths(to.node(x).fmt, c.fmt.f, d)) {
      rw.copy(n);
      continue;
    }
    rw.map(n.id, emit(rw.to(), x, c.fmt.f, d, n.name));
    ++st.rewrites;
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
