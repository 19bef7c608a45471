// MppiCoverage: the functional coverage that matters for MPPI, sampled once per transaction.
// Output-side points (controls at their limits, weight concentration) come from the RTL's own
// outputs; internal events the ports do not show (exponent clamp hits, saturations per signal
// class, the lane of the best trajectory) from the C simulation of the same transaction, which
// the scoreboard has just required bit-identical to the RTL.
#pragma once

#include <cstdint>
#include <vector>

#include "apps/testbench/accel_transaction.hpp"
#include "uvm_lite/coverage.hpp"

namespace mppi::tb {

class MppiCoverage {
 public:
  explicit MppiCoverage(const hls::KernelParams& kp);
  // The coverpoint values of one transaction (for sampling later, in a fixed order).
  std::vector<std::int64_t> values(const AccelTransaction& rtl, const hls::KernelOutput& csim) const;
  void sample(const std::vector<std::int64_t>& values) { collector_.sample(values); }
  const uvm::CoverageCollector& collector() const { return collector_; }

 private:
  hls::KernelParams kp_;
  int64_t steer_max_raw_ = 0, accel_max_raw_ = 0;
  uvm::CoverageCollector collector_{"mppi_accel"};
};

}  // namespace mppi::tb
