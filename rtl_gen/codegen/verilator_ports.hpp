// A C++ header for testbenches of the Verilated module (class V<module>): the ports' names,
// widths and signedness in graph order, and functions moving raw values in and out, so that one
// templated testbench drives every generated module.
#pragma once

#include <string>

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/schedule/schedule.hpp"

namespace mppi::rtl {

// Defines struct <module><suffix>_ports { using Model = V<module><suffix>; kLatency, kInputs,
// kOutputs, kNames..., set_inputs(Model&, const uint64_t* raw), get_outputs(const Model&,
// uint64_t* raw) }: raw values as two's-complement bits, outputs zero-extended from their widths.
// The suffix tells apart models of one module built at several clock periods in one program.
std::string emit_verilator_ports(const Graph& g, const Schedule& s, const std::string& module,
                                 const std::string& suffix = "");

}  // namespace mppi::rtl
