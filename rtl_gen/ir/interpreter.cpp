#include "rtl_gen/ir/interpreter.hpp"

#include <stdexcept>

namespace mppi::rtl {
namespace {

using interp_detail::Step;

i128 shifted(i128 v, int s) { return static_cast<i128>(static_cast<u128>(v) << s); }

Step make_step(const Graph& g, const Node& n) {
  Step s;
  s.op = n.op;
  s.out = n.fmt;
  s.round = n.round;
  s.overflow = n.overflow;
  s.value = n.value;
  s.amount = n.amount;
  const auto& o = n.operands;
  if (!o.empty()) s.a = o[0];
  if (o.size() > 1) s.b = o[1];
  if (o.size() > 2) s.c = o[2];
  switch (n.op) {
    case Op::kAdd:
    case Op::kSub:
      s.sa = n.fmt.f - g.node(s.a).fmt.f;
      s.sb = n.fmt.f - g.node(s.b).fmt.f;
      break;
    case Op::kAddSub:  // operands b and c are the addends
      s.sa = n.fmt.f - g.node(s.b).fmt.f;
      s.sb = n.fmt.f - g.node(s.c).fmt.f;
      break;
    case Op::kLt:
    case Op::kLe:
      s.sa = g.node(s.a).fmt.f;
      s.sb = g.node(s.b).fmt.f;
      break;
    case Op::kResize: s.sa = g.node(s.a).fmt.f; break;
    default: break;
  }
  return s;
}

[[gnu::always_inline]] inline i128 eval(const Step& s, i128 x, i128 y, i128 z) {
  switch (s.op) {
    case Op::kInput: throw std::logic_error("evaluate: an input has no operands to evaluate");
    case Op::kConst: return s.value;
    case Op::kAdd: return shifted(x, s.sa) + shifted(y, s.sb);
    case Op::kSub: return shifted(x, s.sa) - shifted(y, s.sb);
    case Op::kAddSub: return x != 0 ? shifted(y, s.sa) + shifted(z, s.sb) : shifted(y, s.sa) - shifted(z, s.sb);
    case Op::kMul: return x * y;
    case Op::kNeg: return -x;
    case Op::kResize: return hls::resize_raw(x, s.sa, s.out, s.round, s.overflow).raw;
    case Op::kScalePow2: return x;
    case Op::kLt: return compare_scaled(x, s.sa, y, s.sb) < 0 ? 1 : 0;
    case Op::kLe: return compare_scaled(x, s.sa, y, s.sb) <= 0 ? 1 : 0;
    case Op::kSelect: return x != 0 ? y : z;
    case Op::kMin: return y < x ? y : x;
    case Op::kMax: return x < y ? y : x;
    case Op::kXor: return x ^ y;  // both within the (unsigned) width
    case Op::kShl:
      return s.amount >= s.out.w ? 0 : static_cast<i128>((static_cast<u128>(x) << s.amount) & ((u128{1} << s.out.w) - 1));
    case Op::kShr: return s.amount >= s.out.w ? 0 : x >> s.amount;
    case Op::kOutput: return x;
  }
  throw std::logic_error("evaluate: unknown op");
}

}  // namespace

i128 evaluate_node(const Graph& g, int id, std::span<const i128> operand_values) {
  const Node& n = g.node(id);
  if (operand_values.size() != n.operands.size()) throw std::invalid_argument("evaluate_node: wrong operand count");
  for (std::size_t i = 0; i < operand_values.size(); ++i) {
    if (!fits(operand_values[i], g.node(n.operands[i]).fmt)) throw std::invalid_argument("evaluate_node: operand outside its format");
  }
  const auto v = [&](std::size_t i) { return i < operand_values.size() ? operand_values[i] : i128{0}; };
  return eval(make_step(g, n), v(0), v(1), v(2));
}

Interpreter::Interpreter(const Graph& g) : graph_(&g), input_ids_(g.inputs()), output_ids_(g.outputs()), values_(g.size()) {
  steps_.reserve(g.size());
  for (const Node& n : g.nodes()) steps_.push_back(make_step(g, n));
}

void Interpreter::run(std::span<const i128> inputs, std::span<i128> outputs) {
  if (inputs.size() != input_ids_.size() || outputs.size() != output_ids_.size()) {
    throw std::invalid_argument("Interpreter::run: expected " + std::to_string(input_ids_.size()) + " inputs and " +
                                std::to_string(output_ids_.size()) + " outputs");
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const int id = input_ids_[i];
    if (!fits(inputs[i], graph_->node(id).fmt)) {
      throw std::invalid_argument("Interpreter::run: input '" + graph_->node(id).port + "' outside " +
                                  graph_->node(id).fmt.str());
    }
    values_[static_cast<std::size_t>(id)] = inputs[i];
  }
  i128* const v = values_.data();
  const std::size_t n = steps_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Step& s = steps_[i];
    if (s.op == Op::kInput) continue;
    v[i] = eval(s, s.a >= 0 ? v[s.a] : 0, s.b >= 0 ? v[s.b] : 0, s.c >= 0 ? v[s.c] : 0);
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) outputs[i] = v[output_ids_[i]];
}

std::vector<i128> Interpreter::run(std::span<const i128> inputs) {
  std::vector<i128> out(output_ids_.size());
  run(inputs, out);
  return out;
}

std::map<std::string, i128> Interpreter::run(const std::map<std::string, i128>& inputs) {
  std::vector<i128> in(input_ids_.size());
  for (std::size_t i = 0; i < input_ids_.size(); ++i) {
    const std::string& port = graph_->node(input_ids_[i]).port;
    const auto it = inputs.find(port);
    if (it == inputs.end()) throw std::invalid_argument("Interpreter::run: input '" + port + "' not given");
    in[i] = it->second;
  }
  if (inputs.size() != in.size()) throw std::invalid_argument("Interpreter::run: unknown input names given");
  const std::vector<i128> out = run(in);
  std::map<std::string, i128> named;
  for (std::size_t i = 0; i < out.size(); ++i) named[graph_->node(output_ids_[i]).port] = out[i];
  return named;
}

}  // namespace mppi::rtl
