// The out-of-line parts of the Fixed overloads of number_ops.hpp: the general cases with exact
// 128-bit intermediates (then resize_raw, the one place that rounds and saturates) and the
// exceptions. The common cases are inline in number_ops.hpp, with the same results.
#include "hls/number_ops.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mppi::hls {
namespace {

using i128 = __int128;

// Operands are aligned to the larger fraction count by a left shift; 63 bits of shift keep an
// int64 raw (and the sum of two such) inside 128 bits, so add/sub stay exact.
constexpr int kMaxAlign = 63;

int aligned_frac(const char* op, Format a, Format b) {
  const int d = a.f - b.f;
  if (d > kMaxAlign || d < -kMaxAlign) {
    throw std::invalid_argument(std::string(op) + ": formats " + a.str() + " and " + b.str() +
                                " differ by more than 63 fraction bits (no exact 128-bit sum)");
  }
  return std::max(a.f, b.f);
}

i128 align(int64_t raw, int f, int frac) { return static_cast<i128>(raw) * (i128{1} << (frac - f)); }

}  // namespace

void format_mismatch(const char* op, Format a, Format b) {
  throw std::logic_error(std::string(op) + ": operand formats differ (" + a.str() + " vs " + b.str() + ")");
}

namespace number_ops_detail {

namespace {

// The operands' formats of add_general / sub_general (their signal classes are not used).
Format operand(uint64_t wf, uint32_t mode, uint32_t sign_bit) {
  return fixed_detail::unpack_format(wf, (mode & sign_bit) != 0 ? 1u : 0u);
}

}  // namespace

int64_t add_general(int64_t a, uint64_t a_wf, int64_t b, uint64_t b_wf, uint64_t out_wf, uint32_t mode) {
  const Format fa = operand(a_wf, mode, 2u), fb = operand(b_wf, mode, 4u);
  const int f = aligned_frac("add", fa, fb);
  return fixed_detail::resize_raw_unpacked(align(a, fa.f, f) + align(b, fb.f, f), f,
                                           fixed_detail::unpack_format(out_wf, mode),
                                           fixed_detail::unpack_round(mode), fixed_detail::unpack_overflow(mode));
}

int64_t sub_general(int64_t a, uint64_t a_wf, int64_t b, uint64_t b_wf, uint64_t out_wf, uint32_t mode) {
  const Format fa = operand(a_wf, mode, 2u), fb = operand(b_wf, mode, 4u);
  const int f = aligned_frac("sub", fa, fb);
  return fixed_detail::resize_raw_unpacked(align(a, fa.f, f) - align(b, fb.f, f), f,
                                           fixed_detail::unpack_format(out_wf, mode),
                                           fixed_detail::unpack_round(mode), fixed_detail::unpack_overflow(mode));
}

// Sign of a - b, exact for any two formats.
int compare_general(int64_t a, int fa, int64_t b, int fb) {
  const int d = fa - fb;
  if (d <= kMaxAlign && d >= -kMaxAlign) {
    const int f = std::max(fa, fb);
    const i128 x = align(a, fa, f), y = align(b, fb, f);
    return x < y ? -1 : (x > y ? 1 : 0);
  }
  // More than 63 bits apart: a non-zero raw of the coarser operand is worth at least 2^64 units
  // of the finer one, more than any int64 raw, so its sign decides; otherwise the finer's does.
  const bool a_coarse = d < 0;
  const int64_t coarse = a_coarse ? a : b;
  const int64_t fine = a_coarse ? b : a;
  const int s = coarse != 0 ? (coarse > 0 ? 1 : -1) : (fine > 0 ? -1 : (fine < 0 ? 1 : 0));
  return a_coarse ? s : -s;
}

void format_mismatch_packed(const char* op, uint64_t a_wf, uint64_t b_wf, uint32_t signs) {
  format_mismatch(op, operand(a_wf, signs, 2u), operand(b_wf, signs, 4u));
}

void not_a_word(const char* op, uint64_t wf, uint32_t mode) {
  throw std::logic_error(std::string(op) + ": bit operations need an unsigned integer word (f = 0), got " +
                         fixed_detail::unpack_format(wf, mode).str());
}

void negative_shift(const char* op, int n) {
  throw std::invalid_argument(std::string(op) + ": negative shift " + std::to_string(n));
}

}  // namespace number_ops_detail

void check_word32(const char* op, Format out, Overflow o) {
  if (!(out == ufix(32, 0)) || o != Overflow::kWrap) {
    throw std::logic_error(std::string(op) + ": uint32 word arithmetic needs out = u32.0 and kWrap (got " +
                           out.str() + (o == Overflow::kWrap ? ", wrap)" : ", sat)"));
  }
}

uint32_t constant(double v, Format, const uint32_t*) {
  if (!(v >= 0.0 && v < 0x1p32) || v != static_cast<double>(static_cast<uint64_t>(v))) {
    throw std::invalid_argument("constant: " + std::to_string(v) + " is not a uint32 word");
  }
  return static_cast<uint32_t>(v);
}

}  // namespace mppi::hls
