// The IR as text, one line per node: id, op, operands and attributes, format, name, stage.
#pragma once

#include <string>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

std::string dump_node(const Graph& g, int id);
std::string dump(const Graph& g);  // a header line, then dump_node for every node

}  // namespace mppi::rtl
