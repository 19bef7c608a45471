#include "rtl_gen/ir/value_ranges.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>

#include "rtl_gen/ir/interpreter.hpp"
#include "rtl_gen/ir/node_plan.hpp"

namespace mppi::rtl {
namespace {

ValueRange whole(Format f) { return {min_raw(f), max_raw(f)}; }

// The node's op on its operands' interval ends: for ops monotone in each operand, the extremes
// are among the corners (a single corner per end for add, sub, neg, min, max; add_sub is
// monotone in a and b for either condition, and the condition's range picks the sum, the
// difference or both).
ValueRange corners(const Graph& g, const Node& n, const std::vector<ValueRange>& r) {
  const std::size_t k = n.operands.size();
  std::optional<ValueRange> out;
  std::array<i128, 3> v{};
  for (unsigned pick = 0; pick < (1u << k); ++pick) {  // bit i: operand i at its high end
    for (std::size_t i = 0; i < k; ++i) {
      const ValueRange& o = r[static_cast<std::size_t>(n.operands[i])];
      v[i] = (pick >> i) & 1 ? o.hi : o.lo;
    }
    const i128 e = evaluate_node(g, n.id, std::span<const i128>(v.data(), k));
    out = out ? ValueRange{std::min(out->lo, e), std::max(out->hi, e)} : ValueRange{e, e};
  }
  return *out;
}

// Rounding and saturation are monotone, so is wrapping where nothing overflows.
ValueRange resize_range(const Graph& g, const Node& n, const std::vector<ValueRange>& r) {
  if (n.overflow == Overflow::kWrap && resize_can_overflow(g, n.id, r)) return whole(n.fmt);
  const ValueRange& a = r[static_cast<std::size_t>(n.operands[0])];
  const std::array<i128, 1> lo{a.lo}, hi{a.hi};
  return {evaluate_node(g, n.id, lo), evaluate_node(g, n.id, hi)};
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
    case Op::kMax:
    case Op::kAddSub: return corners(g, n, r);
    case Op::kNeg: return {-op(0).hi, -op(0).lo};
    case Op::kResize: return resize_range(g, n, r);
    case Op::kScalePow2:
    case Op::kOutput: return op(0);
    case Op::kLt:
    case Op::kLe: {
      const std::optional<bool> d = decided_compare(g, n.id, r);
      return d ? ValueRange{*d, *d} : ValueRange{0, 1};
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
  const ValueRange& a = ranges[static_cast<std::size_t>(g.node(id).operands[0])];
  const ResizePlan p = plan_resize(g, id, a.lo, a.hi);
  return p.leaves_high || p.leaves_low;
}

std::optional<bool> decided_compare(const Graph& g, int id, const std::vector<ValueRange>& ranges) {
  const Node& n = g.node(id);
  if (n.op != Op::kLt && n.op != Op::kLe) throw std::logic_error("decided_compare: not a comparison");
  const ValueRange& a = ranges[static_cast<std::size_t>(n.operands[0])];
  const ValueRange& b = ranges[static_cast<std::size_t>(n.operands[1])];
  return known_compare(g, id, a.lo, a.hi, b.lo, b.hi);
}

}  // namespace mppi::rtl
