// A comparison of two values whose difference the datapath computes anyway becomes a sign test
// of that difference: a <= b with b - a in the graph is 0 <= (b - a), the difference's sign bit
// inverted; a < b with a - b in the graph is (a - b) < 0, its sign bit. The restoring divisions
// (one compare, subtract and select per quotient bit) are the case: Yosys maps a comparator that
// follows a select as a LUT tree, slower than the subtractor's carry chain whose sign it equals
// (rtl_gen/README.md, "The fit"). The IR's sub is exact, so the sign is exact: bit for bit the
// same. Only signed differences (every exact sub is).
#pragma once

#include "rtl_gen/ir/ir.hpp"
#include "rtl_gen/passes/passes.hpp"

namespace mppi::rtl {

PassStats compare_by_difference(Graph& g);

}  // namespace mppi::rtl
