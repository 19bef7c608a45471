// Combinational delay of one IR node on a Xilinx UltraScale+ part (xczu9eg, speed grade -2),
// in ns, as a function of the operand and result widths. Orders of magnitude from the
// UltraScale+ data sheets, not calibrated against a timing tool (rtl_gen/README.md).
//
//   wiring (input, const, scale_pow2, shl/shr, output,
//           a resize that only truncates, wraps or relabels)       0
//   select, xor                                                  one LUT level
//   add, sub, neg: carry chain of the result width w             carry_base + carry_per_bit w
//   lt, le: comparator (a subtraction) of the compared width     as an adder
//           (0 when the operands' ranges decide it: node_plan.hpp)
//   min, max                                                     comparator + LUT (mux)
//   resize: half up (shift > 0) adds the dropped bit             + adder of the rounded width
//           saturation that can happen                           + comparator + LUT (mux)
//   mul: DSP48E2 tiles (mul_tiling)                              dsp + dsp_level * levels
#pragma once

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

struct DelayModel {
  double lut_ns = 0.35;             // one LUT6 level including local routing
  double carry_base_ns = 0.35;      // into and out of a CARRY8 chain, with its routing
  double carry_per_bit_ns = 0.015;  // CARRY8: about 0.12 ns per 8 bits
  double dsp_ns = 2.6;              // one DSP48E2 27x18 signed multiply, unregistered (A/B to P)
  double dsp_level_ns = 0.6;        // each cascade / post-adder level of a tiled product
  int dsp_a_bits = 26;              // magnitude bits per DSP tile: 27-bit signed port
  int dsp_b_bits = 17;              //                               18-bit signed port
};

double adder_ns(int width, const DelayModel& m = {});
double comparator_ns(int width, const DelayModel& m = {});

// Magnitude bits of an operand (its width without the sign bit); of a constant, of its value.
int magnitude_bits(const Graph& g, int id);

// TILING RULE. A product is split into DSP48E2 tiles: one operand's magnitude bits in pieces of
// dsp_a_bits (the 27-bit port: 26 bits plus sign), the other's in pieces of dsp_b_bits (17 plus
// sign); tiles = pieces_a * pieces_b, with the operands on the ports that give fewer tiles. The
// partial products are summed in a balanced tree: levels = ceil(log2(tiles)), each level a DSP
// cascade or post-adder of dsp_level_ns.
struct MulTiling {
  int a_operand = 0;  // which operand (0 or 1) goes on the 27-bit port
  int a_pieces = 1;
  int b_pieces = 1;
  int tiles() const { return a_pieces * b_pieces; }
  int levels() const;
};
MulTiling mul_tiling(const Graph& g, int mul_id, const DelayModel& m = {});

// The node's own combinational delay (0 for wiring).
double node_delay_ns(const Graph& g, int id, const DelayModel& m = {});

}  // namespace mppi::rtl
