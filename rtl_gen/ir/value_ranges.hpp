// The raw values each node can take, as an interval (a form of XLS's range analysis): from every
// input's whole format forward through each op. Sound, not tight: an interval may hold values the
// node never takes, never the reverse. A saturating resize whose operand's interval fits its
// format cannot saturate, and a comparison the intervals decide is a constant.
#pragma once

#include <optional>
#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

struct ValueRange {
  i128 lo = 0, hi = 0;  // raw, within the node's format, lo <= hi
};

// One interval per node, by id.
std::vector<ValueRange> value_ranges(const Graph& g);

// For a resize node: whether some value of its operand's range leaves its format (before the
// overflow mode acts), i.e. whether it can saturate or wrap (plan_resize on that range).
bool resize_can_overflow(const Graph& g, int id, const std::vector<ValueRange>& ranges);

// For a kLt or kLe node: its result when its operands' ranges decide it (known_compare on them).
std::optional<bool> decided_compare(const Graph& g, int id, const std::vector<ValueRange>& ranges);

}  // namespace mppi::rtl
