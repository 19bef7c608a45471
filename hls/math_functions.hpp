// Elementary functions of the kernel, written once over the number policy T (Fixed, double, or
// a tracing type) with only the operations of number_ops.hpp: shift-and-add, CORDIC, digit
// recurrences, compare/select for every data-dependent choice. Iteration counts and formats are
// arguments, so `mppi precision` can sweep them. Error bounds: hls/FIXED.md and tests.
#pragma once

#include "hls/number_ops.hpp"

namespace mppi::hls {

// sin and cos of an angle given in turns (1 turn = 2 pi), any value: it is wrapped modulo 1
// (the integer bits are dropped), folded into [0, 1/8] turn by comparisons, then rotated by
// `iterations` circular CORDIC micro-rotations (i = 1..n, angles in turns) with the gain
// pre-compensated, and unfolded by the symmetries. Outputs in `out`.
template <class T>
void cordic_sincos(const T& turns, int iterations, Format out, T& sin_out, T& cos_out);

// -2 ln(U) for U in (0, 1]: normalisation by conditional shifts of 16, 8, 4, 2, 1 bits
// (each adds k ln 2), then `iterations` shift-and-add steps on the mantissa, then the linear
// correction -ln x ~ 1 - x of the residual (error O(4^-n)). U is clamped to [2^-31, 1] first.
// Output in `out`.
template <class T>
T neg2_ln(const T& u, int iterations, Format out);

// sqrt(x) for x >= 0, digit recurrence producing out.f fraction bits (restoring, one bit per
// step, plus one more bit so the result is sqrt(x) rounded half up). x is clamped to
// [0, 2^(2I)], I = the integer bits of `out`; at the top the result saturates. Output in `out`.
template <class T>
T sqrt_digit(const T& x, Format out);

// exp(-z) for z >= 0: conditional subtraction of k ln 2 for k = 16, 8, 4, 2, 1 (each halves the
// result k times) then `iterations` shift-and-add steps on the remainder in [0, ln 2). z is
// clamped to [0, min(out.f, 31) ln 2]; the result is never below one LSB of `out`, so it lies
// in (0, 1]. `out` must hold 1.0 (e.g. ufix(f + 1, f)) for exp(0) not to saturate.
template <class T>
T exp_neg(const T& z, int iterations, Format out);

// a / b for b > 0 by restoring division, producing out.f fraction bits. Output in `out`.
// Signed a by sign-magnitude: the magnitude is rounded half up (ties away from zero), then the
// sign applied. b <= 0 and |a / b| beyond `out` saturate to the largest magnitude (sign of a).
// a and b are first resized (truncated, saturated) into the common `operands` format, which
// sizes the remainder register: pass the format the operands actually live in, so the divider
// is exact and no wider than needed. The three-argument form uses divide_default_operands(out),
// a generous container of up to 62 bits (FIXED.md), convenient but large in hardware.
template <class T>
T divide(const T& a, const T& b, Format out);
template <class T>
T divide(const T& a, const T& b, Format out, Format operands);

// ---- Internal formats (derived from `out` and `iterations` only; FIXED.md) ------------------
// Exposed so tests, the documentation and precision sweeps use the same numbers. Each throws
// std::invalid_argument when the iteration count is outside 1..kMaxIterations or an internal
// width would exceed 63 bits.
inline constexpr int kMaxIterations = 60;

struct CordicFormats {
  Format angle;  // ufix(Fz, Fz): the input wrapped to [0, 1) turns and folded
  Format z;      // sfix(Fz + 1, Fz): residual angle in turns
  Format xy;     // sfix(F + 2, F): the rotated vector, F = out.f + 2 + bit_width(iterations)
};
inline CordicFormats cordic_formats(int iterations, Format out);

struct Neg2LnFormats {
  int mantissa_bits;  // M = min(out.f + 4 + ceil(log2(iterations + 1)), 31)
  Format stage0;      // ufix(M + 32, M + 31): the input, before the normalising shifts
  Format x;           // ufix(M + 1, M): the normalised mantissa in [1/2, 1]
  Format acc;         // ufix(M + 8, M + 3): -ln u accumulator (< 32)
};
inline Neg2LnFormats neg2_ln_formats(int iterations, Format out);

struct SqrtFormats {
  int int_bits;   // I: integer bits of the root (those of `out`, sign excluded)
  int frac_bits;  // P = out.f + 1: one extra bit, rounded half up at the end
  Format root;    // ufix(I + P, P)
  Format rem;     // ufix(2I + 1 + 2P, 2P): the remainder x - q^2
};
inline SqrtFormats sqrt_digit_formats(Format out);

struct ExpFormats {
  Format z;      // ufix(Fz + 5, Fz): z after the clamp, the reduced argument, Fz = out.f + G
  Format y;      // ufix(Fz + 2, Fz): the product in [1, 2]
  Format v;      // ufix(Fz + 1, Fz): the result before the final rounding, in (0, 1]
  double z_max;  // min(out.f, 31) ln 2: beyond, the result is held at one LSB of `out`
};
inline ExpFormats exp_neg_formats(int iterations, Format out);

struct DivideFormats {
  int int_bits;      // I: integer bits of the quotient (those of `out`, sign excluded)
  int frac_bits;     // P = out.f + 1
  Format operands;   // the operands' common format (as passed)
  Format magnitude;  // ufix(W, Fd): |a| and b
  Format rem;        // ufix(W - Fd + 1 + Fr, Fr), Fr = Fd + max(I - 1, 0): the shifted remainder
  Format quotient;   // ufix(I + P, P)
};
inline Format divide_default_operands(Format out);  // sfix(62 - max(I - 1, 0), out.f + 8)
inline DivideFormats divide_formats(Format out, Format operands);

// ---- Error bounds (FIXED.md derives them) ---------------------------------------------------
// Largest |computed - exact| over the input domain. quantised = true: T = Fixed (algorithm plus
// every rounding); false: T = double (the algorithm alone, plus a small allowance for double
// rounding).
inline double cordic_sincos_error_bound(int iterations, Format out, bool quantised);
inline double neg2_ln_error_bound(int iterations, Format out, bool quantised);  // u in [2^-31, 1]
inline double sqrt_digit_error_bound(Format out, bool quantised);  // x in [0, 2^(2I)]
inline double exp_neg_error_bound(int iterations, Format out, bool quantised);  // z in [0, z_max]; beyond: 2^-out.f
inline double divide_error_bound(Format out, bool quantised);  // a, b exactly representable in the operands

}  // namespace mppi::hls

#include "hls/math_functions_impl.hpp"
