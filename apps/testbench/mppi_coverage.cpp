#include "apps/testbench/mppi_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "apps/testbench/noise_corners.hpp"
#include "hls/number_ops.hpp"

namespace mppi::tb {

namespace {

// The saturation classes a datapath can hit (kInternal: the ops' own intermediate formats).
constexpr hls::SignalClass kSatClasses[] = {hls::SignalClass::kState, hls::SignalClass::kControl,
                                            hls::SignalClass::kNoise, hls::SignalClass::kCost,
                                            hls::SignalClass::kWeight, hls::SignalClass::kInternal};

// Whether a class can saturate in the kernel's formats: noise cannot (|w| <= 5.768 sigma < 8.2, in a
// +-16 format), nor weights (in (0, 1]) or the ops' internal formats.
bool saturates(hls::SignalClass s) {
  return s != hls::SignalClass::kNoise && s != hls::SignalClass::kWeight && s != hls::SignalClass::kInternal;
}

std::vector<uvm::Bin> limit_bins() {
  return {uvm::Bin::value("at_min", -1), uvm::Bin::value("interior", 0), uvm::Bin::value("at_max", 1)};
}
int limit_side(int64_t raw, int64_t max_raw) { return raw >= max_raw ? 1 : raw <= -max_raw ? -1 : 0; }

}  // namespace

MppiCoverage::MppiCoverage(const hls::KernelParams& kp, int G) : kp_(kp), G_(G) {
  // The clamp's own limits (update_datapath.hpp: num<T>(limit, control)).
  steer_max_raw_ = hls::num<hls::Fixed>(kp.steer_max, kp.fmt.control).raw;
  accel_max_raw_ = hls::num<hls::Fixed>(kp.accel_max, kp.fmt.control).raw;
  const int64_t K = kp.K, n2 = 2 * kp.N;
  auto& c = collector_;
  c.coverpoint("u0_steer", limit_bins());
  c.coverpoint("u0_accel", limit_bins());
  // How many of the 2N entries of the updated sequence sit at a limit.
  c.coverpoint("u_out_at_limit", {uvm::Bin::value("none", 0), uvm::Bin::range("some", 1, n2 - 1),
                                  uvm::Bin::value("all", n2)});
  // Trajectories whose weight exponent reached the clamp, as a share of K.
  c.coverpoint("exp_clamp_hits", {uvm::Bin::value("none", 0), uvm::Bin::range("under_10pct", 1, K / 10),
                                  uvm::Bin::range("10_to_50pct", K / 10 + 1, K / 2),
                                  uvm::Bin::range("over_50pct", K / 2 + 1, K)});
  // A class that can saturate needs both bins hit (no goal here is met by "none" alone). In one
  // that cannot (noise, weight, internal) a saturation is an illegal bin: the kernel's formats
  // were chosen so that it never happens, and the RTL's saturations there are equivalent to
  // truncations only while it does not (mutation/equivalent.tsv), so each transaction's hit is
  // an error (AccelEnvironment::record).
  constexpr auto kMax = std::numeric_limits<int64_t>::max();
  for (hls::SignalClass s : kSatClasses) {
    const std::string name = std::string("saturation_") + hls::to_string(s);
    if (saturates(s))
      c.coverpoint(name, {uvm::Bin::value("none", 0), uvm::Bin::at_least("some", 1)});
    else
      c.coverpoint(name, {uvm::Bin::illegal_range("some", 1, kMax)});
  }
  // Weight concentration: the normaliser sum_k exp(-(J_k - Jmin)/lambda), in [1, K], is the
  // number of trajectories that effectively carry the update.
  // Bounds kept increasing for any K (at K = 64: few [2], some [3, 8], many [9, 32], flat [33, 64]).
  const int64_t few = std::max<int64_t>(2, K / 64), some = std::max(few + 1, K / 8), many = std::max(some + 1, K / 2);
  c.coverpoint("weight_concentration", {uvm::Bin::value("one", 1), uvm::Bin::range("few", 2, few),
                                        uvm::Bin::range("some", few + 1, some), uvm::Bin::range("many", some + 1, many),
                                        uvm::Bin::range("flat", many + 1, std::max(K, many + 1))});
  c.coverpoint("best_lane", uvm::uniform_bins("lane", 0, kp.P - 1, static_cast<unsigned>(kp.P)));
  // Noise corners (noise_corners.hpp): the lane and the slot of the first trajectory at each.
  const std::vector<uvm::Bin> slot_bins = {uvm::Bin::value("first", 0), uvm::Bin::range("interior", 1, std::max(1, G - 2)),
                                           uvm::Bin::value("last", std::max(1, G - 1))};
  for (const char* corner : {"zero_state", "u1_one", "radius_max", "quadrant", "u1_power", "octant", "ln_boundary"}) {
    c.coverpoint(std::string("noise_") + corner + "_lane", uvm::uniform_bins("lane", 0, kp.P - 1, static_cast<unsigned>(kp.P)));
    if (G > 2) c.coverpoint(std::string("noise_") + corner + "_slot", slot_bins);
  }
  c.coverpoint("noise_quadrant_boundary",
               {uvm::Bin::value("on_0", 0), uvm::Bin::value("on_1q", 1), uvm::Bin::value("on_2q", 2),
                uvm::Bin::value("on_3q", 3), uvm::Bin::value("below_1q", 4), uvm::Bin::value("below_2q", 5),
                uvm::Bin::value("below_3q", 6), uvm::Bin::value("below_4q", 7)});
  // U1 = 2^-i on each normalising step's boundary of -2 ln U1, and at another power.
  c.coverpoint("noise_u1_power",
               {uvm::Bin::value("at_2^-1", 1), uvm::Bin::value("at_2^-2", 2), uvm::Bin::value("at_2^-4", 4),
                uvm::Bin::value("at_2^-8", 8), uvm::Bin::value("at_2^-16", 16), uvm::Bin::range("between_2^-9_2^-15", 9, 15)});
  // U1 on each boundary of an iteration of -2 ln U1 that decides its value: a bin per iteration.
  std::vector<uvm::Bin> ln_bins;
  for (const LnBoundary& b : ln_iteration_boundaries())
    if (ln_bins.empty() || ln_bins.back().lo != b.iteration)
      ln_bins.push_back(uvm::Bin::value("iteration_" + std::to_string(b.iteration), b.iteration));
  c.coverpoint("noise_ln_boundary", ln_bins);
  c.coverpoint("noise_octant_boundary", {uvm::Bin::value("on_1o", 0), uvm::Bin::value("on_3o", 1),
                                          uvm::Bin::value("on_5o", 2), uvm::Bin::value("on_7o", 3)});
  // Cost classes: J_min negative (the control term), ordinary, saturated (every cost at the
  // format's maximum: all equal, S = K); the J_min trend from the previous step of the test.
  const int64_t jmax = (int64_t{1} << (kp.fmt.cost.w - 1)) - 1;
  c.coverpoint("j_min_class", {uvm::Bin::range("negative", std::numeric_limits<int64_t>::min(), -1),
                               uvm::Bin::range("ordinary", 0, jmax - 1), uvm::Bin::value("saturated", jmax)});
  c.coverpoint("j_min_trend", {uvm::Bin::value("falling", -1), uvm::Bin::value("equal", 0), uvm::Bin::value("rising", 1)});
  // The noise step over the full 32-bit range.
  c.coverpoint("step_range", {uvm::Bin::range("below_2^17", 0, (1 << 17) - 1), uvm::Bin::range("2^17_to_2^24", 1 << 17, (1 << 24) - 1),
                              uvm::Bin::range("2^24_to_2^31", 1 << 24, (int64_t{1} << 31) - 1),
                              uvm::Bin::range("2^31_to_max", int64_t{1} << 31, (int64_t{1} << 32) - 2),
                              uvm::Bin::value("max", (int64_t{1} << 32) - 1)});
  // The warm start's lowest and highest value of each control against its limit.
  const std::vector<uvm::Bin> low = {uvm::Bin::value("beyond", -2), uvm::Bin::value("at", -1), uvm::Bin::value("inside", 0)};
  const std::vector<uvm::Bin> high = {uvm::Bin::value("inside", 0), uvm::Bin::value("at", 1), uvm::Bin::value("beyond", 2)};
  c.coverpoint("u_in_steer_low", low);
  c.coverpoint("u_in_steer_high", high);
  c.coverpoint("u_in_accel_low", low);
  c.coverpoint("u_in_accel_high", high);
  // Yaw at the wrap: x0's yaw within 2 LSBs of half a turn, and a reference yaw across the wrap.
  c.coverpoint("x0_yaw_at_wrap", {uvm::Bin::value("no", 0), uvm::Bin::value("yes", 1)});
  c.coverpoint("yaw_error_wraps", {uvm::Bin::value("no", 0), uvm::Bin::value("yes", 1)});
  c.cross("u0_steer_x_accel", {"u0_steer", "u0_accel"}, {.at_least = 1, .goal = 50.0});
  c.cross("best_lane_x_concentration", {"best_lane", "weight_concentration"}, {.at_least = 1, .goal = 50.0});
}

std::vector<std::int64_t> MppiCoverage::values(const AccelTransaction& rtl, const hls::KernelOutput& csim,
                                               std::optional<int64_t> prev_j_min) const {
  std::vector<std::int64_t> v;
  v.push_back(limit_side(rtl.u0[0], steer_max_raw_));
  v.push_back(limit_side(rtl.u0[1], accel_max_raw_));
  int64_t at_limit = 0;
  for (std::size_t i = 0; i < rtl.u_out.size(); ++i)
    at_limit += limit_side(rtl.u_out[i], i % 2 == 0 ? steer_max_raw_ : accel_max_raw_) != 0;
  v.push_back(at_limit);
  v.push_back(csim.exp_clamped);
  for (hls::SignalClass s : kSatClasses) v.push_back(static_cast<int64_t>(csim.saturation.count[static_cast<int>(s)]));
  v.push_back(static_cast<int64_t>(std::floor(std::ldexp(static_cast<double>(rtl.weight_sum), -kp_.fmt.weight_sum.f))));
  v.push_back(csim.k_min % kp_.P);
  // Noise corners: -1 (in no bin) when none.
  const NoiseCornerHits h = noise_corner_hits(rtl.in.seed, rtl.in.step, kp_.K, kp_.N);
  for (const std::optional<int>& k : {h.zero_state, h.u1_one, h.radius_max, h.quadrant, h.u1_power, h.octant, h.ln_boundary}) {
    v.push_back(k ? *k % kp_.P : -1);
    if (G_ > 2) v.push_back(k ? (*k / kp_.P) % G_ : -1);
  }
  v.push_back(h.quadrant ? h.quadrant_q : -1);
  v.push_back(h.u1_power ? h.u1_power_i : -1);
  v.push_back(h.ln_boundary ? h.ln_boundary_i : -1);
  v.push_back(h.octant ? h.octant_q : -1);
  v.push_back(rtl.j_min);
  v.push_back(prev_j_min ? (rtl.j_min > *prev_j_min) - (rtl.j_min < *prev_j_min) : 99);
  v.push_back(static_cast<int64_t>(rtl.in.step));
  auto side_of = [](int64_t raw, int64_t max_raw) -> int64_t {
    return raw > max_raw ? 2 : raw == max_raw ? 1 : raw < -max_raw ? -2 : raw == -max_raw ? -1 : 0;
  };
  for (int i = 0; i < 2; ++i) {
    const int64_t lim = i == 0 ? steer_max_raw_ : accel_max_raw_;
    int64_t lo = std::numeric_limits<int64_t>::max(), hi = std::numeric_limits<int64_t>::min();
    for (std::size_t j = static_cast<std::size_t>(i); j < rtl.in.u.size(); j += 2) {
      lo = std::min(lo, rtl.in.u[j]);
      hi = std::max(hi, rtl.in.u[j]);
    }
    v.push_back(std::min<int64_t>(0, side_of(lo, lim)));
    v.push_back(std::max<int64_t>(0, side_of(hi, lim)));
  }
  const int64_t half = int64_t{1} << (kp_.fmt.yaw.f - 1);  // half a turn in the yaw format
  const int64_t yaw0 = rtl.in.x0[2];
  v.push_back(std::abs(yaw0) >= half - 2 ? 1 : 0);
  bool wraps = false;
  for (std::size_t t = 2; t < rtl.in.xref.size(); t += 4) wraps = wraps || std::abs(rtl.in.xref[t] - yaw0) > half;
  v.push_back(wraps ? 1 : 0);
  return v;
}

}  // namespace mppi::tb
