// The fixed-point kernel against the noise definition, the golden model on every recorded
// transaction, itself across lane counts, and its saturation behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <tuple>

#include "apps/csim/csim_accuracy.hpp"
#include "apps/csim/csim_controller.hpp"
#include "golden/mppi_solver.hpp"
#include "golden/noise.hpp"
#include "hls/kernel.hpp"
#include "hls/noise_datapath.hpp"
#include "hls/update_datapath.hpp"
#include "vectors/transaction_file.hpp"

using namespace mppi;

namespace {

std::vector<vectors::TransactionFile> recorded() {
  std::vector<vectors::TransactionFile> files;
  for (const auto& path : vectors::list_transaction_files(std::string(MPPI_SOURCE_DIR) + "/vectors/transactions"))
    files.push_back(vectors::load_transactions(path));
  return files;
}

// Unit-variance normal pair of the fixed-point noise datapath (sigma = 1).
std::pair<double, double> fixed_unit_pair(hls::Fixed& state, const hls::KernelParams& kp) {
  hls::Fixed s, a;
  hls::noise_pair(state, kp, s, a);
  return {hls::to_double(s), hls::to_double(a)};
}

hls::KernelParams unit_sigma_params() {
  hls::KernelParams kp = kernel_params(profile("paper"), 4);
  kp.sigma = {1.0, 1.0};
  return kp;
}

}  // namespace

TEST(KernelNoise, PrngWordsMatchTheDefinitionBitForBit) {
  for (uint32_t k : {0u, 1u, 7u, 511u, 4095u}) {
    for (uint32_t step : {0u, 1u, 19u}) {
      const uint32_t seed = 0x5EED0013u;
      hls::Fixed st = hls::trajectory_state(hls::word<hls::Fixed>(seed), hls::word<hls::Fixed>(step),
                                            hls::word<hls::Fixed>(k));
      uint32_t ref = noise::trajectory_state(seed, step, k);
      ASSERT_EQ(static_cast<uint32_t>(st.raw), ref);
      for (int i = 0; i < 64; ++i) ASSERT_EQ(static_cast<uint32_t>(hls::xorshift32(st).raw), noise::xorshift32(ref));
    }
  }
}

TEST(KernelNoise, BoxMullerAgainstTheDoubleDefinition) {
  // Same integer stream, fixed-point functions. Bound from the formats: R <= 5.8 times the
  // sin/cos error (CORDIC residual angle 2^-n, two output roundings), plus |sin| <= 1 times R's
  // error (ln and sqrt, a few LSB of R), plus the final rounding.
  const hls::KernelParams kp = unit_sigma_params();
  const double bound = 5.8 * (std::ldexp(1.0, -kp.fmt.cordic_iterations) + 2 * std::ldexp(1.0, -kp.fmt.unit.f)) +
                       4 * std::ldexp(1.0, -kp.fmt.radius.f) + 2 * std::ldexp(1.0, -kp.fmt.noise.f);
  double max_err = 0.0;
  for (uint32_t k = 0; k < 20000; ++k) {
    hls::Fixed st = hls::trajectory_state(hls::word<hls::Fixed>(1u), hls::word<hls::Fixed>(2u), hls::word<hls::Fixed>(k));
    uint32_t ref = noise::trajectory_state(1u, 2u, k);
    for (int t = 0; t < 4; ++t) {
      const auto [s, a] = fixed_unit_pair(st, kp);
      const noise::NormalPair g = noise::box_muller(noise::next_uniform_pair(ref));
      max_err = std::max({max_err, std::fabs(s - g.steer), std::fabs(a - g.accel)});
    }
  }
  std::cout << "max |fixed - double| Box-Muller sample: " << max_err << " (bound " << bound << ")\n";
  EXPECT_LT(max_err, bound);
}

TEST(KernelNoise, KolmogorovSmirnovAgainstStandardNormal) {
  // 10^6 fixed-point samples (half steer, half accel). Critical value at alpha = 0.001 is
  // 1.949 / sqrt(n) = 0.00195; moments to a few standard errors.
  const hls::KernelParams kp = unit_sigma_params();
  std::vector<double> v;
  v.reserve(1000000);
  for (uint32_t k = 0; v.size() < 1000000; ++k) {
    hls::Fixed st = hls::trajectory_state(hls::word<hls::Fixed>(77u), hls::word<hls::Fixed>(0u), hls::word<hls::Fixed>(k));
    for (int t = 0; t < 16; ++t) {
      const auto [s, a] = fixed_unit_pair(st, kp);
      v.push_back(s);
      v.push_back(a);
    }
  }
  v.resize(1000000);
  double mean = 0, var = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  for (double x : v) var += (x - mean) * (x - mean);
  var /= v.size();
  std::sort(v.begin(), v.end());
  double d = 0;
  const double n = static_cast<double>(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double cdf = 0.5 * std::erfc(-v[i] / std::sqrt(2.0));
    d = std::max({d, std::fabs(cdf - i / n), std::fabs(cdf - (i + 1) / n)});
  }
  std::cout << "KS D = " << d << ", mean " << mean << ", variance " << var << "\n";
  EXPECT_LT(d, 1.949 / std::sqrt(n));
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(var, 1.0, 0.007);
}

TEST(Kernel, IndependentOfTheLaneCount) {
  const auto files = recorded();
  const Params p = profile("paper");
  for (std::size_t fi = 0; fi < files.size(); fi += 11) {
    const Transaction& t = files[fi].transactions[5];
    const hls::KernelParams k1 = kernel_params(p, 1);
    const hls::KernelOutput ref = hls::run_kernel_fixed(k1, kernel_input(k1, t.in));
    for (int lanes : {2, 4, 8, 16}) {
      const hls::KernelParams kp = kernel_params(p, lanes);
      const hls::KernelOutput out = hls::run_kernel_fixed(kp, kernel_input(kp, t.in));
      EXPECT_EQ(out.u_next, ref.u_next) << lanes << " lanes";
      EXPECT_EQ(out.u0, ref.u0);
      EXPECT_EQ(out.j_min, ref.j_min);
      EXPECT_EQ(out.weight_sum, ref.weight_sum);
      EXPECT_EQ(out.health, ref.health);
    }
  }
}

// The observations the directed generator relies on: the tail rerun on KernelOutput::acc and S
// gives the kernel's own update, and a reference made of trajectory k's path (its C-simulation
// states) makes k the best trajectory at speed.
TEST(Kernel, SumsAndPathsItExposesAreItsOwn) {
  const auto files = recorded();
  const hls::KernelParams kp = kernel_params(profile("paper"), 4);
  const Transaction& t = files[0].transactions[3];
  hls::KernelInput in = kernel_input(kp, t.in);
  const hls::KernelOutput out = hls::run_kernel_fixed(kp, in);
  std::vector<hls::Fixed> acc, u;
  for (int64_t a : out.acc) acc.push_back({a, kp.fmt.update});
  for (int64_t v : in.u) u.push_back({v, kp.fmt.control});
  const std::vector<hls::Fixed> u_new = hls::updated_sequence(kp, acc, hls::Fixed{out.weight_sum, kp.fmt.weight_sum}, u);
  ASSERT_EQ(u_new.size(), out.u_next.size());
  EXPECT_EQ(u_new[0].raw, out.u0[0]);
  EXPECT_EQ(u_new[1].raw, out.u0[1]);
  for (std::size_t i = 0; i < u_new.size(); ++i)
    EXPECT_EQ(u_new[static_cast<std::size_t>(hls::shifted_index(static_cast<int>(i), kp.N))].raw, out.u_next[i]) << i;

  // At speed (30 m/s), where the noise spreads the trajectories metres apart; at low speed the
  // control cost term can still favour another trajectory.
  StepInput si = t.in;
  si.x0[3] = 30.0;
  in = kernel_input(kp, si);
  for (int k : {7, 300}) {
    const auto path = hls::trajectory_path_fixed(kp, in, k);
    ASSERT_EQ(path.size(), static_cast<std::size_t>(kp.N));
    for (int i = 0; i < kp.N; ++i) si.xref.row(i) << path[i][0], path[i][1], path[i][2], path[i][3];
    EXPECT_EQ(hls::run_kernel_fixed(kp, kernel_input(kp, si)).k_min, k);
  }
  EXPECT_THROW(hls::trajectory_path_fixed(kp, in, kp.K), std::invalid_argument);
}

TEST(Kernel, RejectsConfigurationsItCannotRun) {
  Params p = profile("paper");
  EXPECT_THROW(kernel_params(p, 3), std::invalid_argument);  // 512 % 3 != 0
  p.iterations = 2;
  EXPECT_THROW(kernel_params(p, 4), std::invalid_argument);
  p = profile("paper");
  p.smoothing = Smoothing::kSavitzkyGolay;
  EXPECT_THROW(kernel_params(p, 4), std::invalid_argument);
  const hls::KernelParams kp = kernel_params(profile("ci"), 4);
  EXPECT_THROW(hls::quantise_input(kp, {0, 0, NAN, 0}, std::vector<double>(16), std::vector<double>(32), 1, 0),
               std::invalid_argument);
  EXPECT_THROW(hls::quantise_input(kp, {0, 0, 0, 0}, std::vector<double>(15), std::vector<double>(32), 1, 0),
               std::invalid_argument);
}

namespace {

// Every recorded transaction through the kernel at `knobs`, against golden within the tolerance
// those formats give (kernel_tolerance, hls/README.md): a bound from the formats, not a fit.
void expect_within_tolerance(const hls::FormatKnobs& knobs, const char* what) {
  const Params p = profile("paper");
  const hls::KernelFormats fmt = hls::make_formats(knobs);
  const Tolerance tol = kernel_tolerance(kernel_params(p, 4, fmt));
  const CsimAccuracy fixed = measure_accuracy(recorded(), p, fmt, CsimController::Arithmetic::kFixed);
  EXPECT_EQ(fixed.transactions, 1100);
  std::cout << what << ": max |du| steer " << fixed.max_du[0] << " accel " << fixed.max_du[1] << " (tolerance "
            << tol.du[0] << ", " << tol.du[1] << "), mean " << fixed.mean_du[0] << " " << fixed.mean_du[1]
            << ", max |dJmin| " << fixed.max_dj << " (at most " << fixed.max_dj_ratio
            << " of its tolerance)\nsaturation events:";
  for (int k = 0; k < static_cast<int>(hls::SignalClass::kCount); ++k)
    std::cout << " " << hls::to_string(static_cast<hls::SignalClass>(k)) << "=" << fixed.saturation.count[k];
  std::cout << "\n";
  EXPECT_LE(fixed.max_du[0], tol.du[0]);
  EXPECT_LE(fixed.max_du[1], tol.du[1]);
  EXPECT_LE(fixed.max_dj_ratio, 1.0);
  EXPECT_EQ(fixed.saturation.count[static_cast<int>(hls::SignalClass::kCost)], 0u);  // never saturates
}

}  // namespace

TEST(Kernel, AlgorithmMatchesGoldenAtTheReferencePrecision) {
  expect_within_tolerance(hls::kReferenceKnobs, "reference precision");
}

TEST(Kernel, DefaultFormatsWithinTheirToleranceOfGolden) { expect_within_tolerance({}, "default formats"); }

TEST(Kernel, ToleranceCatchesABrokenFormat) {
  // The tight tolerance must be able to fail: 6 fraction bits of control are far off.
  hls::FormatKnobs coarse = hls::kReferenceKnobs;
  coarse.control_f = 6;
  const Params p = profile("paper");
  const auto files = recorded();
  const std::vector<vectors::TransactionFile> one(files.begin(), files.begin() + 1);
  const CsimAccuracy acc = measure_accuracy(one, p, hls::make_formats(coarse), CsimController::Arithmetic::kFixed);
  const Tolerance tol = kernel_tolerance(kernel_params(p, 4, hls::make_formats(hls::kReferenceKnobs)));
  EXPECT_GT(std::max(acc.max_du[0] / tol.du[0], acc.max_du[1] / tol.du[1]), 1.0);
}

TEST(Kernel, RejectsAKTooLargeForExactSums) {
  Params p = profile("large");
  EXPECT_NO_THROW(kernel_params(p, 4));  // K = 2048: 2048 * 8.2 < 2^15
  p.K = 8192;
  EXPECT_THROW(kernel_params(p, 4), std::invalid_argument);
}

// The tail word by word (hls::updated_word over zero-padded taps, one 1/count format) against the
// moving average written out directly: du_t = acc_t / S, the window [lo, hi] of steps inside the
// sequence summed in order, times the constant 1/count of 20 significant bits, + u_t, clamped.
// Every acc and u over the whole of its format (extremes included, so sums and adds saturate),
// S over [1, K], both smoothing kinds and windows wider than the sequence.
TEST(Kernel, TailWordByWordIsTheMovingAverage) {
  std::mt19937_64 rng(20261221);
  for (const auto& [N, W, smooth] : std::vector<std::tuple<int, int, bool>>{{16, 10, true}, {8, 10, true}, {3, 10, true}, {16, 3, true}, {16, 10, false}}) {
    hls::KernelParams kp = kernel_params(profile("paper"), 4);
    kp.N = N;
    kp.smoothing_window = W;
    kp.smoothing = smooth ? hls::KernelSmoothing::kMovingAverage : hls::KernelSmoothing::kNone;
    const hls::KernelFormats& f = kp.fmt;
    const auto any = [&](hls::Format fmt) {
      const int64_t r = std::uniform_int_distribution<int64_t>(fmt.min_raw(), fmt.max_raw())(rng);
      const int pick = static_cast<int>(rng() % 8);
      return hls::Fixed{pick == 0 ? fmt.min_raw() : pick == 1 ? fmt.max_raw() : pick < 5 ? r >> (rng() % fmt.w) : r, fmt};
    };
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<hls::Fixed> acc, u;
      for (int i = 0; i < 2 * N; ++i) acc.push_back(any(f.update));
      for (int i = 0; i < 2 * N; ++i) u.push_back(any(f.control));
      const hls::Fixed S = hls::from_double(1.0 + std::uniform_real_distribution<double>(0.0, kp.K - 1.0)(rng), f.weight_sum);
      const std::vector<hls::Fixed> got = hls::updated_sequence(kp, acc, S, u);
      const hls::Fixed r = hls::divide(hls::from_double(1.0, f.weight_sum), S, hls::reciprocal_format(f), f.weight_sum);
      for (int s = 0; s < 2 * N; ++s) {
        const int t = s / 2, c = s % 2;
        const int lo = smooth ? std::max(0, t - W / 2) : t, hi = smooth ? std::min(N - 1, t + W - 1 - W / 2) : t;
        hls::Fixed sum = hls::mul(acc[static_cast<std::size_t>(2 * lo + c)], r, f.update);
        for (int j = lo + 1; j <= hi; ++j) sum = hls::add(sum, hls::mul(acc[static_cast<std::size_t>(2 * j + c)], r, f.update), f.update);
        const double inv = 1.0 / (hi - lo + 1);
        const hls::Fixed du = smooth ? hls::mul(sum, hls::from_double(inv, hls::constant_format(inv, 20)), f.update) : sum;
        const double limit = c == 0 ? kp.steer_max : kp.accel_max;
        const hls::Fixed want = hls::clamp(hls::add(u[static_cast<std::size_t>(s)], du, f.control),
                                           hls::from_double(-limit, f.control), hls::from_double(limit, f.control));
        ASSERT_EQ(got[static_cast<std::size_t>(s)].raw, want.raw) << "N " << N << " W " << W << " word " << s << " trial " << trial;
      }
    }
  }
}
