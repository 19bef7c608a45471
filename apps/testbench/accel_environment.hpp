// AccelEnvironment: the MPPI testbench around one AccelModel. uvm_lite's Vitis agents drive
// mppi_accel's ports (ap_ctrl_hs; x0, u_in, xref served as latency-1 RAMs; seed and step
// scalars), monitors collect u_out and the ap_vld scalars, and two scoreboards check every
// transaction: bit-exact against the C simulation, and within the kernel tolerance of the
// recorded golden outputs. Per transaction it keeps a record: timing, pass/fail, and the
// coverage values.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/testbench/accel_transaction.hpp"
#include "apps/testbench/golden_check.hpp"
#include "apps/testbench/mppi_coverage.hpp"
#include "uvm_lite/ap_ctrl_hs.hpp"
#include "uvm_lite/ap_memory.hpp"
#include "uvm_lite/environment.hpp"
#include "uvm_lite/scalar.hpp"
#include "uvm_lite/scoreboard.hpp"
#include "uvm_lite/vitis_buses.hpp"
#include "verilator/accel_model.hpp"

namespace mppi::tb {

MPPI_AP_MEMORY_RO_BUS(X0Bus, x0, 0)
MPPI_AP_MEMORY_RO_BUS(UInBus, u_in, 0)
MPPI_AP_MEMORY_RO_BUS(XrefBus, xref, 0)
MPPI_AP_MEMORY_WO_BUS(UOutBus, u_out, 0)
MPPI_SCALAR_IN_BUS(SeedBus, seed)
MPPI_SCALAR_IN_BUS(StepBus, step)
MPPI_SCALAR_OUT_BUS(JMinBus, j_min)
MPPI_SCALAR_OUT_BUS(WeightSumBus, weight_sum)
MPPI_SCALAR_OUT_BUS(HealthBus, health)
MPPI_SCALAR_OUT_BUS(U0SteerBus, u0_steer)
MPPI_SCALAR_OUT_BUS(U0AccelBus, u0_accel)

using Pins = vl::AccelPins;

// uvm::Clock over an AccelModel.
class AccelClock final : public uvm::Clock {
 public:
  explicit AccelClock(vl::AccelModel& m) : m_(m) {}
  void posedge() override { m_.posedge(); }
  void settle() override { m_.settle(); }
  void reset(unsigned cycles) override { m_.reset(cycles); }
  std::uint64_t cycle() const override { return m_.cycle(); }

 private:
  vl::AccelModel& m_;
};

struct TransactionRecord {
  std::uint64_t id = 0;
  std::string source;
  uvm::TxnTiming timing;
  bool completed = false;
  bool golden_checked = false;         // the golden check applied (golden_applies)
  std::vector<std::int64_t> coverage;  // MppiCoverage::values
  StepOutput rtl;                      // the RTL's outputs in physical units
  std::vector<uvm::Field> actual;      // the RTL's output words (AccelTransaction::fields)
  std::vector<uvm::Field> expected;    // the C simulation's, the same fields
};

class AccelEnvironment : public uvm::Environment {
 public:
  struct Config {
    std::uint64_t watchdog_cycles = 0;  // 0: from the design's cycle count (or K N bound)
    bool check_cycles = true;           // latency must be the generator's FSM count
  };
  AccelEnvironment(vl::AccelModel& model, uvm::Clock& clock, uvm::ReportServer& reports,
                   const hls::KernelParams& kp, Config config);

  // Queues t (its id must be unique) to start `gap` idle cycles after the previous ap_ready;
  // computes its expected outputs now.
  void submit(const AccelTransaction& t, unsigned gap = 0);

  const std::vector<uvm::TxnTiming>& completed() const { return ctrl_.completed(); }
  const std::map<std::uint64_t, TransactionRecord>& records() const { return records_; }
  const MppiCoverage& coverage() const { return coverage_; }
  const uvm::Scoreboard<AccelTransaction>& exact() const { return exact_; }
  const uvm::Scoreboard<AccelTransaction>& golden() const { return golden_; }
  // The scalars' port widths and formats, from the kernel formats.
  const hls::KernelParams& kernel() const { return *kp_; }
  // Called when a transaction completes (closed-loop use).
  std::function<void(const TransactionRecord&)> on_record;

 private:
  void start(std::uint64_t id);
  void done(std::uint64_t id, std::uint64_t cycle);

  vl::AccelModel& model_;
  uvm::ReportServer& reports_;
  std::shared_ptr<const hls::KernelParams> kp_;
  Config config_;
  int xw_ = 0;  // the state arrays' word width
  uvm::ApMemory x0_, u_in_, xref_, u_out_;
  uvm::ApCtrlHsAgent<uvm::ApCtrlBus<Pins>> ctrl_;
  uvm::ApMemoryPort<X0Bus<Pins>> x0_port_;
  uvm::ApMemoryPort<UInBus<Pins>> u_in_port_;
  uvm::ApMemoryPort<XrefBus<Pins>> xref_port_;
  uvm::ApMemoryPort<UOutBus<Pins>> u_out_port_;
  uvm::ScalarDriver<SeedBus<Pins>> seed_;
  uvm::ScalarDriver<StepBus<Pins>> step_;
  uvm::ScalarOutputMonitor<JMinBus<Pins>> j_min_;
  uvm::ScalarOutputMonitor<WeightSumBus<Pins>> weight_sum_;
  uvm::ScalarOutputMonitor<HealthBus<Pins>> health_;
  uvm::ScalarOutputMonitor<U0SteerBus<Pins>> u0_steer_;
  uvm::ScalarOutputMonitor<U0AccelBus<Pins>> u0_accel_;
  uvm::Scoreboard<AccelTransaction> exact_;
  uvm::Scoreboard<AccelTransaction> golden_;
  MppiCoverage coverage_;
  std::map<std::uint64_t, AccelTransaction> items_;
  std::map<std::uint64_t, hls::KernelOutput> csim_;
  std::map<std::uint64_t, TransactionRecord> records_;
  // Read counts of the three input ports at the last ap_start and the last ap_done: each word
  // read exactly once per transaction, and nothing read while idle (rtl_gen/ACCELERATOR.md).
  std::array<std::uint64_t, 3> reads_at_start_{}, reads_at_done_{};
};

}  // namespace mppi::tb
