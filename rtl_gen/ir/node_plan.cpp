#include "rtl_gen/ir/node_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace mppi::rtl {
namespace {

i128 floor_shift(i128 v, int s) { return v >> std::min(s, 127); }

// hls::resize_raw's rounding step for a right shift s > 0: monotone in v.
i128 rounded(i128 v, int s, bool half_up) { return floor_shift(v, s) + (half_up ? (floor_shift(v, s - 1) & 1) : 0); }

}  // namespace

ResizePlan plan_resize(const Graph& g, int id) {
  if (g.node(id).op != Op::kResize) throw std::logic_error("plan_resize: node " + std::to_string(id) + " is not a resize");
  const Format a = g.node(g.node(id).operands[0]).fmt;
  return plan_resize(g, id, min_raw(a), max_raw(a));
}

ResizePlan plan_resize(const Graph& g, int id, i128 lo, i128 hi) {
  const Node& n = g.node(id);
  if (n.op != Op::kResize) throw std::logic_error("plan_resize: node " + std::to_string(id) + " is not a resize");
  const Format a = g.node(n.operands[0]).fmt;
  const Format o = n.fmt;
  ResizePlan p;
  p.shift = a.f - o.f;
  if (p.shift >= 0) {
    const bool half_up = n.round == Round::kHalfUp && p.shift > 0;
    // The rounding bit of an unsigned operand beyond its width is always 0.
    p.round_bit = half_up && (a.is_signed || p.shift - 1 < a.w);
    const i128 rlo = p.shift == 0 ? lo : rounded(lo, p.shift, half_up);
    const i128 rhi = p.shift == 0 ? hi : rounded(hi, p.shift, half_up);
    p.compared = format_for_range(rlo, rhi, 0);
    p.high = max_raw(o);
    p.low = min_raw(o);
    p.leaves_high = rhi > p.high;
    p.leaves_low = rlo < p.low;
  } else {
    // x 2^k exceeds max iff x > floor(max / 2^k); below min iff x < ceil(min / 2^k).
    const int k = -p.shift;
    p.compared = a;
    p.high = floor_shift(max_raw(o), k);
    p.low = -floor_shift(-min_raw(o), k);
    p.leaves_high = hi > p.high;
    p.leaves_low = lo < p.low;
  }
  const bool sat = n.overflow == Overflow::kSat;
  p.sat_high = sat && p.leaves_high;
  p.sat_low = sat && p.leaves_low;
  return p;
}

std::optional<bool> known_compare(const Graph& g, int id) {
  const Node& n = g.node(id);
  if (n.op != Op::kLt && n.op != Op::kLe) return std::nullopt;
  // Constants are points, not their formats' ranges.
  const auto lo = [&](int o) { return g.node(o).op == Op::kConst ? g.node(o).value : min_raw(g.node(o).fmt); };
  const auto hi = [&](int o) { return g.node(o).op == Op::kConst ? g.node(o).value : max_raw(g.node(o).fmt); };
  const int a = n.operands[0], b = n.operands[1];
  return known_compare(g, id, lo(a), hi(a), lo(b), hi(b));
}

std::optional<bool> known_compare(const Graph& g, int id, i128 a_lo, i128 a_hi, i128 b_lo, i128 b_hi) {
  const Node& n = g.node(id);
  if (n.op != Op::kLt && n.op != Op::kLe) return std::nullopt;
  const int fa = g.node(n.operands[0]).fmt.f, fb = g.node(n.operands[1]).fmt.f;
  const int top_vs_bottom = compare_scaled(a_hi, fa, b_lo, fb);  // a's largest vs b's smallest
  const int bottom_vs_top = compare_scaled(a_lo, fa, b_hi, fb);
  if (n.op == Op::kLt) {
    if (top_vs_bottom < 0) return true;
    if (bottom_vs_top >= 0) return false;
  } else {
    if (top_vs_bottom <= 0) return true;
    if (bottom_vs_top > 0) return false;
  }
  return std::nullopt;
}

bool is_sign_test(const Graph& g, int id) {
  const Node& n = g.node(id);
  const auto zero = [&](int o) { return g.node(o).op == Op::kConst && g.node(o).value == 0; };
  if (n.op == Op::kLt) return g.node(n.operands[0]).fmt.is_signed && zero(n.operands[1]);
  if (n.op == Op::kLe) return zero(n.operands[0]) && g.node(n.operands[1]).fmt.is_signed;
  return false;
}

}  // namespace mppi::rtl
