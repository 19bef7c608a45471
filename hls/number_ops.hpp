// The operations the kernel is written in, for every number policy. Kernel code is templated on
// the number type T and only calls these, so the same source runs as
//   - T = Fixed : the bit-accurate C simulation (every result format explicit);
//   - T = double: the same algorithm without quantisation (formats ignored), to separate
//                 algorithm error (CORDIC iteration counts, ...) from quantisation error;
//   - T = a tracing type (rtl_gen/), whose overloads record a dataflow graph.
// Results are exact unless a format is passed: then `resize` (fixed.hpp) rounds and saturates.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "hls/fixed.hpp"

namespace mppi::hls {

inline constexpr Round kT = Round::kTrunc;
inline constexpr Round kR = Round::kHalfUp;
inline constexpr Overflow kWrap = Overflow::kWrap;
inline constexpr Overflow kSat = Overflow::kSat;

// ---- Fixed ----------------------------------------------------------------------------------
// add/sub/mul: exact intermediate (up to 126 bits), then one resize to `out`.
inline Fixed add(Fixed a, Fixed b, Format out, Round r = kT, Overflow o = kSat);
inline Fixed sub(Fixed a, Fixed b, Format out, Round r = kT, Overflow o = kSat);
inline Fixed mul(Fixed a, Fixed b, Format out, Round r = kT, Overflow o = kSat);
inline Fixed neg(Fixed a, Format out, Overflow o = kSat);
// a * 2^n, exact: the raw integer is unchanged and the fraction count drops by n (free wiring).
inline Fixed scale_pow2(Fixed a, int n);
inline bool lt(Fixed a, Fixed b);  // exact comparisons across formats
inline bool le(Fixed a, Fixed b);
// A multiplexer has one output format: select/min/max/clamp throw std::logic_error when the
// operands' formats differ (w, f, signedness; the signal class is not compared).
[[noreturn]] void format_mismatch(const char* op, Format a, Format b);
inline Fixed select(bool c, Fixed a, Fixed b);
inline Fixed min(Fixed a, Fixed b);
inline Fixed max(Fixed a, Fixed b);
inline Fixed clamp(Fixed a, Fixed lo, Fixed hi);  // lo, hi, a in the same format
inline Fixed constant(double v, Format fmt, const Fixed*);  // tag-dispatched factory, see num<T>()

// The definitions of the above are inline, for speed: 64-bit fast paths where the exact
// intermediate fits in an int64, the general 128-bit code (number_ops.cpp) otherwise, with the
// same results, saturation counts and exceptions. The out-of-line helpers take and return
// scalars only, so the inlined callers keep their values in registers. Not for direct use.
namespace number_ops_detail {
using fixed_detail::pack_mode;
using fixed_detail::pack_wf;
// The raw integers of add / sub (result format `out`) and the sign of a - b, for any operands.
// Formats packed as in fixed.hpp; `mode` is pack_mode(out, r, o) plus the operands'
// signedness in bits 1 and 2 (for the error message).
[[gnu::cold]] int64_t add_general(int64_t a, uint64_t a_wf, int64_t b, uint64_t b_wf, uint64_t out_wf, uint32_t mode);
[[gnu::cold]] int64_t sub_general(int64_t a, uint64_t a_wf, int64_t b, uint64_t b_wf, uint64_t out_wf, uint32_t mode);
[[gnu::cold]] int compare_general(int64_t a, int fa, int64_t b, int fb);
inline uint32_t operand_signs(const Format& a, const Format& b) {
  return (a.is_signed ? 2u : 0u) | (b.is_signed ? 4u : 0u);
}
// format_mismatch(op, a, b) from packed formats (signedness in bits 1 and 2 of `signs`).
[[noreturn, gnu::cold]] void format_mismatch_packed(const char* op, uint64_t a_wf, uint64_t b_wf, uint32_t signs);
[[gnu::always_inline]] inline void require_same(const char* op, const Format& a, const Format& b) {
  if (!(a.w == b.w && a.f == b.f && a.is_signed == b.is_signed)) [[unlikely]] {
    format_mismatch_packed(op, pack_wf(a), pack_wf(b), operand_signs(a, b));
  }
}

// Both raws aligned to f = max(fa, fb) in int64, if that is exact (fraction counts at most 62
// apart and no bit shifted out); false otherwise.
[[gnu::always_inline]] inline bool align64(int64_t a, int fa, int64_t b, int fb, int64_t& x, int64_t& y, int& f) {
  const int d = fa - fb;
  x = a;
  y = b;
  f = fa;
  if (d == 0) [[likely]] return true;
  if (d > 0 && d <= 62) {
    y = static_cast<int64_t>(static_cast<uint64_t>(b) << d);
    return (y >> d) == b;
  }
  if (d < 0 && d >= -62) {
    f = fb;
    x = static_cast<int64_t>(static_cast<uint64_t>(a) << -d);
    return (x >> -d) == a;
  }
  return false;
}

// c ? a : b for two values of the same format (w, f, signedness), built field by field so the
// compiler keeps it in registers. The signal class is that of the chosen operand.
[[gnu::always_inline]] inline Fixed pick(bool c, const Fixed& a, const Fixed& b) {
  return Fixed{c ? a.raw : b.raw, Format{a.fmt.w, a.fmt.f, a.fmt.is_signed, c ? a.fmt.cls : b.fmt.cls}};
}

[[noreturn, gnu::cold]] void not_a_word(const char* op, uint64_t wf, uint32_t mode);
[[noreturn, gnu::cold]] void negative_shift(const char* op, int n);
[[gnu::always_inline]] inline void require_word(const char* op, const Format& a) {
  if (a.is_signed || a.f != 0) [[unlikely]] not_a_word(op, pack_wf(a), pack_mode(a));
}
inline uint64_t width_mask(int w) { return (uint64_t{1} << w) - 1; }  // w <= 63
}  // namespace number_ops_detail

[[gnu::always_inline]] inline Fixed add(Fixed a, Fixed b, Format out, Round r, Overflow o) {
  int64_t x, y, s;
  int f;
  if (number_ops_detail::align64(a.raw, a.fmt.f, b.raw, b.fmt.f, x, y, f) && !__builtin_add_overflow(x, y, &s))
      [[likely]] {
    return Fixed{fixed_detail::resize64(s, f, out, r, o), out};
  }
  using namespace number_ops_detail;
  return Fixed{add_general(a.raw, pack_wf(a.fmt), b.raw, pack_wf(b.fmt), pack_wf(out),
                           pack_mode(out, r, o) | operand_signs(a.fmt, b.fmt)),
               out};
}

[[gnu::always_inline]] inline Fixed sub(Fixed a, Fixed b, Format out, Round r, Overflow o) {
  int64_t x, y, s;
  int f;
  if (number_ops_detail::align64(a.raw, a.fmt.f, b.raw, b.fmt.f, x, y, f) && !__builtin_sub_overflow(x, y, &s))
      [[likely]] {
    return Fixed{fixed_detail::resize64(s, f, out, r, o), out};
  }
  using namespace number_ops_detail;
  return Fixed{sub_general(a.raw, pack_wf(a.fmt), b.raw, pack_wf(b.fmt), pack_wf(out),
                           pack_mode(out, r, o) | operand_signs(a.fmt, b.fmt)),
               out};
}

[[gnu::always_inline]] inline Fixed mul(Fixed a, Fixed b, Format out, Round r, Overflow o) {
  int64_t p;
  if (!__builtin_mul_overflow(a.raw, b.raw, &p)) [[likely]] {
    return Fixed{fixed_detail::resize64(p, a.fmt.f + b.fmt.f, out, r, o), out};
  }
  return Fixed{fixed_detail::resize128(static_cast<__int128>(a.raw) * b.raw, a.fmt.f + b.fmt.f, out, r, o), out};
}

[[gnu::always_inline]] inline Fixed neg(Fixed a, Format out, Overflow o) {
  return Fixed{fixed_detail::resize128(-static_cast<__int128>(a.raw), a.fmt.f, out, kT, o), out};
}

[[gnu::always_inline]] inline Fixed scale_pow2(Fixed a, int n) {
  return Fixed{a.raw, Format{a.fmt.w, a.fmt.f - n, a.fmt.is_signed, a.fmt.cls}};
}

[[gnu::always_inline]] inline bool lt(Fixed a, Fixed b) {
  int64_t x, y;
  int f;
  if (number_ops_detail::align64(a.raw, a.fmt.f, b.raw, b.fmt.f, x, y, f)) [[likely]] return x < y;
  return number_ops_detail::compare_general(a.raw, a.fmt.f, b.raw, b.fmt.f) < 0;
}

[[gnu::always_inline]] inline bool le(Fixed a, Fixed b) {
  int64_t x, y;
  int f;
  if (number_ops_detail::align64(a.raw, a.fmt.f, b.raw, b.fmt.f, x, y, f)) [[likely]] return x <= y;
  return number_ops_detail::compare_general(a.raw, a.fmt.f, b.raw, b.fmt.f) <= 0;
}

[[gnu::always_inline]] inline Fixed select(bool c, Fixed a, Fixed b) {
  number_ops_detail::require_same("select", a.fmt, b.fmt);
  return number_ops_detail::pick(c, a, b);
}

[[gnu::always_inline]] inline Fixed min(Fixed a, Fixed b) {
  number_ops_detail::require_same("min", a.fmt, b.fmt);
  return number_ops_detail::pick(b.raw < a.raw, b, a);
}

[[gnu::always_inline]] inline Fixed max(Fixed a, Fixed b) {
  number_ops_detail::require_same("max", a.fmt, b.fmt);
  return number_ops_detail::pick(a.raw < b.raw, b, a);
}

[[gnu::always_inline]] inline Fixed clamp(Fixed a, Fixed lo, Fixed hi) {
  number_ops_detail::require_same("clamp", a.fmt, lo.fmt);
  number_ops_detail::require_same("clamp", a.fmt, hi.fmt);
  return number_ops_detail::pick(a.raw < lo.raw, lo, number_ops_detail::pick(hi.raw < a.raw, hi, a));
}

[[gnu::always_inline]] inline Fixed constant(double v, Format fmt, const Fixed*) { return from_double(v, fmt); }

// Integer words (PRNG): unsigned formats with f = 0; bit operations wrap to the format's width.
// bxor needs both operands in the same word format; shl/shr need n >= 0 (std::logic_error /
// std::invalid_argument otherwise). Modular word arithmetic is add/mul with out = the word
// format and kWrap: the product is exact (< 2^126) before the wrap, so
// mul(h, num<Fixed>(0x85EBCA6B, ufix(32, 0)), ufix(32, 0), kT, kWrap) is the uint32 multiply.
inline Fixed bxor(Fixed a, Fixed b) {
  number_ops_detail::require_word("bxor", a.fmt);
  number_ops_detail::require_same("bxor", a.fmt, b.fmt);
  return {static_cast<int64_t>((static_cast<uint64_t>(a.raw) ^ static_cast<uint64_t>(b.raw)) &
                               number_ops_detail::width_mask(a.fmt.w)),
          a.fmt};
}
inline Fixed shl(Fixed a, int n) {  // logical, bits shifted out of the width are lost
  number_ops_detail::require_word("shl", a.fmt);
  if (n < 0) [[unlikely]] number_ops_detail::negative_shift("shl", n);
  const uint64_t bits = n >= 64 ? 0 : static_cast<uint64_t>(a.raw) << n;
  return {static_cast<int64_t>(bits & number_ops_detail::width_mask(a.fmt.w)), a.fmt};
}
inline Fixed shr(Fixed a, int n) {  // logical
  number_ops_detail::require_word("shr", a.fmt);
  if (n < 0) [[unlikely]] number_ops_detail::negative_shift("shr", n);
  const uint64_t bits = static_cast<uint64_t>(a.raw) & number_ops_detail::width_mask(a.fmt.w);
  return {static_cast<int64_t>(n >= 64 ? 0 : bits >> n), a.fmt};
}
inline int leading_zeros(Fixed a) {  // of the raw bits within the width
  const uint64_t bits = static_cast<uint64_t>(a.raw) & number_ops_detail::width_mask(a.fmt.w);
  return std::countl_zero(bits) - (64 - a.fmt.w);
}

// ---- uint32_t words (the double policy's PRNG word; the Fixed policy uses ufix(32, 0)) ------
// Plain modular uint32 arithmetic. So that templated PRNG code means the same thing for both
// word types, the arithmetic overloads require what the Fixed path needs to wrap identically:
// out == ufix(32, 0) and kWrap (std::logic_error otherwise).
void check_word32(const char* op, Format out, Overflow o);
inline uint32_t bxor(uint32_t a, uint32_t b) { return a ^ b; }
inline uint32_t shl(uint32_t a, int n) {
  if (n < 0) throw std::invalid_argument("shl: negative shift");
  return n >= 32 ? 0u : a << n;
}
inline uint32_t shr(uint32_t a, int n) {
  if (n < 0) throw std::invalid_argument("shr: negative shift");
  return n >= 32 ? 0u : a >> n;
}
inline int leading_zeros(uint32_t a) { return std::countl_zero(a); }
inline uint32_t add(uint32_t a, uint32_t b, Format out, Round = kT, Overflow o = kSat) {
  check_word32("add", out, o);
  return a + b;
}
inline uint32_t sub(uint32_t a, uint32_t b, Format out, Round = kT, Overflow o = kSat) {
  check_word32("sub", out, o);
  return a - b;
}
inline uint32_t mul(uint32_t a, uint32_t b, Format out, Round = kT, Overflow o = kSat) {
  check_word32("mul", out, o);
  return a * b;
}
inline bool lt(uint32_t a, uint32_t b) { return a < b; }
inline bool le(uint32_t a, uint32_t b) { return a <= b; }
inline uint32_t select(bool c, uint32_t a, uint32_t b) { return c ? a : b; }
uint32_t constant(double v, Format fmt, const uint32_t*);  // v an integer in [0, 2^32)

// ---- double (no rounding, no saturation; kWrap is kept) -------------------------------------
// Rounding and saturation are quantisation and are dropped. Wrapping is not quantisation but
// modular arithmetic that algorithms rely on (an angle in turns wrapped to [0, 1) by dropping
// its integer bits), so with kWrap the double result is reduced into the format's range
// [min_value, max_value + lsb) exactly as the Fixed result would be, minus the rounding.
// Without kWrap the format is ignored.
inline double wrap_to_format(double a, Format fmt) {
  const double span = std::ldexp(1.0, fmt.w - fmt.f);
  const double lo = fmt.is_signed ? -0.5 * span : 0.0;
  return a - span * std::floor((a - lo) / span);
}
inline double apply_overflow(double a, Format fmt, Overflow o) {
  return o == Overflow::kWrap ? wrap_to_format(a, fmt) : a;
}
inline double add(double a, double b, Format out, Round = kT, Overflow o = kSat) { return apply_overflow(a + b, out, o); }
inline double sub(double a, double b, Format out, Round = kT, Overflow o = kSat) { return apply_overflow(a - b, out, o); }
inline double mul(double a, double b, Format out, Round = kT, Overflow o = kSat) { return apply_overflow(a * b, out, o); }
inline double neg(double a, Format out, Overflow o = kSat) { return apply_overflow(-a, out, o); }
inline double resize(double a, Format out, Round, Overflow o) { return apply_overflow(a, out, o); }
inline double scale_pow2(double a, int n) { return std::ldexp(a, n); }
inline bool lt(double a, double b) { return a < b; }
inline bool le(double a, double b) { return a <= b; }
inline double select(bool c, double a, double b) { return c ? a : b; }
inline double min(double a, double b) { return a < b ? a : b; }
inline double max(double a, double b) { return a < b ? b : a; }
inline double clamp(double a, double lo, double hi) { return a < lo ? lo : (a > hi ? hi : a); }
inline double constant(double v, Format, const double*) { return v; }

// A constant of type T in format fmt: num<T>(0.04, fmt).
template <class T>
[[gnu::always_inline]] inline T num(double v, Format fmt) {
  return constant(v, fmt, static_cast<const T*>(nullptr));
}

// name(v, "x"): names a value for the generated RTL (the tracer labels its node, so the wire is
// called after it); the identity for the other policies, so datapaths may call it freely.
inline const Fixed& name(const Fixed& v, const char*) { return v; }
inline double name(double v, const char*) { return v; }
inline uint32_t name(uint32_t v, const char*) { return v; }

}  // namespace mppi::hls
