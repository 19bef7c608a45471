// Verilog text of single nodes, for verilog_emitter.cpp. Every expression is exact in width:
// operands are extended or truncated with explicit size casts (N'(x), SystemVerilog), so
// Verilator's width warnings never apply, and arithmetic is done modulo 2^width on operands
// extended by their own signedness, which is exact because each node's format (or its
// demanded low bits, bit_demand.hpp) holds the result.
#pragma once

#include <string>
#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl::verilog {

// A value as the emitted code can read it: a wire or one of its registers, `width` low bits of
// the node's raw value (signed iff the node's format is signed and the value is whole).
struct Ref {
  std::string name;
  int width = 0;
  bool is_signed = false;
};

// A sized hex literal of raw's low `width` bits: 8'h1f, 8'she1.
std::string literal(i128 raw, int width, bool is_signed);
// "signed [17:0] ", "[31:0] ", "" (one unsigned bit), for declarations.
std::string range(int width, bool is_signed);
// r truncated or extended (by r's signedness) to `width` bits.
std::string cast(const Ref& r, int width);

// The code of node `id` computing its low `width` bits from operands read as `ops` (one per
// operand). `helper` is an extra declaration line some nodes need first (a resize with
// saturation names its rounded value `<wire>_v`), empty otherwise.
struct NodeCode {
  std::string helper;
  std::string expr;
};
NodeCode node_code(const Graph& g, int id, int width, const std::vector<Ref>& ops, const std::string& wire);

// Whether `name` can be a port: an identifier, not a Verilog keyword nor an emitter name.
bool valid_port_name(const std::string& name);

}  // namespace mppi::rtl::verilog
