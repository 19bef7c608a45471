// Combinational delay of one IR node in ns, calibrated to the open timing flow (ci/synth.sh
// --timing): Yosys synth_xilinx -family xc7 and `sta` with the 7-series cell delays Yosys ships
// (cells_sim.v specify blocks: cells only, no placement or routing). The coefficients come from
// micro-benchmarks (register -> one operation -> register) fitted in rtl_gen/README.md, "Delay
// model"; they are an open estimate, not Vivado sign-off.
//
//   wiring (input, const, scale_pow2, shl/shr, output,
//           a resize that only truncates, wraps or relabels)       0
//   select, xor                                                  one LUT (select_ns, xor_ns)
//   add, sub, neg: carry chain of the result width w (the       carry_base + carry_per_bit w
//           demanded low bits when fewer, ir/bit_demand.hpp)
//   lt, le: comparator of the compared width                     compare_base + compare_per_bit w
//           (against a constant: compare_const_*; 0 when the operands' ranges decide it)
//   min, max                                                     comparator + minmax_mux
//   resize: half up (shift > 0) adds the dropped bit             + adder of the rounded width
//           saturation that can happen                           + comparator + saturate_mux
//   mul, one DSP tile: ends its stage in the DSP's multiplier    dsp_setup (operand -> MREG);
//           register; its users start dsp_out after the clock     its users at dsp_out
//           (read only by multiplies: in their BREG instead      dsp_comb + dsp_b_setup)
//   mul, several tiles (not split: split_multiplies.hpp)         dsp_comb + dsp_cascade (tiles-1)
//   a value read 3 or more stages after its own                  starts srl_out late (SRL16E)
//
// Every stage starts at a register's clock-to-Q and ends at a setup: the logic of one stage has
// stage_budget_ns(period) = period - clock_to_q - setup.
#pragma once

#include <vector>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {

struct DelayModel {
  double clock_to_q_ns = 0.303;   // FDRE C -> Q
  double setup_ns = 0.404;        // FDRE R / FDSE S (D: 0): a select of a constant before a
                                  // register becomes the flip-flop's synchronous reset or set
  double select_ns = 0.407;       // 2:1 select: one LUT3
  double xor_ns = 0.407;          // bitwise xor of two words: one LUT per bit
  double carry_base_ns = 0.872;   // adder: LUT2 into a chain of ceil(w / 4) CARRY4
  double carry_per_bit_ns = 0.0285;
  double compare_base_ns = 1.123;  // lt / le of two signals: LUT6 + a short CARRY4 chain
  double compare_per_bit_ns = 0.0097;
  double compare_const_base_ns = 0.980;  // against a constant
  double compare_const_per_bit_ns = 0.0081;
  double compare_after_select_ns = 0.14;  // a comparator of a select's output, same stage: ABC
                                          // builds it as a LUT / MUXF tree (the fit's cmp_after_sel)
  double shared_add_sub_adders = 1.6;  // adders' worth after a select's condition when the select
                                       // picks a + b or a - b (shared_add_sub_ns): one CORDIC
                                       // step, 2.47 ns of STA after its register (2026-12-23)
  double minmax_mux_ns = 0.127;   // the select after a min / max comparison
  double saturate_mux_ns = 0.40;  // the select of a saturating resize
  double dsp_setup_ns = 1.416;    // DSP48E1 A input -> multiplier register (MREG) setup
  double dsp_out_ns = 1.368;      // MREG -> P output, beyond a flip-flop's clock-to-Q
  double dsp_b_setup_ns = 0.324;  // a product that only multiplies read: its register becomes
                                  // their BREG, so the producing DSP is combinational (A -> P,
                                  // dsp_comb_ns) and ends on that setup
  double srl_out_ns = 1.169;      // SRL16E clock-to-Q (1.472) beyond a flip-flop's: Yosys makes
  int srl_min_distance = 3;       // a delay line of 3 or more registers a LUT shift register
  double dsp_comb_ns = 2.823;     // a product through an unregistered DSP (A -> P)
  double dsp_cascade_ns = 1.26;   // each further tile of a cascaded product (PCIN -> P and adder)
  int dsp_a_bits = 24;            // magnitude bits per DSP tile: the 25-bit signed port of a
  int dsp_b_bits = 17;            // DSP48E1 and the 18-bit one (both fit DSP48E2's 27 x 18)
  // Chaining factors, fitted to the sta arrivals at the stage registers of the four generated
  // datapaths (rtl_gen/README.md, "The fit"): the coefficients above are one operation alone
  // between registers; in a chain Yosys packs neighbouring logic into shared LUTs, so a chained
  // operation costs this share of its own delay. Each multiplies one class of node delays.
  struct Chaining {
    double adder = 0.85;         // add, sub, neg
    double compare = 1.02;       // lt, le, min, max
    double lut = 1.03;           // select, xor
    double dsp = 0.91;           // mul (dsp_setup, or the unregistered cascade)
    double resize = 0.94;        // rounding and saturation of a resize
    double register_out = 1.20;  // dsp_out and srl_out: a slow register's output
  } chaining;
};

// The logic one stage holds: the period less a register's clock-to-Q and setup.
double stage_budget_ns(double period_ns, const DelayModel& m = {});

double adder_ns(int width, const DelayModel& m = {});
double comparator_ns(int width, const DelayModel& m = {});

// Magnitude bits of an operand (its width without the sign bit); of a constant, of its value.
int magnitude_bits(const Graph& g, int id);

// TILING RULE. A product is split into DSP tiles: one operand's magnitude bits in pieces of
// dsp_a_bits, the other's in pieces of dsp_b_bits (each piece plus a sign fits its port);
// tiles = pieces_a * pieces_b, with the operands on the ports that give fewer tiles.
struct MulTiling {
  int a_operand = 0;  // which operand (0 or 1) goes on the 25-bit port
  int a_pieces = 1;
  int b_pieces = 1;
  int tiles() const { return a_pieces * b_pieces; }
};
MulTiling mul_tiling(const Graph& g, int mul_id, const DelayModel& m = {});

// A multiply of one tile: it ends its stage in the DSP's multiplier register (the scheduler
// chains nothing after it in that stage, and its users one stage later start at dsp_out_ns).
bool registered_multiply(const Graph& g, int id, const DelayModel& m = {});

// The node's own combinational delay (0 for wiring); for a registered multiply, the time its
// operands need before the stage ends (dsp_setup_ns). With `demand` (ir/bit_demand.hpp: the low
// bits some user reads), an adder is charged for the bits the emitter builds, not its format's.
double node_delay_ns(const Graph& g, int id, const DelayModel& m = {}, const std::vector<int>* demand = nullptr);
// The chaining factor of an operation's class (DelayModel::Chaining; 1 for wiring).
double chaining_factor(Op op, const DelayModel::Chaining& c);
// The node's delay alone between registers (the micro-benchmark coefficients, no
// chaining factor).
double own_delay_ns(const Graph& g, int id, const DelayModel& m = {}, const std::vector<int>* demand = nullptr);

// Node `id` seen through wiring (resizes that only truncate or wrap, scale_pow2, constant
// shifts): the first operation behind it.
int behind_wiring(const Graph& g, int id);

// A select between a + b and a - b (seen through wiring): Yosys' opt_share merges the two into
// a negation, a multiplexer and an adder controlled by the select's condition, so a late
// condition runs through carry chains, not one LUT. The extra delay after the condition
// (shared_add_sub_adders x the slower adder at full width), or 0 when the select is not such a
// pair. Found by the 2026-12-23 STA: once the value-range pass left the CORDIC's adds
// unsaturated, its rotation sign took that path (noise 5.78 ns, rollout 5.66 ns at 5 ns).
double shared_add_sub_ns(const Graph& g, int select_id, const DelayModel& m = {});

// When `operand`'s value is ready for a user `distance` stages later (distance >= 1): at once
// (0) from a flip-flop, dsp_out_ns from a registered multiply's MREG (distance 1), srl_out_ns
// from a delay line long enough to become a LUT shift register (distance >= srl_min_distance;
// conservative: a tap read in between may keep a shorter line in flip-flops).
double register_ready_ns(const Graph& g, int operand, int distance, const DelayModel& m = {});
// The latest a register's output can be (a DSP's MREG or a shift register's): every node must
// fit a stage after it (split_resizes.hpp).
double slowest_register_ns(const DelayModel& m = {});

}  // namespace mppi::rtl
