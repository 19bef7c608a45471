#include "rtl_gen/ir/value_ranges.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "rtl_gen/ir/interpreter.hpp"

namespace mppi::rtl {
namespace {

constexpr i128 kHuge = i128{1} << 125;  // beyond every format's raw range

ValueRange whole(Format f) { return {min_raw(f), max_raw(f)}; }

// x (fraction count fx) on the grid of fraction count f with resize's rounding, before any
// overflow: monotone in x. Values beyond every format come back as +-kHuge.
i128 aligned(i128 x, int fx, int f, Round r) {
  const int s = fx - f;
  if (s > 0) {
    if (s >= 127) return x < 0 ? -1 : 0;  // |x| < 2^126: the floor is the sign (half up adds 0 or 1)
    const i128 q = x >> s;
    return r == Round::kHalfUp ? q + ((x >> (s - 1)) & 1) : q;
  }
  const int up = -s;
  if (x == 0) return 0;
  if (up >= 125 || x >= (i128{1} << (125 - up)) || x < -(i128{1} << (125 - up))) return x < 0 ? -kHuge : kHuge;
  return static_cast<i128>(static_cast<u128>(x) << up);
}

// The node's op on its operands' interval ends: for ops monotone in each operand, the extremes
// are among the corners (a single corner per end for add, sub, neg, min, max).
ValueRange corners(const Graph& g, const Node& n, const ValueRange& a, const ValueRange& b) {
  i128 lo = 0, hi = 0;
  bool first = true;
  for (i128 x : {a.lo, a.hi})
    for (i128 y : {b.lo, b.hi}) {
      const std::array<i128, 2> v{x, y};
      const i128 r = evaluate_node(g, n.id, v);
      lo = first ? r : std::min(lo, r);
      hi = first ? r : std::max(hi, r);
      first = false;
    }
  return {lo, hi};
}

ValueRange resize_range(const Graph& g, const Node& n, const ValueRange& a) {
  const int fa = g.node(n.operands[0]).fmt.f;
  const i128 lo = aligned(a.lo, fa, n.fmt.f, n.round), hi = aligned(a.hi, fa, n.fmt.f, n.round);
  const i128 mn = min_raw(n.fmt), mx = max_raw(n.fmt);
  if (n.overflow == Overflow::kSat) return {std::clamp(lo, mn, mx), std::clamp(hi, mn, mx)};
  if (lo >= mn && hi <= mx) return {lo, hi};
  return whole(n.fmt);  // wraps somewhere
}

ValueRange range_of(const Graph& g, const Node& n, const std::vector<ValueRange>& r) {
  auto op = [&](std::size_t i) -> const ValueRange& { return r[static_cast<std::size_t>(n.operands[i])]; };
  switch (n.op) {
    case Op::kInput: return whole(n.fmt);
    case Op::kConst: return {n.value, n.value};
    case Op::kAdd:
    case Op::kSub:
    case Op::kMul:
    case Op::kMin:
    case Op::kMax: return corners(g, n, op(0), op(1));
    case Op::kNeg: return {-op(0).hi, -op(0).lo};
    case Op::kResize: return resize_range(g, n, op(0));
    case Op::kScalePow2:
    case Op::kOutput: return op(0);
    case Op::kLt:
    case Op::kLe: {
      const int d = decided_compare(g, n.id, r);
      return d < 0 ? ValueRange{0, 1} : ValueRange{d, d};
    }
    case Op::kSelect: {
      const ValueRange& c = op(0);
      if (c.lo == c.hi) return c.lo != 0 ? op(1) : op(2);
      return {std::min(op(1).lo, op(2).lo), std::max(op(1).hi, op(2).hi)};
    }
    case Op::kShr: {  // unsigned words: monotone
      const std::array<i128, 1> lo{op(0).lo}, hi{op(0).hi};
      return {evaluate_node(g, n.id, lo), evaluate_node(g, n.id, hi)};
    }
    case Op::kXor:
    case Op::kShl: return whole(n.fmt);
  }
  throw std::logic_error("value_ranges: unknown op");
}

}  // namespace

std::vector<ValueRange> value_ranges(const Graph& g) {
  std::vector<ValueRange> r;
  r.reserve(g.size());
  for (const Node& n : g.nodes()) r.push_back(range_of(g, n, r));
  return r;
}

bool resize_can_overflow(const Graph& g, int id, const std::vector<ValueRange>& ranges) {
  const Node& n = g.node(id);
  if (n.op != Op::kResize) throw std::logic_error("resize_can_overflow: not a resize");
  const ValueRange& a = ranges[static_cast<std::size_t>(n.operands[0])];
  const int fa = g.node(n.operands[0]).fmt.f;
  return aligned(a.lo, fa, n.fmt.f, n.round) < min_raw(n.fmt) || aligned(a.hi, fa, n.fmt.f, n.round) > max_raw(n.fmt);
}

int decided_compare(const Graph& g, int id, const std::vector<ValueRange>& ranges) {
  const Node& n = g.node(id);
  if (n.op != Op::kLt && n.op != Op::kLe) throw std::logic_error("decided_compare: not a comparison");
  const ValueRange& a = ranges[static_cast<std::size_t>(n.operands[0])];
  const ValueRange& b = ranges[static_cast<std::size_t>(n.operands[1])];
  // a < b (or a <= b) for all values when it holds for a's largest and b's smallest; never when
  // it fails for a's smallest and b's largest.
  const std::array<i128, 2> always{a.hi, b.lo}, never{a.lo, b.hi};
  if (evaluate_node(g, id, always) != 0) return 1;
  if (evaluate_node(g, id, never) == 0) return 0;
  return -1;
}

}  // namespace mppi::rtl
