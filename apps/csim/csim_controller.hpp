// The fixed-point kernel (hls/) behind the golden Controller interface: the bridge between the
// golden parameters and transactions and the kernel's own parameters and raw integers.
#pragma once

#include "golden/controller.hpp"
#include "golden/params.hpp"
#include "hls/kernel.hpp"

namespace mppi {

// The kernel configuration of a golden parameter set. Throws std::invalid_argument for what the
// kernel does not implement (Savitzky-Golay smoothing, several iterations per step).
hls::KernelParams kernel_params(const Params& p, int lanes, const hls::KernelFormats& fmt = hls::make_formats({}));

hls::KernelInput kernel_input(const hls::KernelParams& kp, const StepInput& in);

class CsimController final : public Controller {
 public:
  enum class Arithmetic { kFixed, kDouble };
  CsimController(const Params& p, int lanes, Arithmetic arithmetic = Arithmetic::kFixed,
                 const hls::KernelFormats& fmt = hls::make_formats({}));

  std::string name() const override { return arithmetic_ == Arithmetic::kFixed ? "csim" : "csim-double"; }
  StepOutput solve(const StepInput& in) override;
  // "saturation.<class>" for every signal class, summed over every solve.
  Counters counters() const override;

  const hls::KernelParams& kernel() const { return kp_; }
  const hls::KernelOutput& last_fixed_output() const { return last_; }
  // Saturation events per signal class, summed over every solve so far.
  const hls::SaturationCounters& saturation_total() const { return total_; }

 private:
  hls::KernelParams kp_;
  Arithmetic arithmetic_;
  hls::KernelOutput last_;
  hls::SaturationCounters total_;
};

}  // namespace mppi
