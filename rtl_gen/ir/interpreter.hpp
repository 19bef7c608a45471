// Evaluates a Graph on raw input values, bit for bit as the generated hardware will: the
// reference between the traced C simulation and the RTL. Resize is hls::resize_raw itself.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

// One node's raw result from its operands' raw values (each within its operand's format).
// The interpreter's own evaluation, also used by constant folding.
i128 evaluate_node(const Graph& g, int id, std::span<const i128> operand_values);

namespace interp_detail {
// A node flattened for evaluation: operand ids and the few numbers its op needs.
struct Step {
  Op op = Op::kConst;
  Round round = Round::kTrunc;
  Overflow overflow = Overflow::kWrap;
  int a = -1, b = -1, c = -1;
  int sa = 0, sb = 0;  // kAdd/kSub: left shifts aligning a and b; kLt/kLe: fa, fb; kResize: fa
  int amount = 0;      // kShl, kShr
  Format out{};        // the node's format
  i128 value = 0;      // kConst
};
}  // namespace interp_detail

// Flattens the graph once, then runs it on any number of input sets; g must outlive it.
class Interpreter {
 public:
  explicit Interpreter(const Graph& g);

  std::size_t input_count() const { return input_ids_.size(); }
  std::size_t output_count() const { return output_ids_.size(); }
  // Raw inputs in Graph::inputs() order, each within its format (std::invalid_argument
  // otherwise); raw outputs written in Graph::outputs() order.
  void run(std::span<const i128> inputs, std::span<i128> outputs);
  std::vector<i128> run(std::span<const i128> inputs);
  // By port name; every input must be given.
  std::map<std::string, i128> run(const std::map<std::string, i128>& inputs);

 private:
  const Graph* graph_;
  std::vector<interp_detail::Step> steps_;
  std::vector<int> input_ids_, output_ids_;
  std::vector<i128> values_;  // one per node
};

}  // namespace mppi::rtl
