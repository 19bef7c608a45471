// Lowering before scheduling: a multiply slower than the clock period (delay_model.hpp) becomes
// its DSP48E2 tiles and an adder tree on the IR itself, so that the scheduler can put the tiles
// and the adders in different stages. Exact: the operands are cut into pieces by wrapping
// resizes (wiring), each tile is an exact Mul, and the exact Adds align the pieces' weights.
#pragma once

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/passes/passes.hpp"
#include "rtl_gen/schedule/delay_model.hpp"

namespace mppi::rtl {

struct SplitOptions {
  double max_delay_ns = 5.0;  // split multiplies whose modelled delay exceeds this
  DelayModel model{};
};

// Only where every user depends on the value alone (resize, lt, le): the sum's derived format
// is wider than the product's. A multiply whose tiles' weights lie more than 63 fraction bits
// apart (the Add limit) stays whole.
PassStats split_slow_multiplies(Graph& g, const SplitOptions& opt = {});

}  // namespace mppi::rtl
