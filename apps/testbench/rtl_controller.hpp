// RtlController: the Verilated accelerator in the closed loop. Each solve is one transaction
// through AccelEnvironment, so every step is also checked bit for bit against the C simulation
// (a mismatch ends the run with the scoreboard's report); the plant then gets the RTL's outputs.
// Counters (summed over runs by the experiment): rtl.steps, rtl.cycles (ap_start -> ap_done),
// rtl.ps (those cycles at the design's clock, in picoseconds).
#pragma once

#include <memory>
#include <string>

#include "apps/testbench/accel_environment.hpp"
#include "golden/controller.hpp"
#include "golden/params.hpp"

namespace mppi::tb {

class RtlController final : public Controller {
 public:
  // design: a built design name, a plugin file, or "auto" (the built design with p's K and N).
  RtlController(const Params& p, const std::string& design = "auto");
  ~RtlController() override;

  std::string name() const override { return "rtl"; }
  StepOutput solve(const StepInput& in) override;
  Counters counters() const override;

 private:
  std::unique_ptr<vl::AccelModel> model_;
  std::unique_ptr<AccelClock> clock_;
  std::unique_ptr<uvm::ReportServer> reports_;
  std::unique_ptr<AccelEnvironment> env_;
  hls::KernelParams kp_;
  std::uint64_t steps_ = 0, cycles_ = 0;
};

}  // namespace mppi::tb
