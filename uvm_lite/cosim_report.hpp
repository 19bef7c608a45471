// CosimReport: the Vitis C/RTL co-simulation report for one design: status, latency and
// interval min/avg/max in cycles and microseconds at a given clock, a per-transaction CSV
// (csv.hpp) and JUnit XML (junit.hpp: one test case per transaction plus one for protocol
// errors not tied to a completed transaction; simulated time as sim_time_ns). Every file is
// written atomically.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "uvm_lite/ap_ctrl_hs.hpp"
#include "uvm_lite/report_server.hpp"

namespace mppi::uvm {

struct CycleStats {
  std::size_t count = 0;
  std::uint64_t min = 0;
  double avg = 0;
  std::uint64_t max = 0;
};
CycleStats stats_of(const std::vector<std::uint64_t>& values);

class CosimReport {
 public:
  CosimReport(std::string design, double clock_mhz, std::vector<TxnTiming> timings,
              const ReportServer& reports);

  bool pass() const;  // no errors and at least one transaction
  CycleStats latency() const;
  CycleStats interval() const;  // transactions after the first
  std::uint64_t total_cycles() const;  // first ap_start to last ap_done

  std::string text() const;
  std::string csv() const;
  std::string junit(const std::string& suite) const;
  // prefix + ".txt", ".csv", ".xml".
  void write(const std::string& prefix, const std::string& suite) const;

 private:
  double us(double cycles) const { return cycles / clock_mhz_; }

  std::string design_;
  double clock_mhz_;
  std::vector<TxnTiming> timings_;
  const ReportServer& reports_;
};

}  // namespace mppi::uvm
