#include "rtl_gen/schedule/delay_model.hpp"

#include <algorithm>
#include <bit>

#include "rtl_gen/ir/node_plan.hpp"

namespace mppi::rtl {
namespace {

int bits_of(i128 v) {  // bits of |v| as a signed magnitude: v >= 0: bit width of v; v < 0: of ~v
  const u128 m = v < 0 ? static_cast<u128>(~v) : static_cast<u128>(v);
  const auto hi = static_cast<uint64_t>(m >> 64);
  return hi != 0 ? 64 + std::bit_width(hi) : std::bit_width(static_cast<uint64_t>(m));
}

int pieces(int bits, int per_piece) { return std::max(1, (bits + per_piece - 1) / per_piece); }

// The width a comparator of a and b works on: the aligned operands, one more bit when an
// unsigned one meets a signed one; against a constant, the other operand's width (the
// constant's aligned low bits are known, so they fold away).
int compare_width(const Graph& g, int a, int b) {
  const Format fa = g.node(a).fmt, fb = g.node(b).fmt;
  const bool mixed = fa.is_signed != fb.is_signed;
  const bool ca = g.node(a).op == Op::kConst, cb = g.node(b).op == Op::kConst;
  if (ca != cb) return (ca ? fb.w : fa.w) + (mixed ? 1 : 0);
  const int f = std::max(fa.f, fb.f);
  const int wa = fa.w + (f - fa.f) + (mixed && !fa.is_signed ? 1 : 0);
  const int wb = fb.w + (f - fb.f) + (mixed && !fb.is_signed ? 1 : 0);
  return std::max(wa, wb);
}

}  // namespace

double adder_ns(int width, const DelayModel& m) { return m.carry_base_ns + m.carry_per_bit_ns * width; }
double comparator_ns(int width, const DelayModel& m) { return adder_ns(width, m); }

int magnitude_bits(const Graph& g, int id) {
  const Node& n = g.node(id);
  if (n.op == Op::kConst) return std::max(1, bits_of(n.value));
  return std::max(1, n.fmt.w - (n.fmt.is_signed ? 1 : 0));
}

int MulTiling::levels() const {
  int l = 0;
  while ((1 << l) < tiles()) ++l;
  return l;
}

MulTiling mul_tiling(const Graph& g, int mul_id, const DelayModel& m) {
  const Node& n = g.node(mul_id);
  const int b0 = magnitude_bits(g, n.operands[0]), b1 = magnitude_bits(g, n.operands[1]);
  const MulTiling t0{0, pieces(b0, m.dsp_a_bits), pieces(b1, m.dsp_b_bits)};
  const MulTiling t1{1, pieces(b1, m.dsp_a_bits), pieces(b0, m.dsp_b_bits)};
  return t1.tiles() < t0.tiles() ? t1 : t0;
}

double node_delay_ns(const Graph& g, int id, const DelayModel& m) {
  const Node& n = g.node(id);
  switch (n.op) {
    case Op::kInput:
    case Op::kConst:
    case Op::kScalePow2:
    case Op::kShl:
    case Op::kShr:
    case Op::kOutput: return 0.0;
    case Op::kSelect:
    case Op::kXor: return m.lut_ns;
    case Op::kAdd:
    case Op::kSub:
    case Op::kNeg: return adder_ns(n.fmt.w, m);
    case Op::kLt:
    case Op::kLe:
      if (known_compare(g, id)) return 0.0;  // a constant
      return comparator_ns(compare_width(g, n.operands[0], n.operands[1]), m);
    case Op::kMin:
    case Op::kMax: return comparator_ns(n.fmt.w, m) + m.lut_ns;
    case Op::kMul: return m.dsp_ns + m.dsp_level_ns * mul_tiling(g, id, m).levels();
    case Op::kResize: {
      const ResizePlan p = plan_resize(g, id);
      double d = p.round_bit ? adder_ns(p.compared.w, m) : 0.0;
      if (p.saturates()) d += comparator_ns(p.compared.w, m) + m.lut_ns;
      return d;
    }
  }
  return 0.0;
}

}  // namespace mppi::rtl
