// Verilog of single nodes, as syntax trees (vast.hpp), for verilog_emitter.cpp. Every
// expression is exact in width: operands are extended or truncated with explicit size casts
// (N'(x), SystemVerilog), so Verilator's width warnings never apply, and arithmetic is done
// modulo 2^width on operands extended by their own signedness, which is exact because each
// node's format (or its demanded low bits, bit_demand.hpp) holds the result.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rtl_gen/codegen/vast.hpp"
#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl::verilog {

// A value as the emitted code can read it: a wire or one of its registers, `width` low bits of
// the node's raw value (signed iff the node's format is signed and the value is whole). `zero`:
// no bit of it is read, and the expression is a dummy 1'b0.
struct Ref {
  std::string name;
  int width = 0;
  bool is_signed = false;
  bool zero = false;
  vast::Expr expr() const { return zero ? vast::bit(false) : vast::ref(name); }
};

// A sized hex literal of raw's low `width` bits: 8'h1f, 8'she1.
vast::Expr literal(i128 raw, int width, bool is_signed);
// A wire or reg declaration of `width` bits: `signed [17:0]`, `[31:0]`, nothing for one unsigned bit.
vast::Item declaration(vast::NetKind net, const std::string& name, int width, bool is_signed,
                       std::optional<vast::Expr> init = std::nullopt);
// The port range of `width` unsigned bits ([w-1:0], none for one bit).
std::optional<vast::Range> port_range(int width);
// r truncated or extended (by r's signedness) to `width` bits.
vast::Expr cast(const Ref& r, int width);

// The code of node `id` computing its low `width` bits from operands read as `ops` (one per
// operand). `helper` is a declaration some nodes need first (a resize with saturation names its
// rounded value `<wire>_v`).
struct NodeCode {
  std::optional<vast::Item> helper;
  vast::Expr expr;
};
NodeCode node_code(const Graph& g, int id, int width, const std::vector<Ref>& ops, const std::string& wire);

// Whether `name` can be a port: an identifier, not a Verilog keyword nor an emitter name.
bool valid_port_name(const std::string& name);

}  // namespace mppi::rtl::verilog
