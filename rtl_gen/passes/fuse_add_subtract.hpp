// A select between a + b and a - b (the CORDICs' rotations: x -/+ y 2^-i by the sign of z)
// becomes one add_sub node: cond ? a + b : a - b, an adder whose b operand the condition
// inverts. Yosys maps the select of both as a negation, a multiplexer and an adder (its
// opt_share), two carry chains with the condition on the slow end; add_sub is one chain with the
// condition in the same LUT as the operand bits. Exact, so bit for bit the same.
//
// Fused only where nothing else reads the sum, the difference or their resizes, and both
// branches are the same: each the sum (difference) itself, or each one resize of it with the
// same target, rounding and overflow (a resize's result depends on its operand's value and
// fraction count, which add_sub keeps). Dead nodes are removed afterwards, so ids change.
#pragma once

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/passes/passes.hpp"

namespace mppi::rtl {

PassStats fuse_add_subtract(Graph& g);

}  // namespace mppi::rtl
