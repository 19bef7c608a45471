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
#include "hls/accel_interface.hpp"
#include "uvm_lite/ap_ctrl_hs.hpp"
#include "uvm_lite/ap_memory.hpp"
#include "uvm_lite/environment.hpp"
#include "uvm_lite/scalar.hpp"
#include "uvm_lite/scoreboard.hpp"
#include "uvm_lite/vitis_buses.hpp"
#include "verilator/accel_model.hpp"

namespace mppi::tb {

// One bus per kernel argument of hls/accel_interface.hpp, named <argument>_bus, by its interface.
#define MPPI_TB_BUS_ap_memory_in(arg) MPPI_AP_MEMORY_RO_BUS(arg##_bus, arg, 0)
#define MPPI_TB_BUS_ap_memory_out(arg) MPPI_AP_MEMORY_WO_BUS(arg##_bus, arg, 0)
#define MPPI_TB_BUS_scalar_in(arg) MPPI_SCALAR_IN_BUS(arg##_bus, arg)
#define MPPI_TB_BUS_scalar_out(arg) MPPI_SCALAR_OUT_BUS(arg##_bus, arg)
#define MPPI_TB_BUS_(arg, interface, width, words) MPPI_TB_BUS_##interface(arg)
MPPI_ACCEL_ARGUMENTS(MPPI_TB_BUS_)
#undef MPPI_TB_BUS_
#undef MPPI_TB_BUS_ap_memory_in
#undef MPPI_TB_BUS_ap_memory_out
#undef MPPI_TB_BUS_scalar_in
#undef MPPI_TB_BUS_scalar_out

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
  uvm::ApMemoryPort<x0_bus<Pins>> x0_port_;
  uvm::ApMemoryPort<u_in_bus<Pins>> u_in_port_;
  uvm::ApMemoryPort<xref_bus<Pins>> xref_port_;
  uvm::ApMemoryPort<u_out_bus<Pins>> u_out_port_;
  uvm::ScalarDriver<seed_bus<Pins>> seed_;
  uvm::ScalarDriver<step_bus<Pins>> step_;
  uvm::ScalarOutputMonitor<j_min_bus<Pins>> j_min_;
  uvm::ScalarOutputMonitor<weight_sum_bus<Pins>> weight_sum_;
  uvm::ScalarOutputMonitor<health_bus<Pins>> health_;
  uvm::ScalarOutputMonitor<u0_steer_bus<Pins>> u0_steer_;
  uvm::ScalarOutputMonitor<u0_accel_bus<Pins>> u0_accel_;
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
