// The one rounding-and-overflow function and the Format helpers (hls/FIXED.md).
#include "hls/fixed.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mppi::hls {
namespace {

using i128 = __int128;
using u128 = unsigned __int128;

thread_local SaturationCounters* t_counters = nullptr;

// Arithmetic right shift (floor of v / 2^s); for s >= 127 only the sign is left, which is the
// floor of any |v| < 2^127 divided by such a power.
i128 floor_shift(i128 v, int s) { return v >> std::min(s, 127); }

}  // namespace

void fixed_detail::count_saturation(SignalClass c) {
  if (t_counters != nullptr && c < SignalClass::kCount) ++t_counters->count[static_cast<int>(c)];
}

const char* to_string(SignalClass c) {
  switch (c) {
    case SignalClass::kState: return "state";
    case SignalClass::kControl: return "control";
    case SignalClass::kNoise: return "noise";
    case SignalClass::kCost: return "cost";
    case SignalClass::kWeight: return "weight";
    case SignalClass::kInternal: return "internal";
    case SignalClass::kCount: break;
  }
  return "unknown";
}

double Format::lsb() const { return std::ldexp(1.0, -f); }
double Format::max_value() const { return std::ldexp(static_cast<double>(max_raw()), -f); }
double Format::min_value() const { return std::ldexp(static_cast<double>(min_raw()), -f); }
std::string Format::str() const {
  std::string s(is_signed ? "s" : "u");  // appended piecewise: GCC 12 warns falsely on "u" + string
  s += std::to_string(w);
  s += '.';
  s += std::to_string(f);
  return s;
}

void SaturationCounters::clear() { std::fill(std::begin(count), std::end(count), uint64_t{0}); }
void set_saturation_counters(SaturationCounters* counters) { t_counters = counters; }
SaturationCounters* saturation_counters() { return t_counters; }

// The general case of resize_raw (fixed.hpp), any 128-bit raw and any shift; the inline fast
// path gives the same results where it applies.
int64_t fixed_detail::resize_raw_general(__int128 raw, int frac, uint64_t out_wf, uint32_t out_mode) {
  return resize_raw_unpacked(raw, frac, unpack_format(out_wf, out_mode), unpack_round(out_mode),
                             unpack_overflow(out_mode));
}

int64_t fixed_detail::resize_raw_unpacked(__int128 raw, int frac, Format out, Round r, Overflow o) {
  if (out.w < 1 || out.w > 63) {
    throw std::invalid_argument("resize: format " + out.str() + " has a width outside 1..63");
  }
  // 1. Align to out.f. `v` is the aligned value unless `huge` (a left shift that leaves the
  //    128-bit range: the magnitude is then >= 2^125, beyond every format). `low` holds the low
  //    64 bits of the aligned value in every case, which is all that wrapping needs.
  const int shift = frac - out.f;
  i128 v = raw;
  bool huge = false;
  uint64_t low = 0;
  if (shift > 0) {
    v = floor_shift(raw, shift);
    // Half up: floor(x / 2^s + 1/2) is floor(x / 2^s) plus the first dropped bit; this form
    // cannot overflow, unlike adding 2^(s-1) first.
    if (r == Round::kHalfUp) v += floor_shift(raw, shift - 1) & 1;
    low = static_cast<uint64_t>(static_cast<u128>(v));
  } else if (shift < 0) {
    const int s = -shift;
    low = s >= 128 ? 0 : static_cast<uint64_t>(static_cast<u128>(raw) << s);
    if (raw != 0) {
      const bool fits = s <= 125 && raw >= -(i128{1} << (125 - s)) && raw < (i128{1} << (125 - s));
      if (fits) {
        v = static_cast<i128>(static_cast<u128>(raw) << s);
      } else {
        huge = true;
      }
    }
  } else {
    low = static_cast<uint64_t>(static_cast<u128>(raw));
  }

  // 2. Overflow.
  if (o == Overflow::kSat) {
    const int64_t hi = out.max_raw();
    const int64_t lo = out.min_raw();
    const bool above = huge ? raw > 0 : v > hi;
    const bool below = huge ? raw < 0 : v < lo;
    if (above) {
      count_saturation(out.cls);
      return hi;
    }
    if (below) {
      count_saturation(out.cls);
      return lo;
    }
    return static_cast<int64_t>(v);
  }
  const uint64_t mask = (uint64_t{1} << out.w) - 1;  // w <= 63
  uint64_t bits = low & mask;
  if (out.is_signed && ((bits >> (out.w - 1)) & 1) != 0) bits |= ~mask;  // sign-extend
  return static_cast<int64_t>(bits);
}

// The general case of from_double (fixed.hpp).
int64_t fixed_detail::from_double_general(double v, uint64_t out_wf, uint32_t out_mode) {
  const Format out = unpack_format(out_wf, out_mode);
  if (std::isnan(v)) throw std::invalid_argument("from_double: NaN");
  const double x = std::ldexp(v, out.f);  // exact (a power-of-two scaling) unless it overflows
  double n = std::floor(x);
  if (x - n >= 0.5) n += 1.0;  // x - floor(x) is exact, so ties are seen exactly (x + 0.5 is not)
  // Any |n| beyond 2^100 saturates anyway; the clamp also maps +-infinity and keeps the
  // conversion to __int128 defined.
  n = std::clamp(n, -0x1p100, 0x1p100);
  return resize_raw_unpacked(static_cast<i128>(n), out.f, out, Round::kTrunc, Overflow::kSat);
}

double to_double(Fixed a) { return std::ldexp(static_cast<double>(a.raw), -a.fmt.f); }

}  // namespace mppi::hls
