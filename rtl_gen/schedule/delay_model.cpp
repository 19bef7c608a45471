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

// A comparison of a and b: against a constant (only the other side varies) or of two signals.
double compare_ns(const Graph& g, int a, int b, const DelayModel& m) {
  const int w = compare_width(g, a, b);
  if ((g.node(a).op == Op::kConst) != (g.node(b).op == Op::kConst))
    return m.compare_const_base_ns + m.compare_const_per_bit_ns * w;
  return comparator_ns(w, m);
}

// Every user of node `id`, looking through wiring (resizes that only truncate or wrap, scale_pow2,
// constant shifts), is a multiply: Yosys then packs the register after the product into those
// DSPs' input registers (AREG / BREG), not into the producing DSP's MREG.
bool is_wiring(const Graph& g, const Node& n) {
  if (n.op == Op::kScalePow2 || n.op == Op::kShl || n.op == Op::kShr) return true;
  if (n.op != Op::kResize) return false;
  const ResizePlan p = plan_resize(g, n.id);
  return !p.round_bit && !p.saturates();
}

bool feeds_only_multiplies(const Graph& g, int id) {
  bool any = false;
  for (const Node& u : g.nodes()) {
    if (std::find(u.operands.begin(), u.operands.end(), id) == u.operands.end()) continue;
    if (u.op != Op::kMul && !(is_wiring(g, u) && feeds_only_multiplies(g, u.id))) return false;
    any = true;
  }
  return any;
}

}  // namespace

int behind_wiring(const Graph& g, int id) {
  while (is_wiring(g, g.node(id))) id = g.node(id).operands[0];
  return id;
}

double shared_add_sub_ns(const Graph& g, int select_id, const DelayModel& m) {
  const Node& s = g.node(select_id);
  if (s.op != Op::kSelect) return 0.0;
  const Node& p = g.node(behind_wiring(g, s.operands[1]));
  const Node& q = g.node(behind_wiring(g, s.operands[2]));
  const bool pair = (p.op == Op::kAdd && q.op == Op::kSub) || (p.op == Op::kSub && q.op == Op::kAdd);
  if (!pair || p.operands != q.operands) return 0.0;
  return m.shared_add_sub_adders * std::max(node_delay_ns(g, p.id, m), node_delay_ns(g, q.id, m));
}

double stage_budget_ns(double period_ns, const DelayModel& m) { return period_ns - m.clock_to_q_ns - m.setup_ns; }

double adder_ns(int width, const DelayModel& m) { return m.carry_base_ns + m.carry_per_bit_ns * width; }
double comparator_ns(int width, const DelayModel& m) { return m.compare_base_ns + m.compare_per_bit_ns * width; }

int magnitude_bits(const Graph& g, int id) {
  const Node& n = g.node(id);
  if (n.op == Op::kConst) return std::max(1, bits_of(n.value));
  return std::max(1, n.fmt.w - (n.fmt.is_signed ? 1 : 0));
}

MulTiling mul_tiling(const Graph& g, int mul_id, const DelayModel& m) {
  const Node& n = g.node(mul_id);
  const int b0 = magnitude_bits(g, n.operands[0]), b1 = magnitude_bits(g, n.operands[1]);
  const MulTiling t0{0, pieces(b0, m.dsp_a_bits), pieces(b1, m.dsp_b_bits)};
  const MulTiling t1{1, pieces(b1, m.dsp_a_bits), pieces(b0, m.dsp_b_bits)};
  return t1.tiles() < t0.tiles() ? t1 : t0;
}

bool registered_multiply(const Graph& g, int id, const DelayModel& m) {
  return g.node(id).op == Op::kMul && mul_tiling(g, id, m).tiles() == 1;
}

double register_ready_ns(const Graph& g, int operand, int distance, const DelayModel& m) {
  if (distance >= m.srl_min_distance) return m.srl_out_ns * m.chaining.register_out;
  return distance == 1 && registered_multiply(g, operand, m) ? m.dsp_out_ns * m.chaining.register_out : 0.0;
}

double slowest_register_ns(const DelayModel& m) { return std::max(m.dsp_out_ns, m.srl_out_ns) * m.chaining.register_out; }

double chaining_factor(Op op, const DelayModel::Chaining& c) {
  switch (op) {
    case Op::kAdd:
    case Op::kSub:
    case Op::kAddSub:
    case Op::kNeg: return c.adder;
    case Op::kLt:
    case Op::kLe:
    case Op::kMin:
    case Op::kMax: return c.compare;
    case Op::kSelect:
    case Op::kXor: return c.lut;
    case Op::kMul: return c.dsp;
    case Op::kResize: return c.resize;
    default: return 1.0;  // wiring
  }
}

double node_delay_ns(const Graph& g, int id, const DelayModel& m, const std::vector<int>* demand) {
  return chaining_factor(g.node(id).op, m.chaining) * own_delay_ns(g, id, m, demand);
}

double own_delay_ns(const Graph& g, int id, const DelayModel& m, const std::vector<int>* demand) {
  const Node& n = g.node(id);
  const int demanded = demand ? (*demand)[static_cast<std::size_t>(id)] : 0;
  const int built_width = demanded > 0 ? std::min(n.fmt.w, demanded) : n.fmt.w;
  switch (n.op) {
    case Op::kInput:
    case Op::kConst:
    case Op::kScalePow2:
    case Op::kShl:
    case Op::kShr:
    case Op::kOutput: return 0.0;
    case Op::kSelect: return m.select_ns;
    case Op::kXor: return m.xor_ns;
    case Op::kAdd:
    case Op::kSub:
    case Op::kAddSub:  // the condition enters the same LUT level as the operand bits
    case Op::kNeg: return adder_ns(built_width, m);
    case Op::kLt:
    case Op::kLe:
      if (known_compare(g, id)) return 0.0;  // a constant
      if (is_sign_test(g, id)) return 0.0;   // a sign bit (compare_by_difference.hpp)
      return compare_ns(g, n.operands[0], n.operands[1], m);
    case Op::kMin:
    case Op::kMax: return compare_ns(g, n.operands[0], n.operands[1], m) + m.minmax_mux_ns;
    case Op::kMul: {
      const int tiles = mul_tiling(g, id, m).tiles();
      if (tiles > 1) return m.dsp_comb_ns + m.dsp_cascade_ns * (tiles - 1);
      return feeds_only_multiplies(g, id) ? m.dsp_comb_ns + m.dsp_b_setup_ns : m.dsp_setup_ns;
    }
    case Op::kResize: {
      const ResizePlan p = plan_resize(g, id);
      double d = p.round_bit ? adder_ns(p.compared.w, m) : 0.0;
      if (p.saturates()) d += comparator_ns(p.compared.w, m) + m.saturate_mux_ns;
      return d;
    }
  }
  return 0.0;
}

}  // namespace mppi::rtl
