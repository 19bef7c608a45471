// Optimisation passes on the IR. Each rewrites the graph into an equivalent one (bit for bit on
// every input) and reports what it did; run_default_pipeline runs them to a fixed point.
#pragma once

#include <string>
#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

struct PassStats {
  std::string pass;
  std::size_t before = 0;    // nodes before
  std::size_t after = 0;     // nodes after
  std::size_t rewrites = 0;  // nodes folded, merged, removed or replaced
};
std::string to_string(const PassStats& s);

// Nodes whose operands are all constants become constants (evaluated by evaluate_node).
PassStats fold_constants(Graph& g);

// Local identities that keep the node's format: a Resize into its operand's own format, a
// ScalePow2 by 0, a Select on a constant condition or between one node twice, min/max(a, a).
PassStats simplify(Graph& g);

// From each node's value range (rtl_gen/ir/value_ranges.hpp): a saturating resize that cannot
// saturate becomes a wrapping one (its comparators and multiplexer go), a comparison the ranges
// decide becomes a constant (and fold/simplify then drop the select it drove).
PassStats apply_value_ranges(Graph& g);

// Structural hashing: a node equal to an earlier one (op, operands up to order for commutative
// ops, attributes) is replaced by it. Ports are never merged.
PassStats eliminate_common_subexpressions(Graph& g);

// Removes nodes no output depends on (inputs stay: they are the interface).
PassStats eliminate_dead_nodes(Graph& g);

// A multiply by a constant whose canonical signed-digit form has few non-zero digits becomes
// shifted copies (ScalePow2) and exact adds/subtracts: the same exact value, so only where every
// user depends on the value alone (Resize, Lt, Le), since the sum's format differs from the
// product's. `max_adders` is the most adders (and negations) that replace one multiplier: two,
// a guess at the break-even against a DSP multiplier at these widths, to be revisited with
// the scheduler's delay model.
struct StrengthOptions {
  int max_adders = 2;
};
PassStats reduce_constant_multiplies(Graph& g, const StrengthOptions& opt = {});

struct PipelineOptions {
  StrengthOptions strength;
  int max_rounds = 8;
  bool verify = true;  // Graph::verify after every pass
};
// fold, simplify, value ranges, CSE, strength reduction, DCE, repeated until a round changes nothing. Returns
// every pass run, in order.
std::vector<PassStats> run_default_pipeline(Graph& g, const PipelineOptions& opt = {});

}  // namespace mppi::rtl
