// Which low bits of each node the hardware needs (a low-bits form of XLS's "demanded bits").
// Modular operations (add, sub, mul, neg, xor, select, shl, scale_pow2, a resize that wraps or
// cannot saturate) give their low k result bits from their operands' low bits only; so when
// every user of a node reads only its low k bits, the emitter computes and registers only those
// (e.g. the exact u64 product of a u32 multiply-and-wrap is a 32-bit multiplier). Nothing is
// lost: the IR keeps its exact formats; the interpreter and the emitted Verilog agree on every
// bit that reaches an output.
#pragma once

#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

// The low bits of operand `operand_index` that `user` needs to produce its own low `user_bits`
// bits (0..the operand's width; 0 when user_bits is 0).
int operand_demand(const Graph& g, int user, std::size_t operand_index, int user_bits);

// Per node: its low bits some user needs; outputs (and through them their operands) need all of
// theirs. 0: nothing reads the node (dead in hardware).
std::vector<int> demanded_bits(const Graph& g);

}  // namespace mppi::rtl
