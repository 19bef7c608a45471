#include "apps/testbench/mppi_coverage.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "hls/number_ops.hpp"

namespace mppi::tb {

namespace {

// The saturation classes a datapath can hit (kInternal: the ops' own intermediate formats).
constexpr hls::SignalClass kSatClasses[] = {hls::SignalClass::kState, hls::SignalClass::kControl,
                                            hls::SignalClass::kNoise, hls::SignalClass::kCost,
                                            hls::SignalClass::kWeight, hls::SignalClass::kInternal};

std::vector<uvm::Bin> limit_bins() {
  return {uvm::Bin::value("at_min", -1), uvm::Bin::value("interior", 0), uvm::Bin::value("at_max", 1)};
}
int limit_side(int64_t raw, int64_t max_raw) { return raw >= max_raw ? 1 : raw <= -max_raw ? -1 : 0; }

}  // namespace

MppiCoverage::MppiCoverage(const hls::KernelParams& kp) : kp_(kp) {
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
  for (hls::SignalClass s : kSatClasses)
    c.coverpoint(std::string("saturation_") + hls::to_string(s),
                 {uvm::Bin::value("none", 0), uvm::Bin::at_least("some", 1)}, {.at_least = 1, .goal = 50.0});
  // Weight concentration: the normaliser sum_k exp(-(J_k - Jmin)/lambda), in [1, K], is the
  // number of trajectories that effectively carry the update.
  // Bounds kept increasing for any K (at K = 64: few [2], some [3, 8], many [9, 32], flat [33, 64]).
  const int64_t few = std::max<int64_t>(2, K / 64), some = std::max(few + 1, K / 8), many = std::max(some + 1, K / 2);
  c.coverpoint("weight_concentration", {uvm::Bin::value("one", 1), uvm::Bin::range("few", 2, few),
                                        uvm::Bin::range("some", few + 1, some), uvm::Bin::range("many", some + 1, many),
                                        uvm::Bin::range("flat", many + 1, std::max(K, many + 1))});
  c.coverpoint("best_lane", uvm::uniform_bins("lane", 0, kp.P - 1, static_cast<unsigned>(kp.P)));
  c.cross("u0_steer_x_accel", {"u0_steer", "u0_accel"}, {.at_least = 1, .goal = 50.0});
  c.cross("best_lane_x_concentration", {"best_lane", "weight_concentration"}, {.at_least = 1, .goal = 50.0});
}

std::vector<std::int64_t> MppiCoverage::values(const AccelTransaction& rtl, const hls::KernelOutput& csim) const {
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
  return v;
}

}  // namespace mppi::tb
