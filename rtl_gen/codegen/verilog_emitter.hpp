// Codegen: one Verilog module per scheduled datapath graph (schedule.hpp), II = 1, fixed latency,
// built as a syntax tree (vast.hpp) and printed.
//
//   module <name>(input wire clk, input wire rst, input wire in_valid, input wire [W-1:0] <in>...,
//                 output wire out_valid, output wire [W-1:0] <out>...);
//
// Every node is a wire named Graph::wire_name(id), one line with `// stage S, <op>, <format>`;
// a value read d stages after its own is read from its d-th pipeline register `<wire>_d<d>`
// (one delay line per value). Outputs are registered: out_valid and the outputs follow in_valid
// and its inputs by exactly `latency` cycles. A valid bit travels with the data in a shift
// register that rst (synchronous, active high) clears; the data registers have no reset and no
// enable (no stall: the top level must hold or drain the pipeline itself).
#pragma once

#include <cstdint>
#include <string>

#include "rtl_gen/codegen/vast.hpp"
#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/schedule/schedule.hpp"

namespace mppi::rtl {

struct EmitOptions {
  std::string module_name;  // also the file's base name (Verilator's DECLFILENAME rule)
  std::string description;  // one line for the header comment
};

struct EmitResult {
  // The tree: every node's wire a declaration marked {"node", wire, op, stage} (a resize's
  // rounded value {"rounded", <wire>_v}), each register copy a statement marked {"register",
  // value, "", distance}, the valid output an assign marked {"valid", "out_valid"}.
  vast::Module module;
  std::string verilog;  // print(module)
  int64_t register_bits = 0;     // data registers as emitted: delay lines keep the bits read
  std::size_t wires = 0;         // nodes emitted
  std::size_t not_emitted = 0;   // nodes no output reads a bit of (bit_demand.hpp)
  std::size_t lint_waivers = 0;  // declarations wrapped in lint_off UNUSEDSIGNAL (inputs whose
                                 // high bits nothing reads)
};

// The Verilog name of an input or output node's port: its port name, but <name>_in / <name>_out
// when that is the module's name (Verilator cannot compile a port named like its module, e.g.
// the seed datapath's input `seed`).
std::string port_name(const Node& n, const std::string& module);

// g must be scheduled with s (schedule()); std::invalid_argument for an invalid port name or an
// unscheduled graph.
EmitResult emit_verilog(const Graph& g, const Schedule& s, const EmitOptions& opt);

}  // namespace mppi::rtl
