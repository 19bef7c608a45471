// AccelEnvironment: the MPPI testbench around one AccelModel. uvm_lite's Vitis agents drive
// mppi_accel's ports (ap_ctrl_hs; x0, u_in, xref served as latency-1 RAMs; seed and step
// scalars); monitors capture u_out and the ap_vld scalars; AccelMonitor publishes each finished
// transaction on its analysis port, to which the checks (connect_checks: the two scoreboards,
// bit-exact vs the C simulation and within the kernel tolerance of golden, read-once,
// write-once, write phase, latency) and the records and coverage subscribe; pin-level checks
// (ap_ctrl_hs relations, ap_vld timing, watchdog) watch the agents, and the design's own
// assertions (Verilator --assert) are checked every cycle. Per transaction it keeps a
// record: timing, pass/fail, and the coverage values.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/testbench/accel_monitor.hpp"
#include "apps/testbench/accel_transaction.hpp"
#include "apps/testbench/checks/scoreboard_check.hpp"
#include "apps/testbench/checks/transaction_check.hpp"
#include "apps/testbench/mppi_coverage.hpp"
#include "hls/accel_interface.hpp"
#include "uvm_lite/ap_ctrl_hs.hpp"
#include "uvm_lite/ap_ctrl_hs_check.hpp"
#include "uvm_lite/ap_memory.hpp"
#include "uvm_lite/ap_vld_check.hpp"
#include "uvm_lite/assertion_check.hpp"
#include "uvm_lite/environment.hpp"
#include "uvm_lite/scalar.hpp"
#include "uvm_lite/scoreboard.hpp"
#include "uvm_lite/vitis_buses.hpp"
#include "uvm_lite/watchdog.hpp"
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
  ~AccelEnvironment() override;

  // Queues t (its id must be unique) to start `gap` idle cycles after the previous ap_ready;
  // computes its expected outputs now.
  void submit(const AccelTransaction& t, unsigned gap = 0);

  const std::vector<uvm::TxnTiming>& completed() const { return ctrl_.completed(); }
  const std::map<std::uint64_t, TransactionRecord>& records() const { return records_; }
  const MppiCoverage& coverage() const { return coverage_; }
  const uvm::Scoreboard<AccelTransaction>& exact() const { return exact_->board(); }
  const uvm::Scoreboard<AccelTransaction>& golden() const { return golden_->board(); }
  // The scalars' port widths and formats, from the kernel formats.
  const hls::KernelParams& kernel() const { return *kp_; }
  // Called when a transaction completes (closed-loop use).
  std::function<void(const TransactionRecord&)> on_record;
  // The watchdog (its on_timeout: dump a trace window, note where to rerun).
  uvm::Watchdog& watchdog() { return watchdog_; }

 private:
  // The checks, in one place: each a component subscribed to the expected items and to the
  // monitor's finished transactions (checks/transaction_check.hpp), or to the agents' ports.
  void connect_checks();
  template <class Check, class... Args>
  Check& check(Args&&... args);
  void load_inputs(std::uint64_t id);
  void record(const FinishedTransaction& f);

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
  AccelMonitor monitor_;
  uvm::AnalysisPort<AccelTransaction> expected_;  // at submit: the C simulation's outputs
  // Pin-level checks (uvm_lite).
  uvm::ApCtrlHsCheck<uvm::ApCtrlBus<Pins>> protocol_;
  uvm::ApVldCheck ap_vld_;
  uvm::Watchdog watchdog_;
  uvm::AssertionCheck assertions_;  // the design's own (generated idle checks)
  // Transaction checks (checks/), owned here; the two scoreboards also by name for the tests.
  std::vector<std::unique_ptr<TransactionCheck>> checks_;
  ScoreboardCheck* exact_ = nullptr;
  ScoreboardCheck* golden_ = nullptr;
  MppiCoverage coverage_;
  struct Pending {
    AccelTransaction item;
    unsigned gap;
    hls::KernelOutput csim;
  };
  std::map<std::uint64_t, Pending> pending_;
  std::map<std::uint64_t, TransactionRecord> records_;
  std::optional<int64_t> last_j_min_;  // the previous finished transaction's (coverage: the trend)
};

}  // namespace mppi::tb
