// MppiCoverage: the functional coverage that matters for MPPI, sampled once per transaction.
// Output-side points (controls at their limits, weight concentration) come from the RTL's own
// outputs; internal events the ports do not show (exponent clamp hits, saturations per signal
// class, the lane of the best trajectory) from the C simulation of the same transaction, which
// the scoreboard has just required bit-identical to the RTL. Issue 13's corners each have bins
// whose goals need real hits (no goal is met by a "none" bin): the noise corners per lane and
// slot (noise_corners.hpp, from the inputs), the cost classes (negative, saturated), the J_min
// trend, the step range, the warm start at and beyond both limits, the yaw wrap.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "apps/testbench/accel_transaction.hpp"
#include "uvm_lite/coverage.hpp"

namespace mppi::tb {

class MppiCoverage {
 public:
  // G: the design's slots per lane (vl::AccelInfo::G; 0: unknown, no slot bins).
  MppiCoverage(const hls::KernelParams& kp, int G);
  // The coverpoint values of one transaction (for sampling later, in a fixed order); prev_j_min:
  // the previous transaction's J_min in the same test (the J_min trend), if any.
  std::vector<std::int64_t> values(const AccelTransaction& rtl, const hls::KernelOutput& csim,
                                   std::optional<int64_t> prev_j_min) const;
  void sample(const std::vector<std::int64_t>& values) { collector_.sample(values); }
  const uvm::CoverageCollector& collector() const { return collector_; }

 private:
  hls::KernelParams kp_;
  int G_ = 0;
  int64_t steer_max_raw_ = 0, accel_max_raw_ = 0;
  uvm::CoverageCollector collector_{"mppi_accel"};
};

}  // namespace mppi::tb
