// The fixed-point number type (hls/fixed.hpp) and its operations (hls/number_ops.hpp): resize's
// rounding and overflow modes at the edges, against an independent reference on random values;
// saturation counters; exact mixed-format arithmetic; conversions; comparisons; word operations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

#include "hls/fixed.hpp"
#include "hls/number_ops.hpp"

namespace mppi::hls {
namespace {

using i128 = __int128;

// ---- An independent reference of resize_raw: integer division and modulo, not shifts --------
// Domain: |raw| < 2^120, right shifts <= 126, left shifts that keep |raw 2^s| < 2^125.
i128 pow2(int s) { return i128{1} << s; }

i128 floor_div(i128 v, i128 d) {
  i128 q = v / d;
  if (v % d != 0 && v < 0) --q;
  return q;
}

int64_t reference_resize(i128 raw, int frac, Format out, Round r, Overflow o) {
  const int shift = frac - out.f;
  i128 v;
  if (shift > 0) {
    v = floor_div(raw + (r == Round::kHalfUp ? pow2(shift - 1) : 0), pow2(shift));
  } else {
    v = raw * pow2(-shift);
  }
  const i128 lo = out.is_signed ? -pow2(out.w - 1) : 0;
  const i128 hi = out.is_signed ? pow2(out.w - 1) - 1 : pow2(out.w) - 1;
  if (o == Overflow::kSat) return static_cast<int64_t>(v < lo ? lo : (v > hi ? hi : v));
  const i128 m = v - floor_div(v - lo, pow2(out.w)) * pow2(out.w);  // into [lo, lo + 2^w)
  return static_cast<int64_t>(m);
}

bool in_reference_domain(i128 v, int frac, Format out) {
  const i128 m = v < 0 ? -v : v;
  int bits = 0;
  while (bits < 127 && (m >> bits) != 0) ++bits;
  const int shift = frac - out.f;
  return bits < 120 && shift <= 126 && (shift >= 0 || bits - shift < 125);
}

int64_t rr(int64_t raw, int frac, Format out, Round r, Overflow o) { return resize_raw(raw, frac, out, r, o).raw; }

// ---- Format -----------------------------------------------------------------------------------

TEST(Format, RangesAndNames) {
  EXPECT_EQ(sfix(1, 0).max_raw(), 0);
  EXPECT_EQ(sfix(1, 0).min_raw(), -1);
  EXPECT_EQ(ufix(1, 0).max_raw(), 1);
  EXPECT_EQ(ufix(1, 0).min_raw(), 0);
  EXPECT_EQ(sfix(2, 0).max_raw(), 1);
  EXPECT_EQ(sfix(2, 0).min_raw(), -2);
  EXPECT_EQ(ufix(32, 0).max_raw(), 0xFFFFFFFFll);
  EXPECT_EQ(sfix(63, 0).max_raw(), (int64_t{1} << 62) - 1);
  EXPECT_EQ(sfix(63, 0).min_raw(), -(int64_t{1} << 62));
  EXPECT_EQ(ufix(63, 0).max_raw(), std::numeric_limits<int64_t>::max());
  EXPECT_EQ(sfix(18, 12).lsb(), 1.0 / 4096);
  EXPECT_EQ(sfix(18, 12).max_value(), 32.0 - 1.0 / 4096);
  EXPECT_EQ(sfix(18, 12).min_value(), -32.0);
  EXPECT_EQ(ufix(24, 24).max_value(), 1.0 - std::ldexp(1.0, -24));
  EXPECT_EQ(sfix(8, -4).lsb(), 16.0);  // negative fraction bits: a coarse LSB
  EXPECT_EQ(sfix(18, 12).str(), "s18.12");
  EXPECT_EQ(ufix(24, 24).str(), "u24.24");
  EXPECT_STREQ(to_string(SignalClass::kCost), "cost");
  EXPECT_STREQ(to_string(SignalClass::kInternal), "internal");
  EXPECT_TRUE(sfix(8, 4, SignalClass::kCost) == sfix(8, 4));  // the class is not part of the format
  EXPECT_FALSE(sfix(8, 4) == ufix(8, 4));
}

// ---- resize: rounding -------------------------------------------------------------------------

TEST(Resize, TruncIsFloorHalfUpTiesTowardsPlusInfinity) {
  const Format o = sfix(16, 0);
  struct Case {
    int64_t raw;
    int frac;
    int64_t trunc, half_up;
  };
  const Case cases[] = {
      {5, 1, 2, 3},      // 2.5: tie, up
      {-5, 1, -3, -2},   // -2.5: floor -3, tie towards +inf -2
      {-3, 1, -2, -1},   // -1.5
      {-1, 1, -1, 0},    // -0.5
      {1, 1, 0, 1},      // 0.5
      {7, 2, 1, 2},      // 1.75
      {-7, 2, -2, -2},   // -1.75
      {-6, 2, -2, -1},   // -1.5
      {-9, 2, -3, -2},   // -2.25
      {9, 2, 2, 2},      // 2.25
      {0, 40, 0, 0},
      {-1, 40, -1, 0},   // -2^-40: floor -1, rounds to 0
      {(int64_t{1} << 39) - 1, 40, 0, 0},  // just below 1/2
      {int64_t{1} << 39, 40, 0, 1},        // exactly 1/2
  };
  for (const Case& c : cases) {
    EXPECT_EQ(rr(c.raw, c.frac, o, kT, kSat), c.trunc) << c.raw << " / 2^" << c.frac;
    EXPECT_EQ(rr(c.raw, c.frac, o, kR, kSat), c.half_up) << c.raw << " / 2^" << c.frac;
  }
}

TEST(Resize, LeftShiftsAreExactAndSameFormatIsIdentity) {
  EXPECT_EQ(rr(3, 0, sfix(16, 4), kT, kSat), 48);
  EXPECT_EQ(rr(-3, 0, sfix(16, 4), kR, kSat), -48);
  EXPECT_EQ(rr(-3, -2, sfix(16, 0), kT, kSat), -12);  // f = -2: raw counts fours
  const Fixed a{-12345, sfix(20, 7)};
  const Fixed b = resize(a, sfix(20, 7), kR, kSat);
  EXPECT_EQ(b.raw, a.raw);
  EXPECT_TRUE(b.fmt == a.fmt);
}

TEST(Resize, ShiftsBeyondTheIntermediateWidth) {
  // Right shifts of 127 and more leave the sign only.
  for (int frac : {126, 127, 128, 200, 5000}) {
    EXPECT_EQ(rr(12345, frac, sfix(8, 0), kT, kSat), 0) << frac;
    EXPECT_EQ(rr(12345, frac, sfix(8, 0), kR, kSat), 0) << frac;
    EXPECT_EQ(rr(-12345, frac, sfix(8, 0), kT, kSat), -1) << frac;
    EXPECT_EQ(rr(-12345, frac, sfix(8, 0), kR, kSat), 0) << frac;
  }
  const i128 big = (i128{1} << 126) + 12345;  // near the top of the 128-bit range
  EXPECT_EQ(resize_raw(big, 126, sfix(8, 0), kT, kSat).raw, 1);
  EXPECT_EQ(resize_raw(-big, 126, sfix(8, 0), kT, kSat).raw, -2);
  EXPECT_EQ(resize_raw(-big, 127, sfix(8, 0), kR, kSat).raw, -1);  // -0.5000...01 rounds to -1
  // Left shifts out of the 128-bit range: saturate by sign; wrap keeps zero low bits.
  for (int s : {64, 100, 125, 126, 127, 128, 1000}) {
    EXPECT_EQ(rr(1, 0, sfix(63, -s), kT, kSat), 0) << "a coarse output: 1 / 2^" << s;
    EXPECT_EQ(rr(1, -s, sfix(63, 0), kT, kSat), sfix(63, 0).max_raw()) << s;
    EXPECT_EQ(rr(-1, -s, sfix(63, 0), kT, kSat), sfix(63, 0).min_raw()) << s;
    EXPECT_EQ(rr(-1, -s, ufix(40, 0), kT, kSat), 0) << s;
    EXPECT_EQ(rr(1, -s, sfix(63, 0), kT, kWrap), 0) << s;  // the low 63 bits of 2^s are zero
    EXPECT_EQ(rr(0, -s, sfix(63, 0), kT, kSat), 0) << s;
  }
  EXPECT_EQ(rr(3, -61, sfix(63, 0), kT, kWrap), -(int64_t{1} << 61));  // 3 * 2^61 wraps to -2^61
  EXPECT_EQ(rr(1, -62, sfix(63, 0), kT, kWrap), -(int64_t{1} << 62));
  EXPECT_EQ(rr(1, -62, sfix(63, 0), kT, kSat), (int64_t{1} << 62) - 1);
  EXPECT_EQ(rr(1, -62, ufix(63, 0), kT, kSat), int64_t{1} << 62);
}

TEST(Resize, SaturateAndWrapAtTheEdges) {
  for (int w : {1, 2, 32, 63}) {
    for (bool sgn : {true, false}) {
      const Format f = sgn ? sfix(w, 0) : ufix(w, 0);
      const int64_t hi = f.max_raw(), lo = f.min_raw();
      const i128 span = i128{1} << w;
      SCOPED_TRACE(f.str());
      for (Round r : {kT, kR}) {
        EXPECT_EQ(resize_raw(hi, 0, f, r, kSat).raw, hi);
        EXPECT_EQ(resize_raw(lo, 0, f, r, kSat).raw, lo);
        EXPECT_EQ(resize_raw(i128{hi} + 1, 0, f, r, kSat).raw, hi);
        EXPECT_EQ(resize_raw(i128{lo} - 1, 0, f, r, kSat).raw, lo);
        EXPECT_EQ(resize_raw(i128{hi} + 1, 0, f, r, kWrap).raw, lo);  // one past the top wraps to the bottom
        EXPECT_EQ(resize_raw(i128{lo} - 1, 0, f, r, kWrap).raw, hi);
        EXPECT_EQ(resize_raw(i128{hi} + span, 0, f, r, kWrap).raw, hi);
        EXPECT_EQ(resize_raw(i128{lo} - 5 * span, 0, f, r, kWrap).raw, lo);
        // Half up at the top: hi + 1/2 rounds to hi + 1, which saturates or wraps.
        EXPECT_EQ(resize_raw(2 * i128{hi} + 1, 1, f, kR, kSat).raw, hi);
        EXPECT_EQ(resize_raw(2 * i128{hi} + 1, 1, f, kR, kWrap).raw, lo);
        EXPECT_EQ(resize_raw(2 * i128{hi} + 1, 1, f, kT, kSat).raw, hi);
      }
    }
  }
  // Width 1: signed holds {-1, 0}, unsigned {0, 1}.
  EXPECT_EQ(rr(1, 0, sfix(1, 0), kT, kWrap), -1);
  EXPECT_EQ(rr(1, 0, sfix(1, 0), kT, kSat), 0);
  EXPECT_EQ(rr(2, 0, ufix(1, 0), kT, kWrap), 0);
  EXPECT_EQ(rr(-1, 0, ufix(1, 0), kT, kWrap), 1);
  EXPECT_EQ(rr(-1, 0, ufix(1, 0), kT, kSat), 0);
  // Unsigned 32-bit words: modulo 2^32.
  EXPECT_EQ(rr(-1, 0, ufix(32, 0), kT, kWrap), 0xFFFFFFFFll);
  EXPECT_EQ(resize_raw(i128{0x1234567890ll} * 0x10001, 0, ufix(32, 0), kT, kWrap).raw,
            static_cast<int64_t>(static_cast<uint32_t>(0x1234567890ll * 0x10001)));
}

TEST(Resize, InvalidWidthsThrow) {
  EXPECT_THROW(rr(1, 0, sfix(0, 0), kT, kSat), std::invalid_argument);
  EXPECT_THROW(rr(1, 0, sfix(64, 0), kT, kSat), std::invalid_argument);
}

TEST(Resize, RandomValuesAgainstTheReference) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> bits(0, 119), frac(-40, 120), w(1, 63), fo(-20, 80);
  for (int i = 0; i < 300000; ++i) {
    const int nb = bits(rng);
    i128 raw = (static_cast<i128>(rng()) << 64 | rng()) & ((i128{1} << nb) - 1);
    if (rng() & 1) raw = -raw;
    const int fr = frac(rng);
    Format out = (rng() & 1) ? sfix(w(rng), fo(rng)) : ufix(w(rng), fo(rng));
    const int s = out.f - fr;  // left shift when positive
    if ((s > 0 && nb + s >= 125) || s < -126) continue;  // outside the reference's domain
    const Round r = (rng() & 1) ? kT : kR;
    const Overflow o = (rng() & 1) ? kSat : kWrap;
    ASSERT_EQ(resize_raw(raw, fr, out, r, o).raw, reference_resize(raw, fr, out, r, o))
        << "raw bits " << nb << " frac " << fr << " -> " << out.str() << (r == kT ? " trunc" : " half-up")
        << (o == kSat ? " sat" : " wrap");
  }
}

// ---- saturation counters ----------------------------------------------------------------------

TEST(SaturationCounters, CountPerClassOnlyWhenSaturating) {
  SaturationCounters sc;
  set_saturation_counters(&sc);
  const Format cost = sfix(8, 0, SignalClass::kCost), noise = ufix(8, 0, SignalClass::kNoise);
  rr(1000, 0, cost, kT, kSat);
  rr(-1000, 0, cost, kT, kSat);
  rr(100, 0, cost, kT, kSat);    // in range
  rr(1000, 0, cost, kT, kWrap);  // wrapping is not saturation
  rr(-1, 0, noise, kT, kSat);
  (void)from_double(1e9, sfix(16, 4, SignalClass::kState));  // inputs count too
  (void)add(Fixed{100, sfix(8, 0)}, Fixed{100, sfix(8, 0)}, sfix(8, 0, SignalClass::kWeight));
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kCost)], 2u);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kNoise)], 1u);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kState)], 1u);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kWeight)], 1u);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kControl)], 0u);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kInternal)], 0u);

  // Per thread: another thread's saturations are not seen here.
  std::thread([&] { rr(1000, 0, cost, kT, kSat); }).join();
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kCost)], 2u);

  sc.clear();
  for (uint64_t c : sc.count) EXPECT_EQ(c, 0u);
  set_saturation_counters(nullptr);
  rr(1000, 0, cost, kT, kSat);  // no counters installed: nothing to count into
  for (uint64_t c : sc.count) EXPECT_EQ(c, 0u);
}

// ---- conversions ------------------------------------------------------------------------------

TEST(FromDouble, RoundsHalfUpAndSaturates) {
  EXPECT_EQ(from_double(0.5, sfix(8, 4)).raw, 8);
  EXPECT_EQ(from_double(1.0 / 3.0, sfix(20, 16)).raw, 21845);  // 21845.33
  EXPECT_EQ(from_double(2.0 / 3.0, sfix(20, 16)).raw, 43691);  // 43690.67
  EXPECT_EQ(from_double(2.5, sfix(8, 0)).raw, 3);
  EXPECT_EQ(from_double(-2.5, sfix(8, 0)).raw, -2);
  EXPECT_EQ(from_double(-2.5000001, sfix(8, 0)).raw, -3);
  EXPECT_EQ(from_double(0.49999999999999994, sfix(8, 0)).raw, 0);  // x + 0.5 would round to 1
  EXPECT_EQ(from_double(0x1p52 + 1, sfix(63, 0)).raw, (int64_t{1} << 52) + 1);  // odd above 2^52
  EXPECT_EQ(from_double(0x1p51 + 0.5, sfix(63, 0)).raw, (int64_t{1} << 51) + 1);  // a tie at 2^51
  EXPECT_EQ(from_double(0x1p51 + 1.5, sfix(63, 0)).raw, (int64_t{1} << 51) + 2);
  EXPECT_EQ(from_double(-0.75, sfix(8, 2)).raw, -3);
  EXPECT_EQ(from_double(96.0, sfix(8, -5)).raw, 3);  // 96 = 3 * 32
  EXPECT_EQ(from_double(1e30, sfix(16, 4)).raw, sfix(16, 4).max_raw());
  EXPECT_EQ(from_double(-1e30, sfix(16, 4)).raw, sfix(16, 4).min_raw());
  EXPECT_EQ(from_double(-0.1, ufix(16, 4)).raw, 0);
  EXPECT_EQ(from_double(std::numeric_limits<double>::infinity(), ufix(63, 10)).raw, ufix(63, 10).max_raw());
  EXPECT_EQ(from_double(-std::numeric_limits<double>::infinity(), sfix(63, 10)).raw, sfix(63, 10).min_raw());
  EXPECT_EQ(from_double(1e-300, sfix(16, 4)).raw, 0);
  EXPECT_THROW(from_double(std::nan(""), sfix(16, 4)), std::invalid_argument);
  EXPECT_TRUE(from_double(1.0, sfix(16, 4, SignalClass::kCost)).fmt == sfix(16, 4));
  EXPECT_EQ(from_double(1.0, sfix(16, 4, SignalClass::kCost)).fmt.cls, SignalClass::kCost);
}

TEST(ToDouble, KnownValues) {
  EXPECT_EQ(to_double(Fixed{3, sfix(8, 2)}), 0.75);
  EXPECT_EQ(to_double(Fixed{-3, sfix(8, 2)}), -0.75);
  EXPECT_EQ(to_double(Fixed{3, sfix(8, -2)}), 12.0);
  EXPECT_EQ(to_double(Fixed{1 << 24, ufix(25, 24)}), 1.0);
  EXPECT_EQ(to_double(Fixed{1, ufix(25, 24)}), std::ldexp(1.0, -24));
  std::mt19937_64 rng(3);
  for (int i = 0; i < 10000; ++i) {  // round trip: every value with <= 53 significant bits
    const Format f = sfix(50, static_cast<int>(rng() % 60) - 5);
    const Fixed a{static_cast<int64_t>(rng() % (uint64_t{1} << 49)) - (int64_t{1} << 48), f};
    ASSERT_EQ(from_double(to_double(a), f).raw, a.raw);
  }
}

// ---- arithmetic -------------------------------------------------------------------------------

Format random_format(std::mt19937_64& rng, int max_w) {
  const int w = 1 + static_cast<int>(rng() % static_cast<uint64_t>(max_w));
  const int f = static_cast<int>(rng() % 61) - 20;
  return (rng() & 1) ? sfix(w, f) : ufix(w, f);
}

Fixed random_value(std::mt19937_64& rng, Format f) {
  const i128 span = static_cast<i128>(f.max_raw()) - f.min_raw() + 1;
  return {static_cast<int64_t>(f.min_raw() + static_cast<i128>(rng()) % span), f};
}

TEST(Arith, MixedFormatAddSubMulAreExactBeforeOneResize) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200000; ++i) {
    const Fixed a = random_value(rng, random_format(rng, 63));
    const Fixed b = random_value(rng, random_format(rng, 63));
    const Format out = random_format(rng, 63);
    const Round r = (rng() & 1) ? kT : kR;
    const Overflow o = (rng() & 1) ? kSat : kWrap;
    const int f = std::max(a.fmt.f, b.fmt.f);
    // Exact values, aligned by multiplication (the implementation shifts).
    const i128 ea = static_cast<i128>(a.raw) * pow2(f - a.fmt.f), eb = static_cast<i128>(b.raw) * pow2(f - b.fmt.f);
    ASSERT_EQ(add(a, b, out, r, o).raw, resize_raw(ea + eb, f, out, r, o).raw);
    ASSERT_EQ(sub(a, b, out, r, o).raw, resize_raw(ea - eb, f, out, r, o).raw);
    const i128 p = static_cast<i128>(a.raw) * b.raw;
    ASSERT_EQ(mul(a, b, out, r, o).raw, resize_raw(p, a.fmt.f + b.fmt.f, out, r, o).raw);
    if (in_reference_domain(p, a.fmt.f + b.fmt.f, out)) {
      ASSERT_EQ(mul(a, b, out, r, o).raw, reference_resize(p, a.fmt.f + b.fmt.f, out, r, o));
    }
    if (in_reference_domain(ea + eb, f, out)) {
      ASSERT_EQ(add(a, b, out, r, o).raw, reference_resize(ea + eb, f, out, r, o));
      ASSERT_EQ(sub(a, b, out, r, o).raw, reference_resize(ea - eb, f, out, r, o));
    }
  }
  // With a wide enough result the value is exact: compare with long double (64-bit mantissa).
  for (int i = 0; i < 100000; ++i) {
    const Fixed a = random_value(rng, sfix(31, static_cast<int>(rng() % 40) - 5));
    const Fixed b = random_value(rng, sfix(31, static_cast<int>(rng() % 40) - 5));
    const long double va = std::ldexp(static_cast<long double>(a.raw), -a.fmt.f);
    const long double vb = std::ldexp(static_cast<long double>(b.raw), -b.fmt.f);
    const Fixed p = mul(a, b, sfix(63, a.fmt.f + b.fmt.f));
    ASSERT_EQ(std::ldexp(static_cast<long double>(p.raw), -p.fmt.f), va * vb);
    const Format sf = sfix(63, std::max(a.fmt.f, b.fmt.f));
    if (std::abs(a.fmt.f - b.fmt.f) <= 28) {  // the sum then fits 63 bits
      const Fixed s = add(a, b, sf);
      ASSERT_EQ(std::ldexp(static_cast<long double>(s.raw), -s.fmt.f), va + vb);
    }
  }
}

TEST(Arith, ExtremeOperands) {
  const Fixed mn{std::numeric_limits<int64_t>::min() / 2, sfix(63, 0)};  // -2^62
  EXPECT_EQ(mul(mn, mn, sfix(63, 0), kT, kSat).raw, sfix(63, 0).max_raw());
  EXPECT_EQ(mul(mn, mn, sfix(63, -62)).raw, sfix(63, -62).max_raw());  // 2^62 units: one too many
  EXPECT_EQ(mul(mn, mn, sfix(63, -63)).raw, int64_t{1} << 61);  // 2^124 / 2^63
  // Alignment by 63 bits is the limit for an exact 128-bit sum.
  const Fixed a{sfix(63, 0).max_raw(), sfix(63, 0)}, b{1, sfix(2, 63)};
  EXPECT_EQ(add(a, b, sfix(63, 0)).raw, a.raw);
  EXPECT_EQ(add(a, b, sfix(63, 0), kR).raw, a.raw);
  EXPECT_THROW(add(a, Fixed{1, sfix(2, 64)}, sfix(63, 0)), std::invalid_argument);
  EXPECT_THROW(sub(a, Fixed{1, sfix(2, 64)}, sfix(63, 0)), std::invalid_argument);
  EXPECT_NO_THROW(mul(a, Fixed{1, sfix(2, 200)}, sfix(63, 0)));  // products never align
}

TEST(Arith, NegAndScalePow2) {
  EXPECT_EQ(neg(Fixed{5, sfix(8, 1)}, sfix(8, 1)).raw, -5);
  EXPECT_EQ(neg(Fixed{-128, sfix(8, 0)}, sfix(8, 0)).raw, 127);  // saturates
  EXPECT_EQ(neg(Fixed{-128, sfix(8, 0)}, sfix(8, 0), kWrap).raw, -128);
  EXPECT_EQ(neg(Fixed{-128, sfix(8, 0)}, sfix(9, 0)).raw, 128);
  EXPECT_EQ(neg(Fixed{5, sfix(8, 1)}, sfix(8, 0)).raw, -3);  // -2.5 truncated (floor)
  EXPECT_EQ(neg(Fixed{5, ufix(8, 0)}, ufix(8, 0)).raw, 0);
  const Fixed a{-7, sfix(10, 3)};
  const Fixed b = scale_pow2(a, 5);
  EXPECT_EQ(b.raw, -7);
  EXPECT_EQ(b.fmt.f, -2);
  EXPECT_EQ(b.fmt.w, 10);
  EXPECT_EQ(to_double(b), to_double(a) * 32);
  EXPECT_EQ(to_double(scale_pow2(a, -4)), to_double(a) / 16);
}

// ---- comparisons and multiplexers -------------------------------------------------------------

TEST(Compare, ExactAcrossFormats) {
  EXPECT_TRUE(le(Fixed{1, sfix(8, 0)}, Fixed{256, sfix(16, 8)}));  // 1 == 1
  EXPECT_FALSE(lt(Fixed{1, sfix(8, 0)}, Fixed{256, sfix(16, 8)}));
  EXPECT_TRUE(lt(Fixed{255, sfix(16, 8)}, Fixed{1, sfix(8, 0)}));
  EXPECT_TRUE(lt(Fixed{-1, sfix(8, 0)}, Fixed{0, ufix(8, 0)}));
  // Fraction counts more than 63 apart.
  EXPECT_TRUE(lt(Fixed{1, sfix(8, 100)}, Fixed{1, sfix(8, 0)}));
  EXPECT_TRUE(lt(Fixed{-1, sfix(8, 0)}, Fixed{-1, sfix(8, 100)}));
  EXPECT_TRUE(lt(Fixed{0, sfix(8, 0)}, Fixed{1, sfix(8, 100)}));
  EXPECT_TRUE(lt(Fixed{-1, sfix(8, 100)}, Fixed{0, sfix(8, 0)}));
  EXPECT_TRUE(le(Fixed{0, sfix(8, 100)}, Fixed{0, sfix(8, 0)}));
  EXPECT_FALSE(lt(Fixed{0, sfix(8, 100)}, Fixed{0, sfix(8, 0)}));
  std::mt19937_64 rng(5);
  for (int i = 0; i < 300000; ++i) {
    const Format fa = random_format(rng, 63);
    Format fb = random_format(rng, 63);
    if (rng() % 8 == 0) fb.f += 100;  // far apart
    Fixed a = random_value(rng, fa), b = random_value(rng, fb);
    if (rng() % 4 == 0 && fb.f >= fa.f && fb.f - fa.f < 20) {  // equal values, different formats
      const i128 v = static_cast<i128>(a.raw) * pow2(fb.f - fa.f);
      if (v >= fb.min_raw() && v <= fb.max_raw()) b.raw = static_cast<int64_t>(v);
    }
    // long double holds every int64 raw and every power of two here exactly.
    const long double va = std::ldexp(static_cast<long double>(a.raw), -a.fmt.f);
    const long double vb = std::ldexp(static_cast<long double>(b.raw), -b.fmt.f);
    ASSERT_EQ(lt(a, b), va < vb);
    ASSERT_EQ(le(a, b), va <= vb);
    ASSERT_EQ(lt(b, a), vb < va);
  }
}

TEST(Select, MultiplexersNeedOneFormat) {
  const Format f = sfix(12, 4);
  const Fixed a{-20, f}, b{33, f};
  EXPECT_EQ(select(true, a, b).raw, -20);
  EXPECT_EQ(select(false, a, b).raw, 33);
  EXPECT_EQ(min(a, b).raw, -20);
  EXPECT_EQ(max(a, b).raw, 33);
  EXPECT_EQ(clamp(Fixed{100, f}, a, b).raw, 33);
  EXPECT_EQ(clamp(Fixed{-100, f}, a, b).raw, -20);
  EXPECT_EQ(clamp(Fixed{0, f}, a, b).raw, 0);
  const Fixed c{33, sfix(12, 5)};
  EXPECT_THROW(select(true, a, c), std::logic_error);
  EXPECT_THROW(min(a, c), std::logic_error);
  EXPECT_THROW(max(a, c), std::logic_error);
  EXPECT_THROW(clamp(a, a, c), std::logic_error);
  EXPECT_NO_THROW(select(true, a, Fixed{1, sfix(12, 4, SignalClass::kCost)}));  // class is not format
  EXPECT_EQ(num<Fixed>(0.25, f).raw, 4);
  EXPECT_EQ(num<double>(0.3, f), 0.3);
}

// ---- integer words ----------------------------------------------------------------------------

// The noise generator's word functions (vectors/NOISE.md), once for both word types.
template <class W>
W fmix32(W h) {
  const Format w32 = ufix(32, 0);
  h = bxor(h, shr(h, 16));
  h = mul(h, num<W>(0x85EBCA6B, w32), w32, kT, kWrap);
  h = bxor(h, shr(h, 13));
  h = mul(h, num<W>(0xC2B2AE35, w32), w32, kT, kWrap);
  return bxor(h, shr(h, 16));
}

template <class W>
W xorshift32(W& s) {
  s = bxor(s, shl(s, 13));
  s = bxor(s, shr(s, 17));
  s = bxor(s, shl(s, 5));
  return s;
}

uint32_t bits_of(uint32_t w) { return w; }
uint32_t bits_of(Fixed w) { return static_cast<uint32_t>(w.raw); }

template <class W>
void check_noise_words() {
  const Format w32 = ufix(32, 0);
  EXPECT_EQ(bits_of(fmix32(num<W>(1, w32))), 0x514E28B7u);
  EXPECT_EQ(bits_of(fmix32(num<W>(0xDEADBEEF, w32))), 0x0DE5C6A9u);
  W s = num<W>(1, w32);
  EXPECT_EQ(bits_of(xorshift32(s)), 0x00042021u);
  EXPECT_EQ(bits_of(xorshift32(s)), 0x04080601u);
  EXPECT_EQ(bits_of(xorshift32(s)), 0x9DCCA8C5u);
  EXPECT_EQ(bits_of(xorshift32(s)), 0x1255994Fu);
  // a = seed + 0x9E3779B9 * (s + 1): modular add and multiply.
  const W a = add(num<W>(123456789, w32), mul(num<W>(0x9E3779B9, w32), num<W>(4294967295.0, w32), w32, kT, kWrap),
                  w32, kT, kWrap);
  EXPECT_EQ(bits_of(a), static_cast<uint32_t>(123456789u + 0x9E3779B9u * 4294967295u));
  EXPECT_TRUE(lt(num<W>(0, w32), a));
  EXPECT_EQ(bits_of(select(false, a, num<W>(0x6D2B79F5, w32))), 0x6D2B79F5u);
}

TEST(Words, NoiseKnownAnswersForBothWordTypes) {
  check_noise_words<uint32_t>();
  check_noise_words<Fixed>();
}

TEST(Words, BitOperationsWrapToTheWidth) {
  const Format w32 = ufix(32, 0), w24 = ufix(24, 0);
  const Fixed x{0x80000001ll, w32};
  EXPECT_EQ(shl(x, 1).raw, 2);
  EXPECT_EQ(shl(x, 31).raw, 0x80000000ll);
  EXPECT_EQ(shl(x, 32).raw, 0);
  EXPECT_EQ(shl(x, 100).raw, 0);
  EXPECT_EQ(shr(x, 31).raw, 1);
  EXPECT_EQ(shr(x, 32).raw, 0);
  EXPECT_EQ(shr(x, 0).raw, x.raw);
  EXPECT_EQ(shl(Fixed{0xABCDEF, w24}, 8).raw, 0xCDEF00);
  EXPECT_EQ(bxor(Fixed{0xF0F0, w24}, Fixed{0xFF00, w24}).raw, 0x0FF0);
  EXPECT_EQ(leading_zeros(Fixed{0, w32}), 32);
  EXPECT_EQ(leading_zeros(Fixed{1, w32}), 31);
  EXPECT_EQ(leading_zeros(x), 0);
  EXPECT_EQ(leading_zeros(Fixed{1, w24}), 23);
  EXPECT_EQ(leading_zeros(Fixed{1, ufix(63, 0)}), 62);
  EXPECT_EQ(leading_zeros(Fixed{-1, sfix(8, 0)}), 0);  // the raw bits within the width
  EXPECT_EQ(leading_zeros(0u), 32);
  EXPECT_EQ(leading_zeros(0x00010000u), 15);
  EXPECT_EQ(shl(0x80000001u, 1), 2u);
  EXPECT_EQ(shl(1u, 32), 0u);
  EXPECT_EQ(shr(0x80000000u, 31), 1u);
  EXPECT_EQ(shr(0x80000000u, 40), 0u);
  EXPECT_EQ(bxor(0xF0u, 0xFFu), 0x0Fu);
  // mul wraps the exact product: the low 32 bits of a 64-bit product.
  std::mt19937_64 rng(9);
  for (int i = 0; i < 10000; ++i) {
    const uint32_t p = static_cast<uint32_t>(rng()), q = static_cast<uint32_t>(rng());
    ASSERT_EQ(mul(Fixed{p, w32}, Fixed{q, w32}, w32, kT, kWrap).raw, static_cast<int64_t>(p * q));
    ASSERT_EQ(add(Fixed{p, w32}, Fixed{q, w32}, w32, kT, kWrap).raw, static_cast<int64_t>(p + q));
    ASSERT_EQ(sub(Fixed{p, w32}, Fixed{q, w32}, w32, kT, kWrap).raw, static_cast<int64_t>(p - q));
  }
}

TEST(Words, MisuseThrows) {
  const Format w32 = ufix(32, 0);
  EXPECT_THROW(bxor(Fixed{1, w32}, Fixed{1, ufix(24, 0)}), std::logic_error);
  EXPECT_THROW(shl(Fixed{1, sfix(32, 0)}, 1), std::logic_error);
  EXPECT_THROW(shr(Fixed{1, ufix(32, 4)}, 1), std::logic_error);
  EXPECT_THROW(shl(Fixed{1, w32}, -1), std::invalid_argument);
  EXPECT_THROW(shl(1u, -1), std::invalid_argument);
  // uint32 arithmetic must be told what the Fixed path is told: u32.0 and wrap.
  EXPECT_THROW(add(1u, 2u, w32), std::logic_error);
  EXPECT_THROW(mul(1u, 2u, ufix(31, 0), kT, kWrap), std::logic_error);
  EXPECT_EQ(mul(3u, 5u, w32, kT, kWrap), 15u);
  EXPECT_THROW(num<uint32_t>(0.5, w32), std::invalid_argument);
  EXPECT_THROW(num<uint32_t>(-1.0, w32), std::invalid_argument);
  EXPECT_THROW(num<uint32_t>(4294967296.0, w32), std::invalid_argument);
}

// ---- the double policy ------------------------------------------------------------------------

TEST(DoublePolicy, NoRoundingNoSaturationButWrapping) {
  const Format turns = ufix(18, 18), yaw = sfix(18, 18);
  EXPECT_EQ(add(0.3, 0.1, sfix(4, 0)), 0.3 + 0.1);            // no rounding
  EXPECT_EQ(mul(100.0, 100.0, sfix(8, 0)), 10000.0);          // no saturation
  EXPECT_EQ(resize(1.25, turns, kT, kWrap), 0.25);            // integer bits dropped
  EXPECT_EQ(resize(-0.25, turns, kT, kWrap), 0.75);
  EXPECT_EQ(add(0.375, 0.25, yaw, kT, kWrap), -0.375);        // [-1/2, 1/2)
  EXPECT_EQ(sub(-0.375, 0.25, yaw, kT, kWrap), 0.375);
  EXPECT_EQ(resize(0.5, yaw, kT, kWrap), -0.5);
  EXPECT_EQ(resize(-0.5, yaw, kT, kWrap), -0.5);
  EXPECT_EQ(neg(-0.5, yaw, kWrap), -0.5);
  EXPECT_EQ(resize(1.25, turns, kT, kSat), 1.25);             // kSat: the format is ignored
  EXPECT_EQ(scale_pow2(3.0, -2), 0.75);
  // The same modular results as Fixed, for values on the grid.
  const Fixed a{static_cast<int64_t>(0.375 * 262144), yaw}, b{static_cast<int64_t>(0.25 * 262144), yaw};
  EXPECT_EQ(to_double(add(a, b, yaw, kT, kWrap)), add(0.375, 0.25, yaw, kT, kWrap));
}

}  // namespace
}  // namespace mppi::hls
