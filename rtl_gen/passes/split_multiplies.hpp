// Lowering before scheduling: a multiply wider than one DSP tile (delay_model.hpp's tiling rule)
// becomes its tiles and an adder tree on the IR itself, so that every tile is one DSP with its
// product in the DSP's multiplier register (no combinational cascade from DSP to DSP) and the
// scheduler puts the adders in the stages after it. Exact: the operands are cut into pieces by
// wrapping resizes (wiring), each tile is an exact Mul, and the exact Adds align the pieces'
// weights.
#pragma once

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/schedule/delay_model.hpp"

namespace mppi::rtl {

struct SplitOptions {
  DelayModel model{};  // its tile size
};

// Only where every user depends on the value alone (resize, lt, le): the sum's derived format
// is wider than the product's. A multiply whose tiles' weights lie more than 63 fraction bits
// apart (the Add limit) stays whole.
PassStats split_wide_multiplies(Graph& g, const SplitOptions& opt = {});

}  // namespace mppi::rtl
