// The elementary functions of hls/math_functions.hpp over their whole input ranges, for the
// fixed-point policy and the double policy, against libm (long double) and, where the result is
// a correctly rounded quantity (sqrt, divide), against an exact integer reference bit for bit.
// Each measured maximum error is asserted against the bound of hls/FIXED.md (computed by the
// *_error_bound functions from the iteration count and the widths) and printed.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "hls/fixed.hpp"
#include "hls/math_functions.hpp"
#include "hls/number_ops.hpp"

namespace mppi::hls {
namespace {

using i128 = __int128;
using u128 = unsigned __int128;

struct MaxError {
  double err = 0.0;
  double where = 0.0;
  void add(double e, double x) {
    if (e > err) {
      err = e;
      where = x;
    }
  }
};

void report(const std::string& what, const MaxError& m, double bound) {
  char line[256];
  std::snprintf(line, sizeof line, "%-44s max |err| = %.3e (at %.9g), bound %.3e, ratio %.2f", what.c_str(), m.err,
                m.where, bound, m.err / bound);
  std::cout << "[measured] " << line << "\n";
  std::snprintf(line, sizeof line, "%.3e", m.err);
  std::string key = "max_err_" + what;  // an XML attribute name in the JUnit report
  for (char& ch : key) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  ::testing::Test::RecordProperty(key, line);
  EXPECT_LE(m.err, bound) << what;
}

// Every saturation during a sweep of in-range inputs would be a spurious event: the functions
// compute discarded candidates with kWrap precisely so that none is counted.
class NoSaturation {
 public:
  NoSaturation() { set_saturation_counters(&sc_); }
  ~NoSaturation() { set_saturation_counters(nullptr); }
  NoSaturation(const NoSaturation&) = delete;
  NoSaturation& operator=(const NoSaturation&) = delete;
  void expect_none(const std::string& what) const {
    for (int c = 0; c < static_cast<int>(SignalClass::kCount); ++c) {
      EXPECT_EQ(sc_.count[c], 0u) << what << ": " << to_string(static_cast<SignalClass>(c));
    }
  }

 private:
  SaturationCounters sc_;
};

std::string cfg(const char* fn, const char* policy, int f, int n) {
  return std::string(fn) + " " + policy + " out.f=" + std::to_string(f) + (n > 0 ? " n=" + std::to_string(n) : "");
}

constexpr long double kPiL = 3.141592653589793238462643383279502884L;

// ---- cordic_sincos ----------------------------------------------------------------------------

// m / 2^24 turns, the noise angle's grid: a stride sweep, every octant boundary +-64, the top.
std::vector<int64_t> angle_grid() {
  std::vector<int64_t> m;
  for (int64_t i = 0; i < (int64_t{1} << 24); i += 61) m.push_back(i);
  for (int k = 0; k <= 8; ++k) {
    for (int d = -64; d <= 64; ++d) {
      const int64_t v = k * (int64_t{1} << 21) + d;
      if (v >= 0 && v < (int64_t{1} << 24)) m.push_back(v);
    }
  }
  m.push_back((int64_t{1} << 24) - 1);
  return m;
}

double sin_turns(long double t) { return static_cast<double>(std::sin(2 * kPiL * (t - std::floor(t)))); }
double cos_turns(long double t) { return static_cast<double>(std::cos(2 * kPiL * (t - std::floor(t)))); }

void check_cordic(int f, int n) {
  const Format out = sfix(f + 2, f);
  const std::vector<int64_t> grid = angle_grid();
  std::mt19937_64 rng(static_cast<uint64_t>(f * 100 + n));
  {
    MaxError m;
    NoSaturation ns;
    for (const int64_t g : grid) {
      Fixed s, c;
      cordic_sincos(Fixed{g, ufix(24, 24)}, n, out, s, c);
      const long double t = std::ldexp(static_cast<long double>(g), -24);
      m.add(std::fabs(to_double(s) - sin_turns(t)), static_cast<double>(t));
      m.add(std::fabs(to_double(c) - cos_turns(t)), static_cast<double>(t));
    }
    // Any angle: signed turns with integer bits (wrapped), and more fraction bits than the grid.
    for (int i = 0; i < 20000; ++i) {
      const Fixed t{static_cast<int64_t>(rng() % (uint64_t{8} << 34)) - (int64_t{4} << 34), sfix(40, 34)};
      Fixed s, c;
      cordic_sincos(t, n, out, s, c);
      m.add(std::fabs(to_double(s) - sin_turns(to_double(t))), to_double(t));
      m.add(std::fabs(to_double(c) - cos_turns(to_double(t))), to_double(t));
    }
    ns.expect_none("cordic_sincos");
    report(cfg("cordic_sincos", "Fixed", f, n), m, cordic_sincos_error_bound(n, out, true));
  }
  {
    MaxError m;
    for (const int64_t g : grid) {
      double s, c;
      const double t = std::ldexp(static_cast<double>(g), -24);
      cordic_sincos(t, n, out, s, c);
      m.add(std::fabs(s - sin_turns(t)), t);
      m.add(std::fabs(c - cos_turns(t)), t);
    }
    std::uniform_real_distribution<double> any(-4.0, 4.0);
    for (int i = 0; i < 20000; ++i) {
      const double t = any(rng);
      double s, c;
      cordic_sincos(t, n, out, s, c);
      m.add(std::fabs(s - sin_turns(t)), t);
      m.add(std::fabs(c - cos_turns(t)), t);
    }
    report(cfg("cordic_sincos", "double", f, n), m, cordic_sincos_error_bound(n, out, false));
  }
}

TEST(CordicSincos, Out16Iterations16) { check_cordic(16, 16); }
TEST(CordicSincos, Out24Iterations24) { check_cordic(24, 24); }

TEST(CordicSincos, WrapsModuloOneTurnBitExactly) {
  const Format out = sfix(19, 17);
  std::mt19937_64 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const int64_t m = static_cast<int64_t>(rng() % (uint64_t{1} << 18));
    Fixed s0, c0;
    cordic_sincos(Fixed{m, ufix(18, 18)}, 18, out, s0, c0);
    for (int j = -3; j <= 3; ++j) {
      Fixed s, c;
      cordic_sincos(Fixed{m + j * (int64_t{1} << 18), sfix(24, 18)}, 18, out, s, c);
      ASSERT_EQ(s.raw, s0.raw);
      ASSERT_EQ(c.raw, c0.raw);
    }
  }
  // Quadrant boundaries exactly: sin, cos in {-1, 0, 1}.
  const int64_t q = int64_t{1} << 22;
  const double expect_s[] = {0, 1, 0, -1}, expect_c[] = {1, 0, -1, 0};
  for (int k = 0; k < 4; ++k) {
    Fixed s, c;
    cordic_sincos(Fixed{k * q, ufix(24, 24)}, 24, sfix(26, 24), s, c);
    EXPECT_NEAR(to_double(s), expect_s[k], cordic_sincos_error_bound(24, sfix(26, 24), true)) << k;
    EXPECT_NEAR(to_double(c), expect_c[k], cordic_sincos_error_bound(24, sfix(26, 24), true)) << k;
  }
  const auto zero_iterations = [&] {
    Fixed s, c;
    cordic_sincos(Fixed{0, ufix(24, 24)}, 0, out, s, c);
  };
  EXPECT_THROW(zero_iterations(), std::invalid_argument);
}

// ---- neg2_ln ----------------------------------------------------------------------------------

// m in [1, 2^24] for U1 = m / 2^24: every m up to 2^14 (where the shifts do the most), random m,
// powers of two and their neighbours, and m = 2^24 (U1 = 1).
std::vector<int64_t> uniform_grid(std::mt19937_64& rng) {
  std::vector<int64_t> m;
  for (int64_t i = 1; i <= 16384; ++i) m.push_back(i);
  for (int i = 0; i < 150000; ++i) m.push_back(1 + static_cast<int64_t>(rng() % (uint64_t{1} << 24)));
  for (int k = 0; k <= 24; ++k) {
    for (int d = -2; d <= 2; ++d) {
      const int64_t v = (int64_t{1} << k) + d;
      if (v >= 1 && v <= (int64_t{1} << 24)) m.push_back(v);
    }
  }
  return m;
}

double neg2_ln_ref(long double u) { return static_cast<double>(-2.0L * std::log(u)); }

void check_neg2_ln(int f, int n) {
  const Format out = ufix(f + 6, f);
  std::mt19937_64 rng(static_cast<uint64_t>(f * 100 + n));
  const std::vector<int64_t> grid = uniform_grid(rng);
  {
    MaxError m;
    NoSaturation ns;
    for (const int64_t g : grid) {
      const long double u = std::ldexp(static_cast<long double>(g), -24);
      m.add(std::fabs(to_double(neg2_ln(Fixed{g, ufix(25, 24)}, n, out)) - neg2_ln_ref(u)), static_cast<double>(u));
    }
    // The whole domain [2^-31, 1], log-uniform, in a finer format.
    for (int i = 0; i < 20000; ++i) {
      const int64_t raw = static_cast<int64_t>(std::ldexp(1.0, 7 + static_cast<int>(rng() % 31))) +
                          static_cast<int64_t>(rng() % 128);
      const Fixed u{std::min<int64_t>(raw, int64_t{1} << 38), ufix(40, 38)};
      m.add(std::fabs(to_double(neg2_ln(u, n, out)) - neg2_ln_ref(std::ldexp(static_cast<long double>(u.raw), -38))),
            to_double(u));
    }
    ns.expect_none("neg2_ln");
    report(cfg("neg2_ln", "Fixed", f, n), m, neg2_ln_error_bound(n, out, true));
  }
  {
    MaxError m;
    for (const int64_t g : grid) {
      const double u = std::ldexp(static_cast<double>(g), -24);
      m.add(std::fabs(neg2_ln(u, n, out) - neg2_ln_ref(u)), u);
    }
    std::uniform_real_distribution<double> e(-31.0, 0.0);
    for (int i = 0; i < 20000; ++i) {
      const double u = std::exp2(e(rng));
      m.add(std::fabs(neg2_ln(u, n, out) - neg2_ln_ref(u)), u);
    }
    report(cfg("neg2_ln", "double", f, n), m, neg2_ln_error_bound(n, out, false));
  }
}

TEST(Neg2Ln, Out16Iterations10) { check_neg2_ln(16, 10); }
TEST(Neg2Ln, Out24Iterations13) { check_neg2_ln(24, 13); }

TEST(Neg2Ln, EdgesAndDomainClamp) {
  const Format out = ufix(30, 24);
  EXPECT_EQ(neg2_ln(Fixed{1 << 24, ufix(25, 24)}, 13, out).raw, 0);  // -2 ln 1 = 0 exactly
  EXPECT_EQ(neg2_ln(1.0, 13, out), 0.0);
  const double at_min = to_double(neg2_ln(Fixed{1, ufix(25, 24)}, 13, out));
  EXPECT_NEAR(at_min, 48 * std::log(2.0), neg2_ln_error_bound(13, out, true));  // u = 2^-24: 33.27
  // Below the domain the input is clamped to 2^-31, above it to 1, without saturation events.
  NoSaturation ns;
  const Fixed floor_value = neg2_ln(Fixed{1, ufix(40, 31)}, 13, out);
  EXPECT_EQ(neg2_ln(Fixed{0, ufix(25, 24)}, 13, out).raw, floor_value.raw);
  EXPECT_EQ(neg2_ln(Fixed{-5, sfix(25, 24)}, 13, out).raw, floor_value.raw);
  EXPECT_EQ(neg2_ln(Fixed{3 << 23, ufix(26, 24)}, 13, out).raw, 0);
  EXPECT_EQ(neg2_ln(0.0, 13, out), neg2_ln(0x1p-31, 13, out));
  ns.expect_none("neg2_ln clamp");
}

// ---- sqrt_digit -------------------------------------------------------------------------------

uint64_t isqrt(u128 n) {
  auto r = static_cast<uint64_t>(std::sqrt(static_cast<long double>(n)));
  while (static_cast<u128>(r) * r > n) --r;
  while (static_cast<u128>(r + 1) * (r + 1) <= n) ++r;
  return r;
}

// The exact result: floor(sqrt(x) 2^P) rounded half up to f bits, from the raw integer.
int64_t sqrt_reference(int64_t raw, int fx, int f, Format out) {
  const int P = f + 1;
  const u128 n = 2 * P >= fx ? static_cast<u128>(raw) << (2 * P - fx) : static_cast<u128>(raw) >> (fx - 2 * P);
  const int64_t q = static_cast<int64_t>((isqrt(n) + 1) >> 1);
  return std::min(q, out.max_raw());
}

void check_sqrt(int f) {
  const Format out = ufix(f + 3, f);  // roots in [0, 8): x in [0, 64]
  std::mt19937_64 rng(static_cast<uint64_t>(f));
  {
    MaxError m;
    NoSaturation ns;
    auto one = [&](Fixed x) {
      const Fixed r = sqrt_digit(x, out);
      ASSERT_EQ(r.raw, sqrt_reference(x.raw, x.fmt.f, f, out)) << to_double(x);
      m.add(std::fabs(to_double(r) - static_cast<double>(std::sqrt(std::ldexp(static_cast<long double>(x.raw), -x.fmt.f)))),
            to_double(x));
    };
    for (int64_t raw = 0; raw <= 20000; ++raw) one(Fixed{raw, ufix(30, 24)});
    // Up to x = 63 (the last half LSB below 8 rounds to 8, which saturates: EdgesAndDomainClamp).
    for (int i = 0; i < 200000; ++i) one(Fixed{static_cast<int64_t>(rng() % (uint64_t{63} << 24)), ufix(30, 24)});
    // More fraction bits than the recurrence keeps (the floor does not change).
    for (int i = 0; i < 50000; ++i) one(Fixed{static_cast<int64_t>(rng() % (uint64_t{63} << 56)), ufix(63, 56)});
    ns.expect_none("sqrt_digit");
    report(cfg("sqrt_digit", "Fixed", f, 0), m, sqrt_digit_error_bound(out, true));
  }
  {
    MaxError m;
    std::uniform_real_distribution<double> x(0.0, 63.0);
    for (int i = 0; i < 200000; ++i) {
      const double v = i < 1000 ? i * 1e-6 : x(rng);
      m.add(std::fabs(sqrt_digit(v, out) - std::sqrt(v)), v);
    }
    report(cfg("sqrt_digit", "double", f, 0), m, sqrt_digit_error_bound(out, false));
  }
}

TEST(SqrtDigit, Out16) { check_sqrt(16); }
TEST(SqrtDigit, Out24) { check_sqrt(24); }

TEST(SqrtDigit, EdgesAndDomainClamp) {
  const Format out = ufix(20, 17);  // the kernel's radius format: roots in [0, 8)
  EXPECT_EQ(sqrt_digit(Fixed{0, ufix(30, 24)}, out).raw, 0);
  EXPECT_EQ(sqrt_digit(Fixed{4 << 24, ufix(30, 24)}, out).raw, 2 << 17);
  EXPECT_EQ(sqrt_digit(0.0, out), 0.0);
  EXPECT_EQ(sqrt_digit(2.25, out), 1.5);
  {
    NoSaturation ns;
    EXPECT_EQ(sqrt_digit(Fixed{-5, sfix(30, 24)}, out).raw, 0);  // negative: clamped to 0
    EXPECT_EQ(sqrt_digit(-1.0, out), 0.0);
    ns.expect_none("sqrt_digit negative");
  }
  // At and beyond 2^(2I) = 64 the root saturates at the top of `out`, a counted event.
  SaturationCounters sc;
  set_saturation_counters(&sc);
  EXPECT_EQ(sqrt_digit(Fixed{100 << 16, ufix(40, 16)}, out).raw, out.max_raw());
  EXPECT_EQ(sqrt_digit(Fixed{64 << 16, ufix(40, 16)}, out).raw, out.max_raw());
  set_saturation_counters(nullptr);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kInternal)], 2u);
  EXPECT_THROW(sqrt_digit(Fixed{0, ufix(30, 24)}, ufix(40, 30)), std::invalid_argument);  // remainder > 63 bits
}

// ---- exp_neg ----------------------------------------------------------------------------------

void check_exp(int f, int n) {
  const Format out = ufix(f + 1, f);  // (0, 1]
  const ExpFormats fm = exp_neg_formats(n, out);
  const double lsb = std::ldexp(1.0, -f);
  std::mt19937_64 rng(static_cast<uint64_t>(f * 100 + n));
  {
    MaxError m, beyond;
    NoSaturation ns;
    auto one = [&](Fixed z) {
      const long double zv = std::ldexp(static_cast<long double>(z.raw), -z.fmt.f);
      const double e = std::fabs(to_double(exp_neg(z, n, out)) - static_cast<double>(std::exp(-zv)));
      (zv <= fm.z_max ? m : beyond).add(e, static_cast<double>(zv));
    };
    for (int64_t raw = 0; raw <= 20000; ++raw) one(Fixed{raw, ufix(32, 24)});
    for (int i = 0; i < 200000; ++i) one(Fixed{static_cast<int64_t>(rng() % (uint64_t{30} << 24)), ufix(32, 24)});
    const int64_t zq = static_cast<int64_t>(fm.z_max * 16777216.0);
    for (int64_t d = -300; d <= 300; ++d) one(Fixed{zq + d, ufix(32, 24)});
    one(Fixed{int64_t{1000000} << 8, sfix(48, 8)});  // z = 10^6
    ns.expect_none("exp_neg");
    report(cfg("exp_neg", "Fixed", f, n), m, exp_neg_error_bound(n, out, true));
    report(cfg("exp_neg", "Fixed (z > z_max)", f, n), beyond, lsb);
  }
  {
    MaxError m, beyond;
    std::uniform_real_distribution<double> z(0.0, 30.0);
    for (int i = 0; i < 200000; ++i) {
      const double v = i < 2000 ? i * 1e-5 : z(rng);
      const double e = std::fabs(exp_neg(v, n, out) - std::exp(-v));
      (v <= fm.z_max ? m : beyond).add(e, v);
    }
    report(cfg("exp_neg", "double", f, n), m, exp_neg_error_bound(n, out, false));
    report(cfg("exp_neg", "double (z > z_max)", f, n), beyond, lsb);
  }
}

TEST(ExpNeg, Out16Iterations17) { check_exp(16, 17); }
TEST(ExpNeg, Out24Iterations25) { check_exp(24, 25); }

TEST(ExpNeg, EdgesAndDomainClamp) {
  const Format out = ufix(25, 24);
  NoSaturation ns;
  EXPECT_EQ(exp_neg(Fixed{0, ufix(32, 24)}, 25, out).raw, 1 << 24);  // exp(0) = 1 exactly
  EXPECT_EQ(exp_neg(Fixed{-7, sfix(32, 24)}, 25, out).raw, 1 << 24);  // negative z: clamped to 0
  // The double policy does not round: its 1 is short by the residual factor (1 + 2^-n at most).
  EXPECT_NEAR(exp_neg(0.0, 25, out), 1.0, exp_neg_error_bound(25, out, false));
  EXPECT_EQ(exp_neg(Fixed{int64_t{1} << 40, sfix(63, 10)}, 25, out).raw, 1);  // held at one LSB
  EXPECT_EQ(exp_neg(1e300, 25, out), std::ldexp(1.0, -24));
  EXPECT_NEAR(to_double(exp_neg(Fixed{int64_t{11629080}, ufix(32, 24)}, 25, out)), 0.5,
              exp_neg_error_bound(25, out, true));  // z = 0.693147 ~ ln 2
  ns.expect_none("exp_neg edges");
}

// ---- divide -----------------------------------------------------------------------------------

// The exact result for operands in one format: |a| 2^(f+1) / b floored, rounded half up (ties
// away from zero once the sign is applied), saturated to `out`.
int64_t divide_reference(int64_t a, int64_t b, int f, Format out) {
  const i128 mag = a < 0 ? -static_cast<i128>(a) : a;
  i128 q;
  if (b <= 0) {
    q = static_cast<i128>(1) << 100;  // saturates
  } else {
    q = ((mag << (f + 1)) / b + 1) >> 1;
  }
  const i128 v = a < 0 ? -q : q;
  return static_cast<int64_t>(v < out.min_raw() ? out.min_raw() : (v > out.max_raw() ? out.max_raw() : v));
}

void check_divide(int f) {
  const Format out = sfix(f + 4, f);  // |q| < 8
  const Format D = sfix(32, 24);
  std::mt19937_64 rng(static_cast<uint64_t>(f));
  auto random_b = [&] {  // log-uniform magnitudes, so quotients of every size occur
    return static_cast<int64_t>(std::ldexp(1.0, static_cast<int>(rng() % 31))) + static_cast<int64_t>(rng() % 1024);
  };
  {
    MaxError m;
    for (int i = 0; i < 200000; ++i) {
      const Fixed a{static_cast<int64_t>(rng() % (uint64_t{1} << 32)) - (int64_t{1} << 31), D};
      const Fixed b{std::min<int64_t>(random_b(), D.max_raw()), D};
      const Fixed q = divide(a, b, out, D);
      ASSERT_EQ(q.raw, divide_reference(a.raw, b.raw, f, out)) << a.raw << " / " << b.raw;
      const double exact = static_cast<double>(static_cast<long double>(a.raw) / b.raw);
      if (std::fabs(exact) < 8 - std::ldexp(1.0, -f)) m.add(std::fabs(to_double(q) - exact), exact);
    }
    // The default operand format, with the rollout's operands (sin / cos of the steering angle).
    for (int i = 0; i < 50000; ++i) {
      const Fixed a{static_cast<int64_t>(rng() % (uint64_t{1} << 18)) - (int64_t{1} << 17), sfix(20, 17)};
      const Fixed b{static_cast<int64_t>((1 << 16) + rng() % (1 << 16)), sfix(20, 17)};
      const double exact = to_double(a) / to_double(b);
      m.add(std::fabs(to_double(divide(a, b, out)) - exact), exact);
    }
    report(cfg("divide", "Fixed", f, 0), m, divide_error_bound(out, true));
  }
  {
    MaxError m;
    std::uniform_real_distribution<double> ua(-100.0, 100.0), ue(-8.0, 7.0);
    for (int i = 0; i < 200000; ++i) {
      const double a = ua(rng), b = std::exp2(ue(rng));
      const double exact = a / b;
      if (std::fabs(exact) >= 8 - std::ldexp(1.0, -f)) continue;
      m.add(std::fabs(divide(a, b, out) - exact), exact);
    }
    report(cfg("divide", "double", f, 0), m, divide_error_bound(out, false));
  }
}

TEST(Divide, Out16) { check_divide(16); }
TEST(Divide, Out24) { check_divide(24); }

TEST(Divide, SignsOverflowAndDivisionByZero) {
  const Format out = sfix(20, 16), D = sfix(32, 24);
  const auto fx = [&](double v) { return from_double(v, D); };
  EXPECT_EQ(to_double(divide(fx(1.0), fx(4.0), out, D)), 0.25);
  EXPECT_EQ(to_double(divide(fx(-1.0), fx(4.0), out, D)), -0.25);
  EXPECT_EQ(divide(fx(0.0), fx(3.0), out, D).raw, 0);
  // Ties: 3 / 2^17 / 1 is 1.5 output LSBs; the magnitude rounds up, for both signs.
  EXPECT_EQ(divide(Fixed{3 << 7, D}, fx(1.0), out, D).raw, 2);
  EXPECT_EQ(divide(Fixed{-(3 << 7), D}, fx(1.0), out, D).raw, -2);
  SaturationCounters sc;
  set_saturation_counters(&sc);
  EXPECT_EQ(divide(fx(9.0), fx(1.0), out, D).raw, out.max_raw());  // 9 > 8 - 2^-16
  EXPECT_EQ(divide(fx(-9.0), fx(1.0), out, D).raw, out.min_raw());
  EXPECT_EQ(divide(fx(-8.0), fx(1.0), out, D).raw, out.min_raw());  // -8 is representable
  EXPECT_EQ(divide(fx(1.0), fx(0.0), out, D).raw, out.max_raw());   // b = 0: largest magnitude
  EXPECT_EQ(divide(fx(-1.0), fx(-2.0), out, D).raw, out.min_raw());  // b < 0 is taken as 0
  set_saturation_counters(nullptr);
  EXPECT_EQ(sc.count[static_cast<int>(SignalClass::kInternal)], 4u);  // -8 exactly did not saturate
  // Unsigned operands and output (the reciprocal of a weight sum).
  const Format S = ufix(40, 24), R = ufix(26, 25);
  EXPECT_EQ(divide(from_double(1.0, S), from_double(512.0, S), R, S).raw, 1 << 16);
  EXPECT_EQ(divide(from_double(1.0, S), from_double(1.0, S), R, S).raw, 1 << 25);
  EXPECT_EQ(divide(1.0, 4.0, out), 0.25);
  EXPECT_EQ(divide(-3.0, 2.0, out), -1.5);
}

}  // namespace
}  // namespace mppi::hls
