// LatencyCheck: every transaction takes exactly the generated FSM's cycle count from its first
// ap_start cycle to its ap_done (whatever the idle gap before it, the reset length or the X
// seed: the design takes ap_start in the first cycle it sees it while idle). 0: no count known
// (an external design), nothing checked.
#pragma once

#include "apps/testbench/checks/transaction_check.hpp"

namespace mppi::tb {

class LatencyCheck : public TransactionCheck {
 public:
  LatencyCheck(uvm::ReportServer& reports, long long cycles) : TransactionCheck("latency", reports), cycles_(cycles) {}
  void write(const FinishedTransaction& f) override {
    if (cycles_ > 0 && static_cast<long long>(f.timing.latency()) != cycles_)
      error("latency " + std::to_string(f.timing.latency()) + " cycles (after a gap of " + std::to_string(f.gap) +
                "), the generated FSM takes " + std::to_string(cycles_),
            f.timing.id);
  }

 private:
  long long cycles_;
};

}  // namespace mppi::tb
