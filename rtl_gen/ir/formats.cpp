// The IR's format rules: ranges of formats and the derived formats of exact operations.
//
// FORMAT RULES. An exact operation's result format is derived from its operands' formats:
//   Add, Sub: f = max(fa, fb); Mul: f = fa + fb; Neg: f = fa (the raw integers are aligned to f
//   by left shifts, which are exact).
//   Width: the smallest holding the whole interval of results the operand formats allow, e.g.
//   u8 + u8 -> u9, s8 + u8 -> s10, u8 - u8 -> s9, s8 * s8 -> s16, u1 * s8 -> s8, -s8 -> s9.
//   The result is signed iff that interval reaches below zero (so Sub and Neg are signed).
// The result never exceeds kMaxWidth bits (std::invalid_argument otherwise), so the interpreter
// evaluates every node in __int128 without overflow.
#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include "rtl_gen/ir/ir.hpp"

namespace mppi::rtl {
namespace {

int bit_width(u128 v) {
  const auto hi = static_cast<uint64_t>(v >> 64);
  return hi != 0 ? 64 + std::bit_width(hi) : std::bit_width(static_cast<uint64_t>(v));
}

// v * 2^s for a v whose shifted value is known to fit (s >= 0).
i128 shifted(i128 v, int s) { return static_cast<i128>(static_cast<u128>(v) << s); }

Format checked_result(const char* op, Format r) {
  if (r.w > kMaxWidth) {
    throw std::invalid_argument(std::string(op) + ": exact result needs " + std::to_string(r.w) + " bits (more than " +
                                std::to_string(kMaxWidth) + ")");
  }
  return r;
}

// The operands' common fraction count for add/sub, with hls's limit on the alignment; each
// aligned operand below kMaxWidth bits, so their sum and difference fit in __int128.
int aligned_frac(const char* op, Format a, Format b) {
  check_width(op, a);
  check_width(op, b);
  if (a.f - b.f > 63 || b.f - a.f > 63) {
    throw std::invalid_argument(std::string(op) + ": formats " + a.str() + " and " + b.str() +
                                " differ by more than 63 fraction bits");
  }
  const int f = std::max(a.f, b.f);
  if (a.w + (f - a.f) >= kMaxWidth || b.w + (f - b.f) >= kMaxWidth) {
    throw std::invalid_argument(std::string(op) + ": aligned operands " + a.str() + ", " + b.str() + " exceed " +
                                std::to_string(kMaxWidth) + " bits");
  }
  return f;
}

}  // namespace

void check_width(const char* what, Format f) {
  if (f.w < 1 || f.w > kMaxWidth) {
    throw std::invalid_argument(std::string(what) + ": format " + f.str() + " needs a width in 1.." +
                                std::to_string(kMaxWidth));
  }
}

i128 min_raw(Format f) { return f.is_signed ? -(i128{1} << (f.w - 1)) : 0; }
i128 max_raw(Format f) { return f.is_signed ? (i128{1} << (f.w - 1)) - 1 : (i128{1} << f.w) - 1; }
bool fits(i128 raw, Format f) { return raw >= min_raw(f) && raw <= max_raw(f); }

std::string raw_string(i128 raw) {
  u128 m = raw < 0 ? -static_cast<u128>(raw) : static_cast<u128>(raw);
  std::string s;
  do {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(m % 10)));
    m /= 10;
  } while (m != 0);
  if (raw < 0) s.insert(s.begin(), '-');
  return s;
}

Format format_for_range(i128 lo, i128 hi, int f) {
  if (lo >= 0) return hls::ufix(std::max(bit_width(static_cast<u128>(hi)), 1), f);
  // Signed: one bit more than the magnitude bits of either end (~lo = -lo - 1 >= 0).
  const int w_lo = bit_width(static_cast<u128>(~lo)) + 1;
  const int w_hi = hi >= 0 ? bit_width(static_cast<u128>(hi)) + 1 : 1;
  return hls::sfix(std::max(w_lo, w_hi), f);
}

Format add_format(Format a, Format b) {
  const int f = aligned_frac("add", a, b);
  const int sa = f - a.f, sb = f - b.f;
  return checked_result("add", format_for_range(shifted(min_raw(a), sa) + shifted(min_raw(b), sb),
                                                shifted(max_raw(a), sa) + shifted(max_raw(b), sb), f));
}

Format sub_format(Format a, Format b) {
  const int f = aligned_frac("sub", a, b);
  const int sa = f - a.f, sb = f - b.f;
  return checked_result("sub", format_for_range(shifted(min_raw(a), sa) - shifted(max_raw(b), sb),
                                                shifted(max_raw(a), sa) - shifted(min_raw(b), sb), f));
}

Format add_sub_format(Format a, Format b) {
  const Format s = add_format(a, b), d = sub_format(a, b);  // one fraction count: both align to it
  return checked_result("add_sub", format_for_range(std::min(min_raw(s), min_raw(d)), std::max(max_raw(s), max_raw(d)), s.f));
}

Format mul_format(Format a, Format b) {
  check_width("mul", a);
  check_width("mul", b);
  // Corner products are below 2^127 in magnitude when the widths add up to at most 127.
  if (a.w + b.w > kMaxWidth + 1) {
    throw std::invalid_argument("mul: " + a.str() + " * " + b.str() + " exceeds " + std::to_string(kMaxWidth) + " bits");
  }
  const i128 c[4] = {min_raw(a) * min_raw(b), min_raw(a) * max_raw(b), max_raw(a) * min_raw(b), max_raw(a) * max_raw(b)};
  return checked_result("mul", format_for_range(*std::min_element(c, c + 4), *std::max_element(c, c + 4), a.f + b.f));
}

Format neg_format(Format a) {
  check_width("neg", a);
  return checked_result("neg", format_for_range(-max_raw(a), -min_raw(a), a.f));
}

Format scale_pow2_format(Format a, int n) { return Format{a.w, a.f - n, a.is_signed, a.cls}; }

// The finer value is floored to the coarser grid, and its dropped bits break a tie (|x| < 2^126,
// so a shift of 127 or more leaves the sign).
int compare_scaled(i128 x, int fx, i128 y, int fy) {
  if (fx < fy) return -compare_scaled(y, fy, x, fx);
  const int d = fx - fy;
  if (d == 0) return (x > y) - (x < y);
  const i128 q = x >> std::min(d, 127);
  const bool rest = d >= 127 ? x != 0 : (static_cast<u128>(x) & ((u128{1} << d) - 1)) != 0;
  if (q != y) return q < y ? -1 : 1;
  return rest ? 1 : 0;
}

}  // namespace mppi::rtl
