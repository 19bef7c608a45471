// Test: one scenario, run through the phases build, reset, run, check, report. A fatal error
// (or an exception) in any phase skips to report, so reports are always written; run() returns
// the exit status (non-zero when there was an error).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "uvm_lite/environment.hpp"
#include "uvm_lite/report_server.hpp"

namespace mppi::uvm {

class Test {
 public:
  explicit Test(std::string name, ReportServer& reports)
      : name_(std::move(name)), reports_(reports) {}
  virtual ~Test() = default;

  int run();
  const std::string& name() const { return name_; }
  ReportServer& reports() { return reports_; }

 protected:
  virtual void build() = 0;  // make and connect the environment, queue the sequences
  virtual Environment& env() = 0;
  virtual void check() {}   // after the components' own checks
  virtual void report() {}  // write report files

  unsigned reset_cycles = 4;
  std::uint64_t max_cycles = 100'000'000;

 private:
  std::string name_;
  ReportServer& reports_;
};

}  // namespace mppi::uvm
