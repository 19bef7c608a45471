// Environment: the components of a testbench and the cycle loop that runs them (the reset,
// run and check phases). It does not own the components: a derived environment or test holds
// them as members and add()s them, in the order they should be called each cycle.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "uvm_lite/component.hpp"
#include "uvm_lite/report_server.hpp"

namespace mppi::uvm {

class Environment {
 public:
  Environment(Clock& clock, ReportServer& reports) : clock_(clock), reports_(reports) {}
  virtual ~Environment() = default;
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  void add(Component& c) { components_.push_back(&c); }
  Clock& clock() { return clock_; }
  ReportServer& reports() { return reports_; }

  // Components' reset(), then `cycles` reset cycles.
  void reset_phase(unsigned cycles);
  // Cycle loop until no component is busy; a fatal error after max_cycles (a hang guard
  // behind the per-transaction watchdogs).
  void run_phase(std::uint64_t max_cycles);
  // The same loop for at most `cycles` cycles, without the fatal: a test can stop mid-run (e.g.
  // to assert reset in the middle of a transaction). True when it ended with nothing busy.
  bool run_cycles(std::uint64_t cycles);
  void check_phase();

 private:
  Clock& clock_;
  ReportServer& reports_;
  std::vector<Component*> components_;
  std::optional<std::uint64_t> sampled_;  // the last cycle sampled
};

}  // namespace mppi::uvm
