#include "apps/testbench/rtl_controller.hpp"

#include <stdexcept>

#include "apps/csim/csim_controller.hpp"
#include "apps/testbench/regression.hpp"

namespace mppi::tb {

RtlController::RtlController(const Params& p, const std::string& design) {
  model_ = vl::load_accel_model(vl::accel_plugin_path(design_flavour(design == "auto" ? design_for(p.K, p.N) : design, "", false)));
  clock_ = std::make_unique<AccelClock>(*model_);
  reports_ = std::make_unique<uvm::ReportServer>(nullptr);
  kp_ = kernel_params(p, model_->info().lanes());
  env_ = std::make_unique<AccelEnvironment>(*model_, *clock_, *reports_, kp_, AccelEnvironment::Config{});
  env_->reset_phase(4);
}

RtlController::~RtlController() = default;

StepOutput RtlController::solve(const StepInput& in) {
  AccelTransaction t;
  t.id = steps_;
  t.source = "closed-loop step " + std::to_string(steps_);
  t.kp = std::make_shared<const hls::KernelParams>(kp_);
  t.in = kernel_input(kp_, in);
  env_->submit(t);
  try {
    env_->run_phase(1'000'000);
  } catch (const uvm::FatalError&) {
  }
  if (reports_->exit_status() != 0) {
    const auto& m = reports_->messages();
    throw std::runtime_error("rtl controller, step " + std::to_string(steps_) + ": " +
                             (m.empty() ? std::string("failed") : "[" + m.front().id + "] " + m.front().text));
  }
  const TransactionRecord& r = env_->records().at(steps_);
  ++steps_;
  cycles_ += r.timing.latency();
  return r.rtl;
}

Counters RtlController::counters() const {
  // Picoseconds at the design's clock, so that a summed counter still gives the time per step.
  const auto ps = static_cast<std::uint64_t>(static_cast<double>(cycles_) * 1e6 / model_->info().clock_mhz + 0.5);
  return {{"rtl.steps", steps_}, {"rtl.cycles", cycles_}, {"rtl.ps", ps}};
}

}  // namespace mppi::tb
