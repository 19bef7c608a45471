#include "rtl_gen/ir/node_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace mppi::rtl {
namespace {

i128 floor_shift(i128 v, int s) { return v >> std::min(s, 127); }

// hls::resize_raw's rounding step for a right shift s > 0: monotone in v.
i128 rounded(i128 v, int s, bool half_up) { return floor_shift(v, s) + (half_up ? (floor_shift(v, s - 1) & 1) : 0); }

// Sign of x 2^-fx - y 2^-fy for any fraction counts (as the interpreter's comparison): the finer
// value is floored to the coarser grid and its dropped bits break a tie.
int compare(i128 x, int fx, i128 y, int fy) {
  if (fx < fy) return -compare(y, fy, x, fx);
  const int d = fx - fy;
  if (d == 0) return (x > y) - (x < y);
  const i128 q = floor_shift(x, d);
  const bool rest = d >= 127 ? x != 0 : (static_cast<u128>(x) & ((u128{1} << d) - 1)) != 0;
  if (q != y) return q < y ? -1 : 1;
  return rest ? 1 : 0;
}

}  // namespace

ResizePlan plan_resize(const Graph& g, int id) {
  const Node& n = g.node(id);
  if (n.op != Op::kResize) throw std::logic_error("plan_resize: node " + std::to_string(id) + " is not a resize");
  const Format a = g.node(n.operands[0]).fmt;
  const Format o = n.fmt;
  const bool sat = n.overflow == Overflow::kSat;
  ResizePlan p;
  p.shift = a.f - o.f;
  if (p.shift >= 0) {
    const bool half_up = n.round == Round::kHalfUp && p.shift > 0;
    // The rounding bit of an unsigned operand beyond its width is always 0.
    p.round_bit = half_up && (a.is_signed || p.shift - 1 < a.w);
    const i128 lo = p.shift == 0 ? min_raw(a) : rounded(min_raw(a), p.shift, half_up);
    const i128 hi = p.shift == 0 ? max_raw(a) : rounded(max_raw(a), p.shift, half_up);
    p.compared = format_for_range(lo, hi, 0);
    p.high = max_raw(o);
    p.low = min_raw(o);
    p.sat_high = sat && hi > p.high;
    p.sat_low = sat && lo < p.low;
  } else {
    // x 2^k exceeds max iff x > floor(max / 2^k); below min iff x < ceil(min / 2^k).
    const int k = -p.shift;
    p.compared = a;
    p.high = floor_shift(max_raw(o), k);
    p.low = -floor_shift(-min_raw(o), k);
    p.sat_high = sat && max_raw(a) > p.high;
    p.sat_low = sat && min_raw(a) < p.low;
  }
  return p;
}

std::optional<bool> known_compare(const Graph& g, int id) {
  const Node& n = g.node(id);
  if (n.op != Op::kLt && n.op != Op::kLe) return std::nullopt;
  const Format a = g.node(n.operands[0]).fmt, b = g.node(n.operands[1]).fmt;
  // Constants are points, not their formats' ranges.
  const auto lo = [&](int i, Format f) { const Node& o = g.node(n.operands[static_cast<std::size_t>(i)]); return o.op == Op::kConst ? o.value : min_raw(f); };
  const auto hi = [&](int i, Format f) { const Node& o = g.node(n.operands[static_cast<std::size_t>(i)]); return o.op == Op::kConst ? o.value : max_raw(f); };
  const int top_vs_bottom = compare(hi(0, a), a.f, lo(1, b), b.f);  // a's largest vs b's smallest
  const int bottom_vs_top = compare(lo(0, a), a.f, hi(1, b), b.f);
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
