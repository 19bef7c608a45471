// What a node needs in hardware, decided from the formats alone (or from given bounds of its
// operands' raw values, ir/value_ranges.hpp): a resize's shift, rounding adder and saturation
// comparators; whether a comparison's result is fixed by its operands' ranges.
// Shared by the delay model, the bit-demand analysis and the emitter, so that the modelled delay
// is the delay of the emitted logic.
#pragma once

#include <optional>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

struct ResizePlan {
  int shift = 0;           // operand f - result f: > 0 drops bits (floor), < 0 shifts left
  bool round_bit = false;  // half up with shift > 0: floor + bit (shift - 1), an adder
  // shift >= 0: the format (f = 0) of the rounded integer, before the range limit; the
  // saturation comparators work on it. shift < 0: the operand's own format.
  Format compared{};
  bool leaves_high = false;  // some operand value lands above the result's range (before the
  bool leaves_low = false;   // overflow mode acts) / below it
  bool sat_high = false;  // a value above the result's range is possible and saturates
  bool sat_low = false;
  i128 high = 0;  // saturate when the compared value is above `high` / below `low`
  i128 low = 0;
  bool saturates() const { return sat_high || sat_low; }
};

// `id` must be a kResize node; its operand anywhere in its format, or in raw [lo, hi].
ResizePlan plan_resize(const Graph& g, int id);
ResizePlan plan_resize(const Graph& g, int id, i128 lo, i128 hi);

// For a kLt / kLe node whose operands' ranges decide it (e.g. an unsigned value < 0): the
// result; otherwise nothing. Such a comparison is a constant in hardware. The ranges: the
// operands' formats (a constant is its value), or the given raw bounds of each operand.
std::optional<bool> known_compare(const Graph& g, int id);
std::optional<bool> known_compare(const Graph& g, int id, i128 a_lo, i128 a_hi, i128 b_lo, i128 b_hi);

// lt(x, 0) or le(0, x) of a signed x: its sign bit (inverted for le), no comparator.
bool is_sign_test(const Graph& g, int id);

}  // namespace mppi::rtl
