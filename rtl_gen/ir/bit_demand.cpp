#include "rtl_gen/ir/bit_demand.hpp"

#include <algorithm>

#include "rtl_gen/ir/node_plan.hpp"

namespace mppi::rtl {
namespace {

int clamp_bits(int bits, int width) { return std::clamp(bits, 0, width); }

}  // namespace

int operand_demand(const Graph& g, int user, std::size_t operand_index, int user_bits) {
  if (user_bits <= 0) return 0;
  const Node& u = g.node(user);
  const Format f = g.node(u.operands[operand_index]).fmt;
  const int full = f.w;
  const int k = user_bits;
  switch (u.op) {
    case Op::kAdd:
    case Op::kSub: return clamp_bits(k - (u.fmt.f - f.f), full);  // the operand is aligned left by that
    case Op::kAddSub: return operand_index == 0 ? full : clamp_bits(k - (u.fmt.f - f.f), full);
    case Op::kMul:
    case Op::kNeg:
    case Op::kScalePow2:
    case Op::kXor: return clamp_bits(k, full);
    case Op::kSelect: return operand_index == 0 ? full : clamp_bits(k, full);
    case Op::kShl: return clamp_bits(k - u.amount, full);
    case Op::kShr: return clamp_bits(k + u.amount, full);
    case Op::kResize: {
      const ResizePlan p = plan_resize(g, user);
      if (p.saturates()) return full;
      return clamp_bits(k + p.shift, full);  // floor shift reads k bits above the dropped ones
    }
    case Op::kLt:
    case Op::kLe:
      if (known_compare(g, user)) return 0;
      // A sign test reads its signed operand's top bit, never the zero it is compared with.
      if (is_sign_test(g, user)) return g.node(u.operands[operand_index]).op == Op::kConst ? 0 : full;
      return full;
    default: return full;  // min, max, outputs: the whole value
  }
}

std::vector<int> demanded_bits(const Graph& g) {
  std::vector<int> demand(g.size(), 0);
  for (std::size_t i = g.size(); i-- > 0;) {  // users come after their operands
    const Node& n = g.nodes()[i];
    const int own = n.op == Op::kOutput ? n.fmt.w : demand[i];
    if (n.op == Op::kOutput) demand[i] = own;
    for (std::size_t j = 0; j < n.operands.size(); ++j) {
      int& d = demand[static_cast<std::size_t>(n.operands[j])];
      d = std::max(d, operand_demand(g, n.id, j, own));
    }
  }
  return demand;
}

}  // namespace mppi::rtl
